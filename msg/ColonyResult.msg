# A colony run's figures once its last tick has run (lm_colony_sim, latched); the headless run of
# the same seed and parameters gives the same (lab::ColonyResult).
Header header
uint64 seed
uint32 ticks
uint32 robots
uint32[] delivery_ticks   # the tick of every unit delivered, in order
uint32 scout_trips
uint32 forage_trips
uint32 failed_trips
uint32 lost               # robots that never came home
uint32 routes_stored      # routes the store kept (on disk, through store_route)
uint32 routes_retired     # of them, retired as stale
uint32 door_waits
uint32 store_waits        # robot ticks a forager waited for get_route
uint32 corrupt_followed   # routes followed that were not the route kept: always 0
# The scouts' link to the store (lab::sendRoute; ~loss, ~link_rate).
uint64 link_transfers         # transfers tried, resends included
uint64 link_delivered         # of them, taken whole by the receiver
uint64 link_frames_sent       # data frames on the air, resendings included
uint64 link_damaged           # frames that arrived damaged
uint64 link_damaged_refused   # of them, refused by their CRC (all of them)
uint64 link_busy_ticks        # robot ticks scouts spent in the nest on a transfer (~link_rate)
uint32 routes_given_up        # found routes dropped after too many transfers, or no frame could carry
float64 food_per_1000_ticks
