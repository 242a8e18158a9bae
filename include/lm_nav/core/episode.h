// One robot's run in a simulator, shared by the scout, the follower and homing: observe, let the
// controller choose, record, apply. The controller sees observations only.
#ifndef LM_NAV_CORE_EPISODE_H
#define LM_NAV_CORE_EPISODE_H

#include <string>
#include <vector>

#include "lm_nav/core/simulator.h"

namespace lm_nav
{
namespace core
{
/// Random streams derived from a run seed; fixed so that runs stay reproducible across versions.
enum RngStream : uint64_t
{
  kScoutSensorStream = 1,
  kScoutControlStream = 2,
  kFollowerSensorStream = 3,
  kFollowerControlStream = 4,
  kHomingSensorStream = 5,
  kHomingControlStream = 6,
};

/// One tick of an automaton trace: which automaton drove the robot, in which state it ended up,
/// the action it emitted, and (follower) the current route point.
struct TraceEntry
{
  int tick = 0;
  std::string automaton;
  std::string state;
  Action action = Action::Stop;
  int current_point = -1;
};

struct Episode
{
  bool done = false;             ///< the controller reached its goal (and the judge agreed)
  int steps = 0;                 ///< actions executed
  std::vector<Pose> trajectory;  ///< start pose, then the pose after every action
  std::vector<TraceEntry> trace;
};

/// Runs `controller` on robot `id` until it reports done() or `max_ticks` actions have been taken.
/// Controller: Action step(const Observation&); bool done() const; const std::string&
/// activeAutomaton() const; const std::string& activeState() const; int currentPoint() const.
/// `judge()` confirms a claimed success from ground truth.
template <typename Controller, typename Judge>
Episode runEpisode(Simulator& sim, int id, Controller& controller, int max_ticks, Judge judge)
{
  Episode e;
  e.trajectory.push_back(sim.pose(id));
  for (int t = 0;; ++t)
  {
    const Observation obs = sim.observe(id);
    const Action a = controller.step(obs);
    e.trace.push_back(
        TraceEntry{obs.tick, controller.activeAutomaton(), controller.activeState(), a, controller.currentPoint()});
    if (controller.done())
    {
      e.done = judge();
      e.steps = t;
      break;
    }
    if (t >= max_ticks)
    {
      e.steps = max_ticks;
      break;
    }
    sim.apply(id, a);
    sim.advance();
    e.trajectory.push_back(sim.pose(id));
  }
  return e;
}

}  // namespace core
}  // namespace lm_nav

#endif  // LM_NAV_CORE_EPISODE_H
