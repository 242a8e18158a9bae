# One follower robot's figures in a TrialResult.
string robot
string scout               # the scout whose route it follows
bool spawned               # it started: its scout found a route (false: every figure is 0)
uint32 steps
bool success
bool success_in_remaining  # reached within max_ticks - scout_steps, the paper's accounting
uint32 lost_ticks          # ticks spent searching
bool home_run             # it went on to home
bool homed
uint32 home_steps
