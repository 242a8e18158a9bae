# One scout robot's figures in a TrialResult.
string robot
bool spawned            # it started a mission in this trial
bool found              # it reached the target (the simulator's judgement)
bool gave_up            # its walk ran out of ticks
uint32 steps
uint32 raw_points       # its route: raw triples and packed records (0 without a route)
uint32 packed_points
string route_class      # short, medium or long, by its steps
bool home_run           # it went on to home
bool homed
uint32 home_steps
