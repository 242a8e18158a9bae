# One landmark sighting of a packed route.
uint32 first_step
string first_dir   # R, FR, F, FL or L
uint32 last_step
string last_dir    # R, FR, F, FL or L: what the follower acts on (Table 2)
string colour
