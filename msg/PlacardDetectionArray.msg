# All detections of one image; header.stamp and header.frame_id are the image's.
std_msgs/Header header
PlacardDetection[] detections
