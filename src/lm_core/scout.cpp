#include "lm_nav/core/scout.h"

#include <stdexcept>

namespace lm_nav
{
namespace core
{
void ScoutParams::validate() const
{
  walk.validate();
  reflex.validate();
  if (!(reach > 0.0))
    throw std::invalid_argument("parameter 'reach' = " + std::to_string(reach) + ": must be > 0");
  if (target_colour.empty())
    throw std::invalid_argument("parameter 'target_colour' is empty");
}

Scout::Scout(const ScoutParams& params, Rng rng)
  : p_(params),
    rng_(rng),
    walk_(params.walk, rng_),
    arbiter_(params.reflex, rng_, params.target_colour, params.reach),
    active_(&walk_)
{
  p_.validate();
}

Action Scout::step(const Observation& obs)
{
  for (const SeenObject& lm : obs.landmarks)
  {
    raw_.push_back(RawTriple{obs.tick, lm.direction, lm.colour, lm.distance});
    packer_.add(obs.tick, lm.direction, lm.colour);
  }
  Behaviour* next = arbiter_.select(obs);
  if (!next)
    next = &walk_;
  active_ = next;
  const Action a = next->step(obs);
  found_ = arbiter_.arrived(next, obs);
  return a;
}

ScoutRun runScout(const World& world, const SimParams& sim_params, const ScoutParams& params, int max_ticks,
                  uint64_t seed)
{
  if (!world.target())
    throw std::invalid_argument("runScout: the world has no target");
  if (max_ticks < 1)
    throw std::invalid_argument("parameter 'max_ticks' = " + std::to_string(max_ticks) + ": must be >= 1");
  const Rng base(seed);
  Simulator sim(world, sim_params, base.fork(kScoutSensorStream));
  const int id = sim.addRobot(poseAt(world.home().cell, world.home().heading_deg));
  ScoutParams p = params;
  p.target_colour = world.target()->colour;
  Scout scout(p, base.fork(kScoutControlStream));
  const Cell target = world.target()->cell;
  Episode e = runEpisode(sim, id, scout, max_ticks, [&] { return sim.reached(id, target, p.reach); });
  ScoutRun run;
  run.found = e.done;
  run.steps = e.steps;
  run.raw = scout.rawRoute();
  run.packed = scout.packedRoute();
  run.trajectory = std::move(e.trajectory);
  run.trace = std::move(e.trace);
  return run;
}

}  // namespace core
}  // namespace lm_nav
