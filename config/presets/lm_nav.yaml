# lm_nav's defaults (config/params.yaml holds every parameter with its default); a preset file sets
# only the keys it lists, over those defaults.
around_growth: 3
full_budget: yes
spent: yes
max_skip: -1
bypass_final_arc: yes
home_walk_cap: 30
search_last_side: no
target_lookback: 4
search_keeps_phase: yes
backtrack_after: 50
wall_follow: 60
retry_other_side: yes
side_bypass: yes
reflex_back_cap: 1
reflex_turn_cap: 2
