# A trial's figures as the simulator judged them through ROS, published latched on `result` when
# every robot's mission is over. The scout_* fields are the first scout's (as lm_trial's); every
# robot in lm_sim's ~robots has its own named entry in `scouts` or `followers`, in list order,
# whatever it did. `csv` is the trial as lm_trial --csv writes it (header and one row per spawned
# follower, with its own scout's figures; a scout whose followers never started, one row of its
# own); `robots_csv` one named row per robot.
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
ScoutResult[] scouts
FollowerResult[] followers
string csv
string robots_csv
