#include "lm_nav/core/simulator.h"

#include <cmath>

namespace lm_nav
{
namespace core
{
Simulator::Simulator(const World& world, const SimParams& params, Rng rng) : world_(world), params_(params), rng_(rng)
{
  params_.validate();
}

int Simulator::addRobot(const Pose& pose)
{
  robots_.push_back(Robot{pose, false});
  return static_cast<int>(robots_.size()) - 1;
}

Observation Simulator::observe(int id)
{
  const Robot& r = robots_.at(static_cast<size_t>(id));
  return core::observe(world_, r.pose, r.bump, tick_, params_.sensors, rng_);
}

void Simulator::apply(int id, Action action)
{
  Robot& r = robots_.at(static_cast<size_t>(id));
  // Motion noise: no draw at all without slip, so noise-free runs keep their streams.
  if (params_.slip > 0.0 && action != Action::Stop && rng_.bernoulli(params_.slip))
  {
    if (action == Action::GoFwd || action == Action::GoBack)
    {
      r.bump = false;  // the move did not happen, and nothing tells the robot
      return;
    }
    if (rng_.bernoulli(0.5))
    {
      r.bump = false;  // a turn of 0 steps
      return;
    }
    applyAction(world_, r.pose, action, params_.kinematics);  // a turn of 2 steps
  }
  r.bump = applyAction(world_, r.pose, action, params_.kinematics);
}

bool Simulator::reached(int id, Cell object, double reach) const
{
  const Sighting s = sight(world_, pose(id), object, params_.sensors);
  return s.visible && std::round(s.distance) <= reach;
}

}  // namespace core
}  // namespace lm_nav
