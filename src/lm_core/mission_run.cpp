#include "lm_nav/core/mission_run.h"

#include <stdexcept>

#include "lm_nav/core/follower.h"
#include "lm_nav/core/streams.h"

namespace lm_nav
{
namespace core
{
MissionRun runMission(Simulator& sim, int id, Mission& mission, const Judge& judge)
{
  MissionRun run;
  Episode* leg = &run.outbound;
  leg->trajectory.push_back(sim.pose(id));
  while (!mission.over())
  {
    const Observation obs = sim.observe(id);
    const MissionStep s = mission.step(obs);
    leg->trace.push_back(TraceEntry{obs.tick, s.automaton, s.state, s.action, s.current_point, s.searching});
    leg->search_ticks += s.searching ? 1 : 0;
    if (s.event == MissionEvent::None)
    {
      sim.apply(id, s.action);
      sim.advance();
      leg->trajectory.push_back(sim.pose(id));
      continue;
    }
    leg->end = s.event;
    leg->steps = s.leg_steps;
    leg->done = s.event != MissionEvent::GaveUp && judge(s.leg);
    if (mission.leg() == Leg::Homing && leg == &run.outbound)
    {
      run.homing_run = true;
      leg = &run.homing;
      leg->trajectory.push_back(sim.pose(id));
    }
  }
  return run;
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
