#include "lm_nav/lab/trial.h"

#include <stdexcept>

#include "lm_nav/core/streams.h"

namespace lm_nav
{
namespace lab
{
using namespace core;

const char* toString(RouteClass c)
{
  switch (c)
  {
    case RouteClass::Short:
      return "short";
    case RouteClass::Medium:
      return "medium";
    case RouteClass::Long:
      return "long";
  }
  return "?";
}

RouteClass routeClassOf(int steps)
{
  if (steps <= 150)
    return RouteClass::Short;
  if (steps <= 250)
    return RouteClass::Medium;
  return RouteClass::Long;
}

namespace
{
/// A robot of `role` drives `mission` from home in its own simulator (its own sensor stream), as
/// lm_sim runs each robot; the judge checks the target on the way out and the nest on the way home.
MissionRun runFromHome(const World& world, const TrialParams& params, uint64_t seed, Role role, Mission& mission)
{
  Simulator sim(world, params.sim, robotStreams(seed, role).sensor);
  const int id = sim.addRobot(poseAt(world.home().cell, world.home().heading_deg));
  return runMission(sim, id, mission,
                    [&](Leg leg)
                    {
                      const LegGoal goal = legGoal(world, params, role, leg);
                      return sim.reached(id, goal.cell, goal.reach);
                    });
}
}  // namespace

void setScoutFigures(TrialResult& r, const MissionRun& scout)
{
  r.scout_found = scout.outbound.done;
  r.scout_steps = scout.outbound.steps;
  r.route_class = routeClassOf(r.scout_steps);
  r.scout_home_run = scout.homing_run;
  r.scout_homed = scout.homing.done;
  r.scout_home_steps = scout.homing.steps;
}

FollowerOutcome followerOutcome(FollowerKind kind, const MissionRun& run, int scout_steps, int max_ticks)
{
  FollowerOutcome o;
  o.kind = kind;
  o.success = run.outbound.done;
  o.steps = run.outbound.steps;
  o.lost_ticks = run.outbound.search_ticks;
  o.success_in_remaining = o.success && o.steps <= max_ticks - scout_steps;
  o.home_run = run.homing_run;
  o.homed = run.homing.done;
  o.home_steps = run.homing.steps;
  return o;
}

TrialParams withSensing(const TrialParams& params, std::shared_ptr<vision::PerceptionStats> perception)
{
  TrialParams p = params;
  if (p.sim.sensing == Sensing::Camera && !p.sim.locator)
    p.sim.locator = vision::cameraLocator(p.sim.camera, p.sim.sensors, std::move(perception));
  return p;
}

TrialResult runTrial(const World& world, const TrialParams& given, uint64_t seed,
                     const std::vector<FollowerKind>& followers)
{
  const TrialParams params = withSensing(given);
  params.validate();
  if (!world.target())
    throw std::invalid_argument("runTrial: the world has no target");
  const MissionGoals goals{world.target()->colour, world.home().nest_colour};
  TrialResult r;
  r.seed = seed;

  const Scout* scout = nullptr;
  const auto scout_mission = scoutMission(params, goals, seed, &scout);
  MissionRun s = runFromHome(world, params, seed, Role::Scout, *scout_mission);
  setScoutFigures(r, s);
  r.scout.found = r.scout_found;
  r.scout.steps = r.scout_steps;
  r.scout.raw = scout->rawRoute();
  r.scout.packed = scout->packedRoute();
  r.scout.trajectory = std::move(s.outbound.trajectory);
  r.scout.trace = std::move(s.outbound.trace);
  r.raw_points = r.scout.raw.size();
  r.packed_points = r.scout.packed.size();
  r.scout_home = std::move(s.homing);
  if (!r.scout_found)
    return r;

  try
  {
    r.wire = wireCost(r.scout.packed, r.scout.raw, r.scout_steps);
  }
  catch (const std::invalid_argument&)
  {
    r.wire = WireCost();  // beyond the compact format's limits: not measured
  }
  ScoutHandover handover;
  handover.route = &r.scout.packed;
  handover.scout_steps = r.scout_steps;
  for (size_t i = 0; i < static_cast<size_t>(r.scout_steps); ++i)
    handover.actions.push_back(r.scout.trace[i].action);
  // Every follower is judged against the scout's path and its route's landmarks.
  const RouteCorridor corridor(world, r.scout.trajectory);
  const RouteLandmarks landmarks(world, params.sim.sensors, r.scout.packed);
  r.scout_blind_ticks = landmarks.blindTicks(r.scout.trajectory, static_cast<size_t>(r.scout_steps));
  MissionGoals follower_goals = goals;
  follower_goals.target_colour = r.scout.packed.targetColour();
  for (FollowerKind kind : followers)
  {
    Role role = Role::Follower;
    const auto mission = followerMissionOf(kind, params, follower_goals, handover, seed, &role);
    MissionRun f = runFromHome(world, params, seed, role, *mission);
    FollowerOutcome o = followerOutcome(kind, f, r.scout_steps, params.max_ticks);
    if (kind == FollowerKind::Route && o.lost_ticks > 0)
      o.search = splitSearch(world, params.sim.sensors, followerPlan(r.scout.packed, params.follower), f.outbound.trace,
                             f.outbound.trajectory);
    o.off_route_ticks = corridor.offTicks(f.outbound.trajectory, static_cast<size_t>(o.steps));
    o.blind_ticks = landmarks.blindTicks(f.outbound.trajectory, static_cast<size_t>(o.steps));
    o.run = std::move(f.outbound);
    o.home = std::move(f.homing);
    r.followers.push_back(std::move(o));
  }
  return r;
}

const FollowerOutcome* TrialResult::follower(FollowerKind kind) const
{
  for (const FollowerOutcome& o : followers)
  {
    if (o.kind == kind)
      return &o;
  }
  return nullptr;
}

}  // namespace lab
}  // namespace lm_nav
