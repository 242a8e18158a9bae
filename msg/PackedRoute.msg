# A packed route P': one entry per landmark sighting, sorted by last_step.
Header header
string id              # given by the scout, one per route it found (the store keeps one route per id); when empty, by the store
string target_colour   # what the route leads to
bool reversed          # follow it backwards (homing): reverse order, bypass sides swapped
uint32 raw_points      # |P|, the raw triples it was packed from
uint32 scout_steps     # steps the scout took
RouteEntry[] entries
