#include "lm_nav/core/scout.h"

#include <stdexcept>

#include "lm_nav/core/param_text.h"

namespace lm_nav
{
namespace core
{
void ScoutParams::validate() const
{
  walk.validate();
  reflex.validate();
  if (!(reach > 0.0))
    throw std::invalid_argument(paramError("reach", reach, "must be > 0"));
  if (arrive_after < 1)
    throw std::invalid_argument(paramError("arrive_after", arrive_after, "must be >= 1"));
  if (target_colour.empty())
    throw std::invalid_argument(paramName("target_colour") + " is empty");
}

Scout::Scout(const ScoutParams& params, Rng rng)
  : p_(params),
    rng_(rng),
    walk_(params.walk, rng_),
    arbiter_(params.reflex, rng_, params.target_colour, params.reach, params.arrive_after),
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

}  // namespace core
}  // namespace lm_nav
