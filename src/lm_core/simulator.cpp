#include "lm_nav/core/simulator.h"

#include <algorithm>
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
  robots_.push_back(Robot{pose, false, ProbeDirections()});
  return static_cast<int>(robots_.size()) - 1;
}

std::pair<uint32_t, uint32_t> Simulator::landmarksNearSquare(Cell c)
{
  const int across = (world_.width() + kNearSide - 1) / kNearSide;
  if (near_.empty())
    near_.assign(static_cast<size_t>(across) * ((world_.height() + kNearSide - 1) / kNearSide), {kUnknown, 0});
  const int sx = c.x / kNearSide, sy = c.y / kNearSide;
  std::pair<uint32_t, uint32_t>& n = near_[static_cast<size_t>(sy) * across + sx];
  if (n.first == kUnknown)
  {
    // Every point of the square is within half its diagonal of its centre.
    const double half = 0.5 * kNearSide;
    const size_t first = near_pool_.size();
    appendLandmarksNear(world_, sx * kNearSide + half, sy * kNearSide + half, half * std::sqrt(2.0),
                        params_.sensors.view_range, near_pool_);
    n = {static_cast<uint32_t>(first), static_cast<uint32_t>(near_pool_.size() - first)};
  }
  return n;
}

Observation Simulator::observe(int id)
{
  Robot& r = robots_.at(static_cast<size_t>(id));
  const Cell c = World::cellOf(r.pose.x, r.pose.y);
  if (!world_.inside(c))  // a pose rounded onto the far edge: every landmark is looked at
    return core::observe(world_, r.pose, r.bump, tick_, params_.sensors, rng_);
  const std::pair<uint32_t, uint32_t> near = landmarksNearSquare(c);
  Observation obs = observeAmong(world_, r.pose, r.bump, tick_, params_.sensors, rng_, r.probes,
                                 near_pool_.data() + near.first, near.second);
  for (int k = 0; k < 4 && !occupied_.empty(); ++k)
  {
    if (occupied(r.probes.probeCell(r.pose, params_.sensors.probe_distance, k)))
      (k < 2 ? obs.obstacle_left : obs.obstacle_right) = true;
  }
  return obs;
}

bool Simulator::occupied(Cell c) const
{
  const auto w = world_.wrap(c);
  return w && std::find(occupied_.begin(), occupied_.end(), *w) != occupied_.end();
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
    applyAction(world_, r.pose, action, params_.kinematics, r.probes);  // a turn of 2 steps
  }
  const Pose before = r.pose;
  r.bump = applyAction(world_, r.pose, action, params_.kinematics, r.probes);
  const Cell from = World::cellOf(before.x, before.y);
  const Cell to = World::cellOf(r.pose.x, r.pose.y);
  if (!r.bump && !occupied_.empty() && !(to == from) && occupied(to))
  {
    r.pose = before;  // another robot is there: the move is blocked as by a wall
    r.bump = true;
  }
}

bool Simulator::reached(int id, Cell object, double reach) const
{
  const Sighting s = sight(world_, pose(id), object, params_.sensors);
  return s.visible && std::round(s.distance) <= reach;
}

}  // namespace core
}  // namespace lm_nav
