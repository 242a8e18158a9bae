#include "lm_nav/core/mission_run.h"

#include <stdexcept>

#include "lm_nav/core/follower.h"
#include "lm_nav/core/streams.h"

namespace lm_nav
{
namespace core
{
LegTick LegRecorder::record(bool searching, MissionEvent event, bool over, const std::function<bool()>& reached)
{
  Episode& e = leg();
  e.search_ticks += searching ? 1 : 0;
  if (event == MissionEvent::None)
  {
    ++e.steps;
    return LegTick::Acted;
  }
  e.end = event;
  e.done = event != MissionEvent::GaveUp && reached();
  if (over || !outbound())
    return LegTick::Ended;
  run_.homing_run = true;
  return LegTick::Homing;
}

LegGoal legGoal(const World& world, const TrialParams& params, Role role, Leg leg)
{
  if (leg == Leg::Outbound)
    return {world.target()->cell, role == Role::Scout ? params.scout.reach : params.follower.reach};
  return {world.home().cell, params.follower.reach};
}

MissionRun runMission(Simulator& sim, int id, Mission& mission, const Judge& judge)
{
  LegRecorder legs;
  legs.leg().trajectory.push_back(sim.pose(id));
  while (!mission.over())
  {
    const Observation obs = sim.observe(id);
    const MissionStep s = mission.step(obs);
    legs.leg().trace.push_back(TraceEntry{obs.tick, s.automaton, s.state, s.action, s.current_point, s.searching});
    switch (legs.record(s.searching, s.event, mission.over(), [&] { return judge(s.leg); }))
    {
      case LegTick::Acted:
        sim.apply(id, s.action);
        sim.advance();
        legs.leg().trajectory.push_back(sim.pose(id));
        break;
      case LegTick::Homing:
        legs.leg().trajectory.push_back(sim.pose(id));
        break;
      case LegTick::Ended:
        break;
    }
  }
  return legs.take();
}

ScoutRun runScout(const World& world, const TrialParams& params, uint64_t seed)
{
  if (!world.target())
    throw std::invalid_argument("runScout: the world has no target");
  TrialParams p = params;
  p.homing = false;
  const Scout* scout = nullptr;
  auto mission = scoutMission(p, {world.target()->colour, world.home().nest_colour}, seed, &scout);
  Simulator sim(world, p.sim, robotStreams(seed, Role::Scout).sensor);
  const int id = sim.addRobot(poseAt(world.home().cell, world.home().heading_deg));
  MissionRun m =
      runMission(sim, id, *mission, [&](Leg) { return sim.reached(id, world.target()->cell, p.scout.reach); });
  ScoutRun run;
  run.found = m.outbound.done;
  run.steps = m.outbound.steps;
  run.raw = scout->rawRoute();
  run.packed = scout->packedRoute();
  run.trajectory = std::move(m.outbound.trajectory);
  run.trace = std::move(m.outbound.trace);
  return run;
}

Episode runFollower(const World& world, const TrialParams& params, const FollowerRunSpec& spec)
{
  params.validate();
  const RobotStreams streams = robotStreams(spec.seed, Role::Follower);
  Simulator sim(world, params.sim, streams.sensor);
  const int id = sim.addRobot(spec.start);
  Mission mission(
      std::make_unique<Follower>(spec.plan, spec.goal_colour, params.follower, streams.control, spec.turn_round_ticks),
      spec.max_ticks, {}, 0);
  return runMission(sim, id, mission, [&](Leg) { return sim.reached(id, spec.goal_cell, params.follower.reach); })
      .outbound;
}

}  // namespace core
}  // namespace lm_nav
