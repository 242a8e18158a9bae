# The paper's choices, read literally (doc/method.md): each key is a place where lm_nav's default
# deviates from the paper. lm_experiment --preset paper runs with all of them; its deviations table
# sets each one back to the paper's value in turn, all else at lm_nav's defaults.
around_growth: 0        # AroundL/AroundR circle on the spot (lm_nav: a spiral widening by 3 each lap)
full_budget: no         # the follower gets what the scout left of max_ticks (lm_nav: all of max_ticks)
spent: no               # a reached MoveTo record stays current (lm_nav: it is not acted on again)
bypass_final_arc: no    # a bypass hands over as soon as its landmark leaves the view (lm_nav: one more tick)
home_walk_cap: 0        # search at once when nothing is in view (lm_nav: go straight as the scout left home)
search_keeps_phase: no  # every return to a record restarts the smallest circle (lm_nav: the spiral keeps widening)
target_lookback: 0      # no look-back for a target lost from view (lm_nav: 4 ticks turning towards it)
backtrack_after: 0      # only the current record or a later one is acted on (lm_nav: after 50 lost ticks, an earlier one in view too)
wall_follow: 0          # Reflex bounces off a wall hiding the target (lm_nav: follows it on IsLF/IsRF, at most 60 ticks)
retry_other_side: no    # a search from a record searched from before circles a random side (lm_nav: the other side)
side_bypass: no         # a landmark last seen FL or FR is moved to, as F (lm_nav: bypassed keeping it on that side)
reflex_back_cap: 0      # the follower's Reflex backs off as the scout's, 1-2 ticks (lm_nav: 1 tick)
reflex_turn_cap: 0      # the follower's Reflex turns away as the scout's, 1-3 ticks (lm_nav: at most 2)
