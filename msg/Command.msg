# A robot's answer to observation `tick`: the action, and which automaton chose it. The header's
# stamp is the observation's (the world tick's time).
uint8 STOP=0
uint8 GOFWD=1
uint8 GOBACK=2
uint8 GOLEFT=3
uint8 GORIGHT=4
# Mission events: any but EVENT_NONE ends a leg at this tick, and its action is not carried out
# (the robot stays where it is for its next leg).
uint8 EVENT_NONE=0
uint8 EVENT_FOUND=1    # the target is reached: the outbound leg is over
uint8 EVENT_HOME=2     # the nest is reached: the mission is over
uint8 EVENT_GAVE_UP=3  # the leg's budget is spent: the mission is over
Header header
uint32 tick            # the observation tick this answers; 0 asks the simulator to spawn the robot
uint8 action           # STOP, GOFWD, GOBACK, GOLEFT or GORIGHT
string automaton       # e.g. Walk, Reflex, MoveTo, BypassLeft, AroundR, EndOfPath
string state           # that automaton's state after this tick
int32 current_point    # the follower's CurrPoint (index into its plan); -1 for the scout
uint8 event            # EVENT_*
bool searching         # the controller was searching for a route landmark (a lost tick)
bool over              # the robot's mission ends with this answer: it sends no more commands
# The hello's (tick 0) only: which robot of lm_sim's ~robots the controller was set up as. The
# simulator refuses a hello that does not match the entry it came on: that controller's random
# streams would not be the robot's.
uint8 ROLE_SCOUT=1
uint8 ROLE_FOLLOWER=2
uint8 role             # ROLE_*
uint32 robot_index     # the controller's ~robot_index: its number among the robots of its role
