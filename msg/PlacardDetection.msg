# One placard candidate found by the passive detector in an image.
# Box in pixels of the image named by the array's header (x right, y down).
float32 x_min
float32 y_min
float32 x_max
float32 y_max
# Detector confidence in [0, 1].
float32 score
