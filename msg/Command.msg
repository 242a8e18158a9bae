# A robot's answer to observation `tick`: the action, and which automaton chose it.
Header header
uint32 tick            # the observation tick this answers; 0 asks the simulator to spawn the robot
string action          # gofwd, goback, goleft, goright or stop
string automaton       # e.g. Walk, Reflex, MoveTo, BypassLeft, AroundR, EndOfPath
string state           # that automaton's state after this tick
int32 current_point    # the follower's CurrPoint (index into its plan); -1 for the scout
string event           # "" while under way, "goal" when its goal is reached, "gave_up" when out of time
