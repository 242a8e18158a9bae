# The simulator's view of one robot (ground truth: for rviz, logs and judging only).
Header header
string robot
uint32 tick
float64 x              # the true pose in the header's frame (map), metres (REP-103)
float64 y
float64 yaw            # radians counter-clockwise from +x, in (-pi, pi]
uint32 steps           # actions applied
uint8 event            # the robot's last event: Command.EVENT_*
bool at_target         # the target is visible and within reach
bool at_home           # the nest is visible and within reach
