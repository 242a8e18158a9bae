# What one robot's own sensors give it at one tick: the only input of the scout and the follower.
Header header
uint32 tick              # steps are numbered from 1
Landmark[] landmarks     # visible landmarks
Landmark[] objects       # visible non-landmark objects: the target, the nest
bool obstacle_left       # IsLF
bool obstacle_right      # IsRF
bool bump                # the last move was blocked
