# A unit of food delivered at the colony's nest (lm_colony_sim).
Header header
uint32 tick        # the colony's tick, from 1
string robot       # the robot that brought it: scout_K or forager_M
