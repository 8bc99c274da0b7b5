# State of the frontier explorer.
uint8 EXPLORING=0
uint8 INTERRUPTED=1
uint8 DONE=2
uint8 IDLE=3

std_msgs/Header header
uint8 state
# Human-readable state name ("exploring", "interrupted", "done", "idle").
string state_name
# Frontier blobs still to visit (after pruning and the blacklist).
uint32 frontiers_left
# Current exploration goal in the map frame (valid when has_goal).
bool has_goal
geometry_msgs/PoseStamped goal
# Why exploration is interrupted, when it is.
string reason
