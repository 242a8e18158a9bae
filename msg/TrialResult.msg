# A trial's figures as the simulator judged them through ROS, published latched on `result` when
# every robot's mission is over. One FollowerResult per follower robot; `csv` is the trial as
# lm_trial --csv writes it (header and one row per follower, kind "trial").
Header header
uint32 trial              # the trial's number: 0 for the one the simulator starts with, then Reset's
uint64 seed
uint32 ticks              # world ticks the trial took
bool scout_found
uint32 scout_steps
uint32 raw_points
uint32 packed_points
string route_class        # short, medium or long
bool scout_home_run       # the scout went on to home (homing was on and it found the target)
bool scout_homed
uint32 scout_home_steps
FollowerResult[] followers
string csv
