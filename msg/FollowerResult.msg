# One follower robot's figures in a TrialResult.
string robot
uint32 steps
bool success
bool success_in_remaining  # reached within max_ticks - scout_steps, the paper's accounting
uint32 lost_ticks          # ticks spent searching
bool home_run             # it went on to home
bool homed
uint32 home_steps
