// A mission driven headless in a simulator, tick by tick exactly as lm_sim drives it through ROS:
// observe, step the mission, carry out the action unless the tick ended a leg (then the robot
// stays and the next leg starts from a fresh observation at the same tick).
#ifndef LM_NAV_CORE_MISSION_RUN_H
#define LM_NAV_CORE_MISSION_RUN_H

#include <functional>
#include <utility>
#include <vector>

#include "lm_nav/core/mission.h"
#include "lm_nav/core/simulator.h"
#include "lm_nav/core/streams.h"
#include "lm_nav/core/trial_params.h"

namespace lm_nav
{
namespace core
{
/// One leg of a mission as it ran.
struct Episode
{
  MissionEvent end = MissionEvent::None;  ///< Found or Home (the robot claimed its goal), or GaveUp
  bool done = false;                      ///< the goal was claimed and the judge confirmed it
  int steps = 0;                          ///< actions carried out
  int search_ticks = 0;                   ///< ticks the controller spent searching
  std::vector<Pose> trajectory;           ///< start pose, then the pose after every action
  std::vector<TraceEntry> trace;
};

struct MissionRun
{
  Episode outbound;
  bool homing_run = false;  ///< the mission had a homing leg (the outbound goal was claimed)
  Episode homing;
};

/// What a leg's end means for the figures, and what the caller does next.
enum class LegTick
{
  Acted,  ///< no event: the step's action is carried out
  Ended,  ///< the leg ended and so did the mission
  Homing  ///< the outbound leg ended and the homing leg starts, from the same pose and tick
};

/// The figures of a mission's legs, kept tick by tick as the simulator judges them: the one
/// bookkeeping of runMission and of lm_sim, which gets each tick's step from a robot node.
class LegRecorder
{
public:
  /// One tick's step of the mission: a searching tick is counted; without an event its action is
  /// carried out (counted as a step of the leg); with one the leg ends, `reached` (asked only then)
  /// confirms its goal from ground truth unless the robot gave up, and a leg that ends while the
  /// mission goes on (`over` false) opens the homing leg.
  LegTick record(bool searching, MissionEvent event, bool over, const std::function<bool()>& reached);
  /// The leg under way (the last one once the mission is over): for its trajectory and trace.
  Episode& leg()
  {
    return run_.homing_run ? run_.homing : run_.outbound;
  }
  bool outbound() const
  {
    return !run_.homing_run;
  }
  const MissionRun& run() const
  {
    return run_;
  }
  MissionRun take()
  {
    return std::move(run_);
  }

private:
  MissionRun run_;
};

/// Where a leg's goal is and how close counts as there: the target on the way out (with the
/// role's reach), the nest on the way home.
struct LegGoal
{
  Cell cell;
  double reach = 1.0;
};
LegGoal legGoal(const World& world, const TrialParams& params, Role role, Leg leg);

/// Confirms from ground truth that the robot has reached the goal of `leg`.
using Judge = std::function<bool(Leg leg)>;

/// Drives `mission` for robot `id` until it is over.
MissionRun runMission(Simulator& sim, int id, Mission& mission, const Judge& judge);

/// A scout run from home with homing off, for tests and tools: found, steps, routes, trajectory.
struct ScoutRun
{
  bool found = false;
  int steps = 0;
  std::vector<RawTriple> raw;
  PackedRoute packed;
  std::vector<Pose> trajectory;
  std::vector<TraceEntry> trace;
};
ScoutRun runScout(const World& world, const TrialParams& params, uint64_t seed);

/// What one headless follower leg is given.
struct FollowerRunSpec
{
  std::vector<PlanStep> plan;
  std::string goal_colour;
  Cell goal_cell;
  Pose start;
  int max_ticks = 1000;
  uint64_t seed = 1;
  int turn_round_ticks = 0;  ///< > 0 turns round first (homing)
};
/// One follower leg from `spec.start` in its own simulator, on the follower's streams of the seed.
Episode runFollower(const World& world, const TrialParams& params, const FollowerRunSpec& spec);

}  // namespace core
}  // namespace lm_nav

#endif  // LM_NAV_CORE_MISSION_RUN_H
