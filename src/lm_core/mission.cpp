#include "lm_nav/core/mission.h"

#include <stdexcept>

#include "lm_nav/core/follower.h"
#include "lm_nav/core/streams.h"

namespace lm_nav
{
namespace core
{
const char* toString(Leg leg)
{
  switch (leg)
  {
    case Leg::Outbound:
      return "outbound";
    case Leg::Homing:
      return "homing";
    case Leg::Over:
      return "over";
  }
  return "?";
}

const char* toString(MissionEvent e)
{
  switch (e)
  {
    case MissionEvent::None:
      return "none";
    case MissionEvent::Found:
      return "found";
    case MissionEvent::Home:
      return "home";
    case MissionEvent::GaveUp:
      return "gave_up";
  }
  return "?";
}

Mission::Mission(std::unique_ptr<Controller> outbound, int outbound_budget, HomingFactory homing, int homing_budget)
  : outbound_(std::move(outbound)), make_homing_(std::move(homing)), budgets_{outbound_budget, homing_budget}
{
  if (!outbound_)
    throw std::invalid_argument("Mission: no outbound controller");
  if (outbound_budget < 0 || homing_budget < 0)
    throw std::invalid_argument("Mission: a budget is negative");
}

Controller& Mission::current()
{
  return leg_ == Leg::Homing ? *homing_ : *outbound_;
}

MissionStep Mission::step(const Observation& obs)
{
  MissionStep s;
  s.leg = leg_;
  if (leg_ == Leg::Over)
    return s;
  Controller& c = current();
  s.action = c.step(obs);
  s.automaton = c.activeAutomaton();
  s.state = c.activeState();
  s.current_point = c.currentPoint();
  s.searching = c.searching();
  s.leg_steps = leg_steps_;
  // The budget is the number of actions: a leg may still arrive on the observation after its last.
  if (c.done())
  {
    s.event = leg_ == Leg::Outbound ? MissionEvent::Found : MissionEvent::Home;
    if (leg_ == Leg::Outbound && make_homing_)
    {
      homing_ = make_homing_();
      leg_ = Leg::Homing;
    }
    else
    {
      leg_ = Leg::Over;
    }
    leg_steps_ = 0;
  }
  else if (leg_steps_ >= budgets_[leg_ == Leg::Homing ? 1 : 0])
  {
    s.event = MissionEvent::GaveUp;
    leg_ = Leg::Over;
  }
  else
  {
    ++leg_steps_;
  }
  return s;
}

std::unique_ptr<Controller> homingFollower(std::vector<PlanStep> plan, const TrialParams& params,
                                           const MissionGoals& goals, Rng rng)
{
  return std::make_unique<Follower>(std::move(plan), goals.nest_colour, params.follower, rng,
                                    turnRoundTicks(params.sim.kinematics));
}

std::unique_ptr<Mission> scoutMission(const TrialParams& params, const MissionGoals& goals, uint64_t seed,
                                      const Scout** scout_out, uint32_t index)
{
  params.validate();
  ScoutParams sp = params.scout;
  sp.target_colour = goals.target_colour;
  RobotStreams streams = robotStreams(seed, Role::Scout, index);
  auto scout = std::make_unique<Scout>(sp, streams.control);
  const Scout* scout_ptr = scout.get();
  if (scout_out)
    *scout_out = scout_ptr;
  Mission::HomingFactory homing;
  if (params.homing)
  {
    homing = [scout_ptr, params, goals, rng = streams.homing]
    { return homingFollower(followerPlan(scout_ptr->packedRoute(), params.follower, true), params, goals, rng); };
  }
  return std::make_unique<Mission>(std::move(scout), params.max_ticks, std::move(homing), params.max_ticks);
}

std::unique_ptr<Mission> followerMission(const TrialParams& params, const MissionGoals& goals,
                                         std::vector<PlanStep> plan, std::vector<PlanStep> homing_plan, int scout_steps,
                                         uint64_t seed, uint32_t index)
{
  params.validate();
  return followerMission(params, goals, std::move(plan), std::move(homing_plan),
                         LegBudgets{params.followerBudget(scout_steps), params.max_ticks}, seed, index);
}

std::unique_ptr<Mission> followerMission(const TrialParams& params, const MissionGoals& goals,
                                         std::vector<PlanStep> plan, std::vector<PlanStep> homing_plan,
                                         LegBudgets budgets, uint64_t seed, uint32_t index)
{
  params.validate();
  RobotStreams streams = robotStreams(seed, Role::Follower, index);
  auto follower = std::make_unique<Follower>(std::move(plan), goals.target_colour, params.follower, streams.control);
  Mission::HomingFactory homing;
  if (params.homing)
  {
    homing = [homing_plan = std::move(homing_plan), params, goals, rng = streams.homing]
    { return homingFollower(homing_plan, params, goals, rng); };
  }
  return std::make_unique<Mission>(std::move(follower), budgets.outbound, std::move(homing), budgets.homing);
}

}  // namespace core
}  // namespace lm_nav
