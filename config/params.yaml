# Every trial parameter with its default. The launch files load this file into each node's private
# namespace; lm_trial and lm_experiment take the same keys with --params key=value,...
# (A test checks that these values are the core's defaults.)

# The trial
max_ticks: 1000          # actions each robot may take (the scout's search, the follower's run, each homing)
full_budget: yes         # the follower gets max_ticks (no: only what the scout left)
homing: yes              # after success, both robots go home by the reversed route
reach: 2                 # the target (or nest) is reached when visible and this close, cells
arrive_after: 1          # ... on this many consecutive ticks before the robot decides it has arrived (1 = the first reading)
cut: furthest            # look-ahead cut to the furthest visible record (or nearest)
max_skip: -1             # a cut skips at most this many records after the next one (-1 = no limit, the paper's reading)
spent: yes               # a MoveTo record that reached its landmark is not acted on again (no: the paper's reading)
bypass_final_arc: yes    # a bypass takes one more tick when its landmark leaves the view (no: the paper's reading)

# Sensors and motion
view_range: 20           # locator range, cells
occlusion: yes           # obstacles and landmarks block line of sight
turn_step: 45            # degrees per goleft/goright
bearing_noise: 0         # standard deviation, degrees
distance_noise: 0        # standard deviation, % of the distance
colour_confusion: 0      # chance that a landmark is reported with another landmark's colour
slip: 0                  # chance that an action comes out wrong (no move; a turn of 0 or 2 steps)

# The camera (sensing: camera): a panoramic image of the 180-degree field, landmarks detected in it
sensing: truth           # truth (the simulator's geometry) or camera (render an image, detect landmarks in it)
image_width: 360         # columns over 180 degrees (half a degree each)
image_height: 64         # rows over a 30-degree vertical field
image_noise: 0           # per-pixel noise, standard deviation in grey levels
image_blur: 0            # Gaussian blur sigma, pixels (0 = none)
image_gain: 1            # lighting: every channel times this
image_hue_shift: 0       # degrees added to every pixel's hue

# Walk (the scout's random wander)
walk_run_min: 5          # ticks forward, drawn in [min, max]
walk_run_max: 30
walk_turn_min: 1         # ticks turning, one random direction
walk_turn_max: 2

# Reflex (both robots, highest priority)
reflex_back_min: 1       # ticks backing off
reflex_back_max: 2
reflex_turn_min: 1       # ticks turning away from the blocked side
reflex_turn_max: 3
reflex_fwd_min: 2        # ticks forward before handing control back
reflex_fwd_max: 4
reflex_back_cap: 1       # the follower's Reflex backs off at most this many ticks (0 = no cap, as the scout's)
reflex_turn_cap: 2       # the follower's Reflex turns away at most this many ticks (0 = no cap, as the scout's)

# The follower's behaviours
moveto_reach: 2          # MoveTo ends this close to its landmark, cells
bypass_far: 4            # Bypass goes straight on while its landmark is ahead and farther than this
bypass_clearance: 3      # Bypass swerves again when its landmark is this close on its side
around_fwd: 2            # AroundL/R: ticks forward per segment
around_turn: 1           # AroundL/R: ticks turning per segment
around_growth: 3         # AroundL/R: forward ticks added each lap (around=spiral), cells added to the radius (around=expected)
around: spiral           # the search circle: spiral (from where it starts), closed (one circle for ever), expected (round where the last landmark acted on was seen)
home_walk_cap: 30        # on the way out, straight ahead until the scout's first sighting, at most this many ticks (0 = off)
search_keeps_phase: yes  # the spiral keeps widening while the follower returns to the same record (no: restarts)
search_last_side: no     # circle towards where the last landmark acted on was seen (no: a random side)
target_lookback: 4       # ticks turning towards a target lost from view, before any search (0 = off)
target_memory: 20        # a target seen this many ticks ago or less is looked back for
backtrack_after: 50      # lost this many ticks since a record was acted on: an earlier record in view is acted on again (0 = off)
wall_follow: 60          # a target seen within target_memory ticks and an obstacle met: follow the wall at most this many ticks (0 = off)
wall_hug: 3              # the wall following turns back towards the wall after this many free ticks
retry_other_side: yes    # lost again at a record an earlier search started from: circle the other way (no: a random side)
side_bypass: yes         # a landmark last seen FL or FR is bypassed keeping it on that side, as R and L are (no: MoveTo, the paper's Table 2)
