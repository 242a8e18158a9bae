// A robot's whole mission, the one sequence the headless trials and the ROS nodes all drive: the
// scout explores until it finds the target, the follower follows the packed route to it; then,
// with homing, either goes home by the reversed route. Each tick takes an observation and gives
// an action and an event; nothing else crosses.
#ifndef LM_NAV_CORE_MISSION_H
#define LM_NAV_CORE_MISSION_H

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "lm_nav/core/controller.h"
#include "lm_nav/core/route.h"
#include "lm_nav/core/scout.h"
#include "lm_nav/core/trial_params.h"

namespace lm_nav
{
namespace core
{
/// The legs of a mission, in order.
enum class Leg
{
  Outbound,  ///< to the target
  Homing,    ///< back to the nest
  Over
};
const char* toString(Leg leg);

/// What a tick ended. Any event but None ends the leg at that tick: its action is not carried out
/// (the robot stays where it is for the next leg's first observation).
enum class MissionEvent
{
  None,
  Found,  ///< the outbound goal (the target) is reached
  Home,   ///< the nest is reached
  GaveUp  ///< the leg's budget is spent: the mission is over
};
const char* toString(MissionEvent e);

/// One tick of a mission.
struct MissionStep
{
  Action action = Action::Stop;
  MissionEvent event = MissionEvent::None;
  Leg leg = Leg::Outbound;  ///< the leg this tick belonged to
  int leg_steps = 0;        ///< the leg's actions so far; at an event, the leg's total
  std::string automaton;
  std::string state;
  int current_point = -1;
  bool searching = false;  ///< the controller was searching (no route landmark to act on)
};

/// What a mission's goals are called in its world.
struct MissionGoals
{
  std::string target_colour = "food";
  std::string nest_colour = "nest";
};

class Mission
{
public:
  /// Makes the homing controller when the outbound leg has been found (the scout's route exists
  /// only then).
  using HomingFactory = std::function<std::unique_ptr<Controller>()>;

  /// A mission of an outbound controller with `outbound_budget` actions, then, when `homing` is
  /// set, its homing controller with `homing_budget`.
  Mission(std::unique_ptr<Controller> outbound, int outbound_budget, HomingFactory homing, int homing_budget);
  Mission(const Mission&) = delete;
  Mission& operator=(const Mission&) = delete;

  MissionStep step(const Observation& obs);

  Leg leg() const
  {
    return leg_;
  }
  bool over() const
  {
    return leg_ == Leg::Over;
  }
  /// The controller of the outbound leg (the scout's, for its route).
  const Controller& outbound() const
  {
    return *outbound_;
  }

private:
  Controller& current();

  std::unique_ptr<Controller> outbound_;
  std::unique_ptr<Controller> homing_;
  HomingFactory make_homing_;
  int budgets_[2];
  Leg leg_ = Leg::Outbound;
  int leg_steps_ = 0;
};

/// The scout's mission for the trial with `seed`: Reflex over Walk until the target is found,
/// then (params.homing) home by its own reversed route. `scout` (optional) receives the scout, for
/// its route. `index` numbers the scouts of one world (robotStreams); 0 is the headless one.
std::unique_ptr<Mission> scoutMission(const TrialParams& params, const MissionGoals& goals, uint64_t seed,
                                      const Scout** scout = nullptr, uint32_t index = 0);

/// The follower's mission for the trial with `seed`: `plan` to the target within the budget left
/// after a scout of `scout_steps`, then (params.homing) home by `homing_plan`. `index` numbers the
/// followers of one world (robotStreams); 0 is the headless one.
std::unique_ptr<Mission> followerMission(const TrialParams& params, const MissionGoals& goals,
                                         std::vector<PlanStep> plan, std::vector<PlanStep> homing_plan, int scout_steps,
                                         uint64_t seed, uint32_t index = 0);

/// The one way a robot goes home: a follower on `plan` (a route reversed) to the nest, turning
/// round first, with the homing stream `rng`.
std::unique_ptr<Controller> homingFollower(std::vector<PlanStep> plan, const TrialParams& params,
                                           const MissionGoals& goals, Rng rng);

/// A mission's budgets: the outbound leg's actions, then the homing leg's.
struct LegBudgets
{
  int outbound = 1000;
  int homing = 1000;
};
/// followerMission() with budgets of the caller's (a forager of a colony takes its budget from
/// the route it follows).
std::unique_ptr<Mission> followerMission(const TrialParams& params, const MissionGoals& goals,
                                         std::vector<PlanStep> plan, std::vector<PlanStep> homing_plan,
                                         LegBudgets budgets, uint64_t seed, uint32_t index = 0);

}  // namespace core
}  // namespace lm_nav

#endif  // LM_NAV_CORE_MISSION_H
