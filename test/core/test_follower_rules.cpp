// The follower's rules beyond the paper (spent marking, the spiral, backtracking, wall following), each against its
// switch.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "lm_nav/core/mission_run.h"
#include "lm_nav_test/error_of.h"

namespace
{
TEST(Follower, SpentMarkingDecidesWhetherAReachedMoveToStartsAgain)
{
  lm_nav::core::World w(40, 60, lm_nav::core::Topology::Bounded);
  w.setHome(lm_nav::core::Home{{20, 5}, 90.0, "nest"});
  w.addLandmark({{27, 22}, "C", {}});
  w.setTarget({"food", {20, 55}});
  const lm_nav::core::PackedRoute route({{1, lm_nav::core::Direction::FR, 15, lm_nav::core::Direction::F, "C"}},
                                        "food");
  for (const bool spent : {true, false})
  {
    lm_nav::core::TrialParams p;
    p.follower.spent = spent;
    p.follower.backtrack_after = 0;  // backtracking acts on a spent record again, by design
    const auto e = lm_nav::core::runFollower(w, p,
                                             {route.plan(lm_nav::core::FrontSides::Bypass), "food", w.target()->cell,
                                              lm_nav::core::poseAt(w.home().cell, 90.0), 300, 2});
    size_t t = 0;
    while (t < e.trace.size() && !(e.trace[t].automaton == "MoveTo" && e.trace[t].state == "T"))
      ++t;
    ASSERT_LT(t + 1, e.trace.size()) << "MoveTo never reached C";
    // The tick after: a spent record is not acted on, so the robot searches; otherwise MoveTo
    // starts again on the same record, still in view.
    size_t again = 0;
    for (size_t k = t + 1; k < e.trace.size(); ++k)
      again += e.trace[k].automaton == "MoveTo";
    if (spent)
      EXPECT_EQ(again, 0u);
    else
      EXPECT_GT(again, 0u);
  }
}

TEST(Follower, ThePapersPlainCircleStaysInASmallBox)
{
  // around_growth = 0: AroundL/AroundR on the spot; with no landmark in view the follower circles
  // within a few cells of where it started, for the whole budget.
  lm_nav::core::World w(60, 60, lm_nav::core::Topology::Bounded);
  w.setHome(lm_nav::core::Home{{30, 30}, 90.0, "nest"});
  w.setTarget({"food", {55, 55}});
  lm_nav::core::TrialParams p;
  p.follower.behaviours.around_growth = 0;
  const auto e = lm_nav::core::runFollower(
      w, p, {{}, "food", w.target()->cell, lm_nav::core::poseAt(w.home().cell, 90.0), 400, 1});
  EXPECT_FALSE(e.done);
  EXPECT_EQ(e.steps, 400);
  EXPECT_EQ(e.search_ticks, 401) << "every tick, the last observation included, is a search";
  for (const auto& pose : e.trajectory)
    EXPECT_LT(std::hypot(pose.x - 30.5, pose.y - 30.5), 6.0);
  p.follower.behaviours.around_growth = 3;
  const auto spiral = lm_nav::core::runFollower(
      w, p, {{}, "food", w.target()->cell, lm_nav::core::poseAt(w.home().cell, 90.0), 400, 1});
  double far = 0;
  for (const auto& pose : spiral.trajectory)
    far = std::max(far, std::hypot(pose.x - 30.5, pose.y - 30.5));
  EXPECT_GT(far, 10.0) << "the spiral widens";
}

TEST(Follower, HomeWalkGoesStraightUntilTheScoutsFirstSighting)
{
  // The route's first sighting began at step 6: the follower walks 5 ticks straight out of home
  // before anything else, and not at all with the rule off.
  lm_nav::core::World w(40, 60, lm_nav::core::Topology::Bounded);
  w.setHome(lm_nav::core::Home{{20, 5}, 90.0, "nest"});
  w.addLandmark({{20, 40}, "far", {}});
  w.setTarget({"food", {20, 55}});
  const lm_nav::core::PackedRoute route({{6, lm_nav::core::Direction::F, 30, lm_nav::core::Direction::F, "far"}},
                                        "food");
  for (const int cap : {30, 3, 0})
  {
    lm_nav::core::TrialParams p;
    p.follower.home_walk_cap = cap;
    p.sim.sensors.view_range = 10;  // "far" is out of view from home
    const auto e = lm_nav::core::runFollower(w, p,
                                             {route.plan(lm_nav::core::FrontSides::Bypass), "food", w.target()->cell,
                                              lm_nav::core::poseAt(w.home().cell, 90.0), 10, 1});
    const size_t walked = static_cast<size_t>(std::min(cap, 5));
    for (size_t i = 0; i < walked; ++i)
    {
      EXPECT_EQ(e.trace[i].automaton, "HomeWalk") << "cap " << cap << " tick " << i;
      EXPECT_EQ(e.trace[i].action, lm_nav::core::Action::GoFwd);
    }
    EXPECT_NE(e.trace[walked].automaton, "HomeWalk") << "cap " << cap;
    EXPECT_DOUBLE_EQ(e.trajectory[walked].y, 5.5 + static_cast<double>(walked));
  }
}

TEST(Follower, TheSpiralKeepsWideningWhileTheFollowerReturnsToTheSameRecord)
{
  // A follower that keeps coming back to one bypassed landmark: with the phase kept, its search
  // reaches farther than with every return restarting the smallest circle.
  lm_nav::core::World w(80, 80, lm_nav::core::Topology::Bounded);
  w.setHome(lm_nav::core::Home{{40, 30}, 90.0, "nest"});
  w.addLandmark({{40, 40}, "X", {}});
  w.setTarget({"food", {75, 75}});
  const lm_nav::core::PackedRoute route({{1, lm_nav::core::Direction::F, 20, lm_nav::core::Direction::R, "X"}}, "food");
  double reach[2] = {0, 0};
  for (const bool keep : {false, true})
  {
    lm_nav::core::TrialParams p;
    p.follower.search_keeps_phase = keep;
    p.sim.sensors.view_range = 12;
    const auto e = lm_nav::core::runFollower(w, p,
                                             {route.plan(lm_nav::core::FrontSides::Bypass), "food", w.target()->cell,
                                              lm_nav::core::poseAt(w.home().cell, 90.0), 600, 2});
    for (const auto& pose : e.trajectory)
      reach[keep] = std::max(reach[keep], std::hypot(pose.x - 40.5, pose.y - 40.5));
  }
  EXPECT_GT(reach[1], reach[0] + 3.0) << "kept " << reach[1] << ", restarted " << reach[0];
}

TEST(Follower, BacktrackActsOnASpentRecordAgainOnlyAfterTheLostTicks)
{
  // Record 0 ("a") and record 1 ("b") are both in view from home: the follower acts on "b" (the
  // later one), reaches it (spent) and is lost, with nothing later on the route. Only backtracking
  // acts on a record at or before "b" again, and not before backtrack_after ticks since.
  lm_nav::core::World w(40, 60, lm_nav::core::Topology::Bounded);
  w.setHome(lm_nav::core::Home{{20, 5}, 90.0, "nest"});
  w.addLandmark({{12, 8}, "a", {}});
  w.addLandmark({{20, 14}, "b", {}});
  w.setTarget({"food", {35, 55}});
  const lm_nav::core::PackedRoute route({{1, lm_nav::core::Direction::FL, 2, lm_nav::core::Direction::FL, "a"},
                                         {3, lm_nav::core::Direction::F, 10, lm_nav::core::Direction::F, "b"}},
                                        "food");
  for (const int after : {0, 20, 60, 100000})
  {
    lm_nav::core::TrialParams p;
    p.follower.backtrack_after = after;
    const auto e = lm_nav::core::runFollower(w, p,
                                             {route.plan(lm_nav::core::FrontSides::Bypass), "food", w.target()->cell,
                                              lm_nav::core::poseAt(w.home().cell, 90.0), 300, 3});
    size_t reached = 0;
    while (reached < e.trace.size() && !(e.trace[reached].automaton == "MoveTo" && e.trace[reached].state == "T"))
      ++reached;
    ASSERT_LT(reached, e.trace.size()) << "after " << after << ": MoveTo never reached b";
    ASSERT_EQ(e.trace[reached].current_point, 1) << "the later record first";
    size_t again = reached + 1;
    while (again < e.trace.size() && e.trace[again].automaton != "MoveTo")
      ++again;
    if (after == 0 || after == 100000)
      EXPECT_EQ(again, e.trace.size()) << "after " << after << ": never acted on again";
    else
    {
      ASSERT_LT(again, e.trace.size()) << "after " << after << ": acted on again";
      EXPECT_GE(again - reached, static_cast<size_t>(after)) << "not before the lost ticks";
      EXPECT_LE(e.trace[again].current_point, 1);
    }
  }
}

TEST(Follower, WallFollowingGetsRoundAWallBetweenItAndASeenTarget)
{
  // The target is in view straight ahead beyond a wide wall (no occlusion, so it stays seen).
  // Following the wall takes the follower round its end; Reflex alone only bounces off it.
  lm_nav::core::World w(60, 60, lm_nav::core::Topology::Bounded);
  w.setHome(lm_nav::core::Home{{30, 5}, 90.0, "nest"});
  w.setObstacleBlocks({{18, 15, 25, 1}});
  w.setTarget({"food", {30, 28}});
  int steps[3] = {0, 0, 0};
  bool followed[3] = {false, false, false};
  const int limits[3] = {0, 1, 200};
  for (int i = 0; i < 3; ++i)
  {
    lm_nav::core::TrialParams p;
    p.sim.sensors.occlusion = false;
    p.sim.sensors.view_range = 30;
    p.follower.wall_follow = limits[i];
    const auto e = lm_nav::core::runFollower(
        w, p, {{}, "food", w.target()->cell, lm_nav::core::poseAt(w.home().cell, 90.0), 400, 5});
    steps[i] = e.done ? e.steps : 100000;
    for (const auto& t : e.trace)
      followed[i] = followed[i] || t.automaton.rfind("WallFollow", 0) == 0;
  }
  EXPECT_FALSE(followed[0]) << "off: Reflex only";
  EXPECT_TRUE(followed[1]);
  EXPECT_TRUE(followed[2]);
  EXPECT_LT(steps[2], 120) << "round a 25-cell wall by following it";
  EXPECT_LT(steps[2], steps[0]) << "Reflex alone: " << steps[0];
}

TEST(Follower, NewRuleParametersAreChecked)
{
  using lm_nav::test::errorOf;
  lm_nav::core::FollowerParams p;
  p.backtrack_after = -1;
  EXPECT_EQ(errorOf<std::invalid_argument>([&] { p.validate(); }), "parameter 'backtrack_after' = -1: must be >= 0");
  p = lm_nav::core::FollowerParams();
  p.wall_follow = -1;
  EXPECT_EQ(errorOf<std::invalid_argument>([&] { p.validate(); }), "parameter 'wall_follow' = -1: must be >= 0");
  p = lm_nav::core::FollowerParams();
  p.wall_hug = 0;
  EXPECT_EQ(errorOf<std::invalid_argument>([&] { p.validate(); }), "parameter 'wall_hug' = 0: must be >= 1");
}
}  // namespace
