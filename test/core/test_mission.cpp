#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "lm_nav/core/mission.h"
#include "lm_nav/core/mission_run.h"
#include "lm_nav/core/streams.h"
#include "lm_nav/lab/trial.h"
#include "lm_nav/lab/world_io.h"

namespace
{
using lm_nav::core::Action;
using lm_nav::core::Leg;
using lm_nav::core::Mission;
using lm_nav::core::MissionEvent;
using lm_nav::core::MissionStep;

/// Goes forward; believes it has arrived after `arrive_after` steps (never when negative).
class Counter : public lm_nav::core::Controller
{
public:
  explicit Counter(int arrive_after, Action action = Action::GoFwd) : arrive_after_(arrive_after), action_(action)
  {
  }
  Action step(const lm_nav::core::Observation&) override
  {
    ++steps_;
    return action_;
  }
  bool done() const override
  {
    return arrive_after_ >= 0 && steps_ > arrive_after_;
  }
  const std::string& activeAutomaton() const override
  {
    return name_;
  }
  const std::string& activeState() const override
  {
    return name_;
  }

private:
  int arrive_after_;
  Action action_;
  int steps_ = 0;
  std::string name_ = "Counter";
};

std::vector<MissionStep> runToEnd(Mission& m, int limit = 10000)
{
  std::vector<MissionStep> steps;
  for (int i = 0; i < limit && !m.over(); ++i)
    steps.push_back(m.step(lm_nav::core::Observation()));
  return steps;
}

TEST(Streams, ARunOfSeedsFitsBelow2To64OrNot)
{
  using lm_nav::core::seedsFit;
  EXPECT_TRUE(seedsFit(0, 0));
  EXPECT_TRUE(seedsFit(UINT64_MAX, 0));
  EXPECT_TRUE(seedsFit(UINT64_MAX, 1));   // the last seed itself
  EXPECT_FALSE(seedsFit(UINT64_MAX, 2));  // would wrap to 0
  EXPECT_TRUE(seedsFit(UINT64_MAX - 2, 3));
  EXPECT_FALSE(seedsFit(UINT64_MAX - 2, 4));
  EXPECT_TRUE(seedsFit(1, UINT64_MAX));  // 1 .. 2^64 - 1
  EXPECT_FALSE(seedsFit(2, UINT64_MAX));
  EXPECT_TRUE(seedsFit(0, UINT64_MAX));
}

TEST(Mission, GivesUpAfterExactlyItsBudgetOfActions)
{
  Mission m(std::make_unique<Counter>(-1), 5, {}, 0);
  const auto steps = runToEnd(m);
  // Five actions carried out, then the sixth observation ends the leg.
  ASSERT_EQ(steps.size(), 6u);
  for (size_t i = 0; i < 5; ++i)
  {
    EXPECT_EQ(steps[i].event, MissionEvent::None) << i;
    EXPECT_EQ(steps[i].leg_steps, static_cast<int>(i));
  }
  EXPECT_EQ(steps[5].event, MissionEvent::GaveUp);
  EXPECT_EQ(steps[5].leg_steps, 5);
  EXPECT_TRUE(m.over());
  EXPECT_EQ(m.step(lm_nav::core::Observation()).action, Action::Stop) << "an ended mission only stops";
}

TEST(Mission, ArrivingOnTheObservationAfterTheLastActionStillCounts)
{
  Mission m(std::make_unique<Counter>(5), 5, {}, 0);
  const auto steps = runToEnd(m);
  ASSERT_EQ(steps.size(), 6u);
  EXPECT_EQ(steps.back().event, MissionEvent::Found);
  EXPECT_EQ(steps.back().leg_steps, 5);
}

TEST(Mission, AZeroBudgetLegGivesUpAtOnce)
{
  Mission m(std::make_unique<Counter>(-1), 0, {}, 0);
  const auto steps = runToEnd(m);
  ASSERT_EQ(steps.size(), 1u);
  EXPECT_EQ(steps[0].event, MissionEvent::GaveUp);
  EXPECT_EQ(steps[0].leg_steps, 0);
}

TEST(Mission, HomingStartsOnlyWhenTheOutboundGoalIsFound)
{
  int made = 0;
  auto homing = [&made]
  {
    ++made;
    return std::make_unique<Counter>(2, Action::GoLeft);
  };
  Mission m(std::make_unique<Counter>(3), 100, homing, 100);
  std::vector<MissionStep> steps;
  while (!m.over())
  {
    steps.push_back(m.step(lm_nav::core::Observation()));
    EXPECT_EQ(made, m.leg() == Leg::Outbound ? 0 : 1);
  }
  ASSERT_EQ(steps.size(), 4u + 3u);
  EXPECT_EQ(steps[3].event, MissionEvent::Found);
  EXPECT_EQ(steps[3].leg, Leg::Outbound);
  EXPECT_EQ(steps[3].leg_steps, 3);
  EXPECT_EQ(steps[4].leg, Leg::Homing);
  EXPECT_EQ(steps[4].action, Action::GoLeft);
  EXPECT_EQ(steps[4].leg_steps, 0) << "the homing leg counts from zero";
  EXPECT_EQ(steps[6].event, MissionEvent::Home);
  EXPECT_EQ(steps[6].leg_steps, 2);

  int never = 0;
  Mission lost(
      std::make_unique<Counter>(-1), 3,
      [&never]
      {
        ++never;
        return std::make_unique<Counter>(0);
      },
      3);
  EXPECT_EQ(runToEnd(lost).back().event, MissionEvent::GaveUp);
  EXPECT_EQ(never, 0) << "no homing after giving up";
}

TEST(Mission, FollowerBudgetIsTheFullBudgetOrWhatTheScoutLeft)
{
  lm_nav::core::TrialParams p;
  p.max_ticks = 1000;
  EXPECT_EQ(p.followerBudget(990), 1000);
  p.full_budget = false;
  EXPECT_EQ(p.followerBudget(990), 10);
  EXPECT_EQ(p.followerBudget(1000), 0);
  EXPECT_EQ(p.followerBudget(0), 1000);

  // The follower's mission takes that budget: with only the remainder, a route it cannot finish
  // in 10 actions is given up after 10.
  const std::vector<lm_nav::core::PlanStep> plan;
  auto mission = lm_nav::core::followerMission(p, {}, plan, plan, 990, 1);
  const auto steps = runToEnd(*mission);
  EXPECT_EQ(steps.back().event, MissionEvent::GaveUp);
  EXPECT_EQ(steps.back().leg_steps, 10);
}

TEST(Streams, EachRoleHasItsOwnReproducibleStreams)
{
  auto first = [](lm_nav::core::Rng r) { return r.next(); };
  const auto s1 = lm_nav::core::robotStreams(7, lm_nav::core::Role::Scout);
  const auto s2 = lm_nav::core::robotStreams(7, lm_nav::core::Role::Scout);
  const auto f = lm_nav::core::robotStreams(7, lm_nav::core::Role::Follower);
  EXPECT_EQ(first(s1.sensor), first(s2.sensor));
  EXPECT_EQ(first(s1.homing), first(s2.homing));
  const uint64_t all[] = {first(s1.sensor), first(s1.control), first(s1.homing),
                          first(f.sensor),  first(f.control),  first(f.homing)};
  for (size_t i = 0; i < 6; ++i)
  {
    for (size_t j = i + 1; j < 6; ++j)
      EXPECT_NE(all[i], all[j]) << i << " and " << j;
  }
  EXPECT_NE(first(lm_nav::core::robotStreams(8, lm_nav::core::Role::Scout).sensor), first(s1.sensor));
}

TEST(Streams, IndexZeroIsTheLoneRobotsStreams)
{
  // Index 0 must be the very streams a headless trial has always used: the pinned runs rest on it.
  auto first = [](lm_nav::core::Rng r) { return r.next(); };
  const lm_nav::core::Rng base(7);
  const auto s = lm_nav::core::robotStreams(7, lm_nav::core::Role::Scout, 0);
  EXPECT_EQ(first(s.sensor), first(base.fork(1)));
  EXPECT_EQ(first(s.control), first(base.fork(2)));
  EXPECT_EQ(first(s.homing), first(base.fork(6)));
  for (const auto role : {lm_nav::core::Role::Scout, lm_nav::core::Role::Follower, lm_nav::core::Role::Walker})
  {
    const auto lone = lm_nav::core::robotStreams(7, role);
    const auto zero = lm_nav::core::robotStreams(7, role, 0);
    EXPECT_EQ(first(lone.sensor), first(zero.sensor));
    EXPECT_EQ(first(lone.control), first(zero.control));
    EXPECT_EQ(first(lone.homing), first(zero.homing));
  }
}

TEST(Streams, EveryRobotOfARoleHasStreamsOfItsOwn)
{
  auto first = [](lm_nav::core::Rng r) { return r.next(); };
  using lm_nav::core::Role;
  std::vector<uint64_t> all;
  for (const auto role : {Role::Scout, Role::Follower})
  {
    for (const uint32_t index : {0u, 1u, 2u, 0xffffffffu})
    {
      const auto s = lm_nav::core::robotStreams(7, role, index);
      all.insert(all.end(), {first(s.sensor), first(s.control), first(s.homing)});
      // Reproducible: the same robot gets the same numbers again.
      EXPECT_EQ(first(lm_nav::core::robotStreams(7, role, index).sensor), first(s.sensor));
    }
  }
  for (size_t i = 0; i < all.size(); ++i)
  {
    for (size_t j = i + 1; j < all.size(); ++j)
      EXPECT_NE(all[i], all[j]) << i << " and " << j;
  }
  // Another trial seed moves the later robots too.
  EXPECT_NE(first(lm_nav::core::robotStreams(8, Role::Scout, 1).sensor),
            first(lm_nav::core::robotStreams(7, Role::Scout, 1).sensor));
}

TEST(Mission, TrialHomingContinuesTheRobotsOwnSensorStream)
{
  // With noise, homing depends on the stream the robot's simulator has used so far: the trial's
  // homing leg is the same as driving the whole mission in one simulator by hand.
  const lm_nav::core::World world = lm_nav::lab::loadWorld(std::string(LM_NAV_CONFIG_DIR) + "/worlds/default.yaml");
  lm_nav::core::TrialParams p;
  p.sim.sensors.bearing_noise_deg = 4;
  p.sim.sensors.distance_noise_pct = 10;
  const uint64_t seed = 3;
  const lm_nav::lab::TrialResult r = lm_nav::lab::runTrial(world, p, seed);
  ASSERT_TRUE(r.scout_found);
  ASSERT_TRUE(r.scout_home_run);

  lm_nav::core::Simulator sim(world, p.sim, lm_nav::core::robotStreams(seed, lm_nav::core::Role::Scout).sensor);
  const int id = sim.addRobot(lm_nav::core::poseAt(world.home().cell, world.home().heading_deg));
  auto m = lm_nav::core::scoutMission(p, {world.target()->colour, world.home().nest_colour}, seed);
  const lm_nav::core::MissionRun run = lm_nav::core::runMission(sim, id, *m, [](Leg) { return true; });
  ASSERT_EQ(run.homing.trace.size(), r.scout_home.trace.size());
  for (size_t i = 0; i < run.homing.trace.size(); ++i)
  {
    ASSERT_EQ(run.homing.trace[i].tick, r.scout_home.trace[i].tick) << i;
    ASSERT_EQ(run.homing.trace[i].action, r.scout_home.trace[i].action) << i;
  }
  // Homing ticks carry on from the scout's last tick: one clock per robot, as in lm_sim.
  EXPECT_EQ(r.scout_home.trace.front().tick, r.scout.trace.back().tick);
}
}  // namespace

namespace
{
using lm_nav::core::LegRecorder;
using lm_nav::core::LegTick;
using lm_nav::core::MissionEvent;

TEST(LegRecorder, CountsStepsAndSearchesThenOpensTheHomingLegAtTheOutboundEnd)
{
  LegRecorder legs;
  int judged = 0;
  const auto yes = [&] { return ++judged, true; };
  EXPECT_EQ(legs.record(true, MissionEvent::None, false, yes), LegTick::Acted);
  EXPECT_EQ(legs.record(false, MissionEvent::None, false, yes), LegTick::Acted);
  EXPECT_EQ(judged, 0) << "the goal is judged at a leg's end only";
  EXPECT_EQ(legs.record(true, MissionEvent::Found, false, yes), LegTick::Homing);
  EXPECT_EQ(judged, 1);
  EXPECT_FALSE(legs.outbound());
  EXPECT_EQ(legs.record(false, MissionEvent::None, false, yes), LegTick::Acted);
  EXPECT_EQ(legs.record(false, MissionEvent::Home, true, [] { return false; }), LegTick::Ended);
  const auto& run = legs.run();
  EXPECT_EQ(run.outbound.steps, 2) << "the tick of the event carries out no action";
  EXPECT_EQ(run.outbound.search_ticks, 2) << "the event's tick searched too";
  EXPECT_TRUE(run.outbound.done);
  EXPECT_EQ(run.outbound.end, MissionEvent::Found);
  EXPECT_TRUE(run.homing_run);
  EXPECT_EQ(run.homing.steps, 1);
  EXPECT_FALSE(run.homing.done) << "claimed home, but the judge says no";
  EXPECT_EQ(run.homing.end, MissionEvent::Home);
}

TEST(LegRecorder, AGivenUpLegIsNeverJudgedAndAnEventThatEndsTheMissionOpensNoLeg)
{
  LegRecorder legs;
  bool asked = false;
  EXPECT_EQ(legs.record(false, MissionEvent::GaveUp, true, [&] { return asked = true; }), LegTick::Ended);
  EXPECT_FALSE(asked);
  EXPECT_FALSE(legs.run().outbound.done);
  EXPECT_EQ(legs.run().outbound.steps, 0) << "a zero-step leg";
  EXPECT_FALSE(legs.run().homing_run);
  EXPECT_TRUE(legs.outbound());
  LegRecorder found;
  EXPECT_EQ(found.record(false, MissionEvent::Found, true, [] { return true; }), LegTick::Ended)
      << "found with homing off: the mission is over";
  EXPECT_FALSE(found.run().homing_run);
}
}  // namespace
