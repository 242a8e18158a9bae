# One landmark sighting of a packed route. Directions are Landmark.R, FR, F, FL or L.
uint32 first_step
uint8 first_dir
uint32 last_step
uint8 last_dir     # what the follower acts on (Table 2)
string colour
