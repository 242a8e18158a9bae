# The paper's method, read faithfully (doc/reproduction.md traces each reading to the paper's words).
# Each key is a place where lm_nav's default deviates from that reading. lm_experiment --preset
# paper runs with all of them; its deviations table sets each one back to the paper's value in
# turn, all else at lm_nav's defaults. Where the paper is silent the reading is the one consistent
# with its text and not contradicted by its Table 3; these the defaults already take, so they have
# no key here: the follower's budget is the full max_ticks (full_budget), a MoveTo that reached its
# landmark releases its record (spent), AroundL/AroundR widen (around=spiral, around_growth 3:
# measured against around=closed and around=expected in doc/reproduction.md), a random side.
occlusion: no           # sight by distance alone, in the sensors and the generator's coverage (lm_nav: obstacles and landmarks block it)
side_bypass: no         # Table 2 as written: a landmark last seen FL or FR is moved to, as F (lm_nav: bypassed keeping it on that side)
reflex_back_cap: 0      # the follower's Reflex backs off as the scout's, 1-2 ticks (lm_nav: 1 tick)
reflex_turn_cap: 0      # the follower's Reflex turns away as the scout's, 1-3 ticks (lm_nav: at most 2)
bypass_final_arc: no    # a bypass hands over as soon as its landmark leaves the view (lm_nav: one more tick)
home_walk_cap: 0        # search at once when nothing is in view (lm_nav: go straight as the scout left home)
search_keeps_phase: no  # every return to a record restarts the smallest circle (lm_nav: the spiral keeps widening)
target_lookback: 0      # no look-back for a target lost from view (lm_nav: 4 ticks turning towards it)
backtrack_after: 0      # only the current record or a later one is acted on (lm_nav: after 50 lost ticks, an earlier one in view too)
wall_follow: 0          # Reflex bounces off a wall hiding the target (lm_nav: follows it on IsLF/IsRF, at most 60 ticks)
retry_other_side: no    # a search from a record searched from before circles a random side (lm_nav: the other side)
bypass_far: 10          # unstated: calibrated on the develop seeds to the paper's failures and checked on held-out ones (doc/reproduction.md; lm_nav: 4)
