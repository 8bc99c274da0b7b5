# A placard registered on the map (or a single observation of one).
# Stable identifier within one semantic map, e.g. "placard_3".
string id
# Text read from the placard (empty when it could not be read).
string text
# Confidence of the text in [0, 1].
float32 text_confidence
# Pose of the placard's centre in the map frame: x along the placard's width,
# y up along its height, z along its normal out of the wall (towards the viewer).
geometry_msgs/PoseStamped pose
# Width and height of the placard [m].
float32 width
float32 height
# Number of observations fused into this placard.
uint32 n_observations
time first_seen
time last_seen
