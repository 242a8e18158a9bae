# A new trial in the simulator's world, published latched on `trial` when the `reset` service starts
# one: every robot node restarts its mission with this seed (its streams come from it) and the
# simulator waits for each robot's hello as at the start.
Header header
uint32 number   # 1 for the first trial reset starts, then 2, 3, ...
uint64 seed
