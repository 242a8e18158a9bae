#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "lm_nav/core/follower.h"
#include "lm_nav/core/mission_run.h"
#include "lm_nav/lab/generator.h"
#include "lm_nav/lab/trial.h"
#include "lm_nav_test/error_of.h"

using lm_nav::core::Action;
using lm_nav::core::Cell;
using lm_nav::core::Direction;
using lm_nav::core::Pose;
using lm_nav::core::RouteBehaviour;

namespace
{
/// One follower leg from home facing north, as the tests before the mission driver ran it.
lm_nav::core::Episode follow(const lm_nav::core::World& w, const std::vector<lm_nav::core::PlanStep>& plan,
                             int max_ticks, uint64_t seed, const lm_nav::core::SimParams& sim,
                             const lm_nav::core::FollowerParams& fp)
{
  lm_nav::core::TrialParams params;
  params.sim = sim;
  params.follower = fp;
  return lm_nav::core::runFollower(
      w, params, {plan, "food", w.target()->cell, lm_nav::core::poseAt(w.home().cell, 90.0), max_ticks, seed});
}

lm_nav::core::World corridorWorld()
{
  lm_nav::core::World w(40, 60, lm_nav::core::Topology::Bounded);
  w.setHome(lm_nav::core::Home{{20, 5}, 90.0, "nest"});
  return w;
}

/// Which side of the robot's motion a landmark is on at the closest approach: +1 left, -1 right.
int sideAtClosestApproach(const std::vector<Pose>& traj, Cell lm, size_t* at = nullptr)
{
  const double lx = lm.x + 0.5, ly = lm.y + 0.5;
  size_t best = 1;
  double best_d = 1e9;
  for (size_t i = 1; i < traj.size(); ++i)
  {
    const double d = std::hypot(traj[i].x - lx, traj[i].y - ly);
    const bool moved = traj[i].x != traj[i - 1].x || traj[i].y != traj[i - 1].y;
    if (moved && d < best_d)
      best_d = d, best = i;
  }
  if (at)
    *at = best;
  // Direction of motion around the closest point, then the cross product with the landmark.
  size_t a = best, b = best;
  while (a > 0 && traj[a].x == traj[best].x && traj[a].y == traj[best].y)
    --a;
  while (b + 1 < traj.size() && (b == best || (traj[b].x == traj[best].x && traj[b].y == traj[best].y)))
    ++b;
  const double mx = traj[b].x - traj[a].x, my = traj[b].y - traj[a].y;
  const double vx = lx - traj[best].x, vy = ly - traj[best].y;
  return mx * vy - my * vx > 0 ? +1 : -1;
}

/// A scripted scout: goes straight north from home and records what it sees.
lm_nav::core::PackedRoute scriptedRoute(const lm_nav::core::World& w, int steps)
{
  lm_nav::core::Simulator sim(w, lm_nav::core::SimParams(), lm_nav::core::Rng(1));
  const int id = sim.addRobot(lm_nav::core::poseAt(w.home().cell, 90.0));
  lm_nav::core::RoutePacker packer;
  for (int t = 0; t < steps; ++t)
  {
    const auto obs = sim.observe(id);
    for (const auto& lm : obs.landmarks)
      packer.add(obs.tick, lm.direction, lm.colour);
    sim.apply(id, Action::GoFwd);
    sim.advance();
  }
  return packer.packed("food");
}

TEST(Follower, PassesLandmarksOnTheSameSideAsTheScout)
{
  lm_nav::core::World w = corridorWorld();
  w.addLandmark({{24, 20}, "A", {}});  // on the scout's right
  w.addLandmark({{15, 32}, "B", {}});  // on the scout's left
  w.setTarget({"food", {20, 52}});
  const lm_nav::core::PackedRoute route = scriptedRoute(w, 40);
  ASSERT_EQ(route.size(), 2u);
  EXPECT_EQ(route.records()[0].colour, "A");
  EXPECT_EQ(route.records()[0].last_dir, Direction::R);
  EXPECT_EQ(route.records()[1].last_dir, Direction::L);
  const auto plan = route.plan(lm_nav::core::FrontSides::Bypass);
  EXPECT_EQ(plan[0].behaviour, RouteBehaviour::BypassLeft);
  EXPECT_EQ(plan[1].behaviour, RouteBehaviour::BypassRight);

  for (uint64_t seed = 1; seed <= 5; ++seed)
  {
    const lm_nav::core::Episode e =
        follow(w, plan, 1000, seed, lm_nav::core::SimParams(), lm_nav::core::FollowerParams());
    EXPECT_TRUE(e.done) << "seed " << seed;
    EXPECT_EQ(sideAtClosestApproach(e.trajectory, {24, 20}), -1) << "A must stay on the right, seed " << seed;
    EXPECT_EQ(sideAtClosestApproach(e.trajectory, {15, 32}), +1) << "B must stay on the left, seed " << seed;
  }
}

TEST(Follower, BypassOfALandmarkStraightAheadTakesTheRequiredSide)
{
  for (const bool keep_right : {true, false})
  {
    lm_nav::core::World w = corridorWorld();
    w.addLandmark({{20, 25}, "X", {}});
    w.setTarget({"food", {20, 52}});
    const lm_nav::core::PackedRoute route({{1, Direction::F, 20, keep_right ? Direction::R : Direction::L, "X"}},
                                          "food");
    const lm_nav::core::Episode e = follow(w, route.plan(lm_nav::core::FrontSides::Bypass), 1000, 3,
                                           lm_nav::core::SimParams(), lm_nav::core::FollowerParams());
    EXPECT_TRUE(e.done);
    EXPECT_EQ(sideAtClosestApproach(e.trajectory, {20, 25}), keep_right ? -1 : +1);
    // The clearance is kept: never next to X.
    for (const Pose& p : e.trajectory)
      EXPECT_GT(std::hypot(p.x - 20.5, p.y - 25.5), 1.5);
  }
}

TEST(Follower, MoveToEndsWithinReachOfItsLandmark)
{
  lm_nav::core::World w = corridorWorld();
  w.addLandmark({{27, 22}, "C", {}});
  w.setTarget({"food", {20, 55}});
  const lm_nav::core::PackedRoute route({{1, Direction::FR, 15, Direction::F, "C"}}, "food");
  lm_nav::core::FollowerParams fp;
  const lm_nav::core::Episode e =
      follow(w, route.plan(lm_nav::core::FrontSides::Bypass), 400, 2, lm_nav::core::SimParams(), fp);
  bool ended = false;
  for (size_t i = 0; i < e.trace.size(); ++i)
  {
    if (e.trace[i].automaton == "MoveTo" && e.trace[i].state == "T")
    {
      const Pose& p = e.trajectory[i];
      EXPECT_LE(std::round(std::hypot(p.x - 27.5, p.y - 22.5)), fp.behaviours.moveto_reach);
      ended = true;
      break;
    }
  }
  EXPECT_TRUE(ended);
}

TEST(Follower, LostFollowerCirclesThenRecoversWhenARouteLandmarkShowsUp)
{
  lm_nav::core::World w = corridorWorld();
  w.addLandmark({{20, 30}, "D", {}});  // 25 cells from home: out of view at the start
  w.setTarget({"food", {20, 55}});
  const lm_nav::core::PackedRoute route({{10, Direction::F, 30, Direction::F, "D"}}, "food");
  lm_nav::core::FollowerParams fp;
  fp.home_walk_cap = 0;  // no home walk: lost from the first tick
  const lm_nav::core::Episode e =
      follow(w, route.plan(lm_nav::core::FrontSides::Bypass), 1000, 4, lm_nav::core::SimParams(), fp);
  ASSERT_FALSE(e.trace.empty());
  EXPECT_TRUE(e.trace[0].automaton == "AroundL" || e.trace[0].automaton == "AroundR") << e.trace[0].automaton;
  size_t first_move = 0;
  for (size_t i = 0; i < e.trace.size() && !first_move; ++i)
    first_move = e.trace[i].automaton == "MoveTo" ? i : 0;
  EXPECT_GT(first_move, 0u) << "the follower never picked the route up again";
  EXPECT_TRUE(e.done);
}

TEST(Follower, AroundExpectedCirclesWhereItLastSawItsLandmark)
{
  // One MoveTo record: the follower reaches C (the record is spent), then nothing of the route is
  // left in view. around=expected, no growth: it circles round where it saw C, not round itself.
  lm_nav::core::World w = corridorWorld();
  w.addLandmark({{20, 20}, "C", {}});
  w.setTarget({"food", {20, 58}});  // out of view range all the while
  const lm_nav::core::PackedRoute route({{1, Direction::F, 15, Direction::F, "C"}}, "food");
  lm_nav::core::FollowerParams fp;
  fp.behaviours.around = lm_nav::core::AroundShape::Expected;
  fp.behaviours.around_growth = 0;
  fp.backtrack_after = 0;
  const lm_nav::core::Episode e =
      follow(w, route.plan(lm_nav::core::FrontSides::MoveTo), 300, 3, lm_nav::core::SimParams(), fp);
  size_t searching = 0;
  double far = 0;
  double sx = 0, sy = 0;
  for (size_t i = 0; i < e.trace.size(); ++i)
  {
    if (!e.trace[i].searching)
      continue;
    const Pose& p = e.trajectory[i];
    far = std::max(far, std::hypot(p.x - 20.5, p.y - 20.5));
    sx += p.x;
    sy += p.y;
    ++searching;
  }
  ASSERT_GT(searching, 100u) << "it reached C and was lost";
  EXPECT_LT(far, fp.behaviours.moveto_reach + 3.0) << "the circle stays round C";
  // The search's mean pose is C's place: it goes round it, not round a point beside it.
  EXPECT_NEAR(sx / searching, 20.5, 1.0);
  EXPECT_NEAR(sy / searching, 20.5, 1.0);
}

TEST(Follower, SeeingALaterRecordCutsThePath)
{
  lm_nav::core::World w = corridorWorld();
  w.addLandmark({{5, 50}, "far0", {}});
  w.addLandmark({{35, 55}, "far1", {}});
  w.addLandmark({{22, 15}, "near2", {}});
  w.addLandmark({{18, 17}, "near3", {}});
  w.setTarget({"food", {20, 40}});
  const lm_nav::core::PackedRoute route({{1, Direction::F, 2, Direction::F, "far0"},
                                         {1, Direction::F, 3, Direction::F, "far1"},
                                         {1, Direction::F, 4, Direction::F, "near2"},
                                         {1, Direction::F, 5, Direction::F, "near3"}},
                                        "food");
  for (const auto cut : {lm_nav::core::CutChoice::Furthest, lm_nav::core::CutChoice::Nearest})
  {
    lm_nav::core::FollowerParams fp;
    fp.cut = cut;
    lm_nav::core::Follower f(route.plan(lm_nav::core::FrontSides::Bypass), "food", fp, lm_nav::core::Rng(1));
    lm_nav::core::Simulator sim(w, lm_nav::core::SimParams(), lm_nav::core::Rng(1));
    const int id = sim.addRobot(lm_nav::core::poseAt(w.home().cell, 90.0));
    f.step(sim.observe(id));
    EXPECT_EQ(f.currentPoint(), cut == lm_nav::core::CutChoice::Furthest ? 3 : 2);
    EXPECT_EQ(f.activeAutomaton(), "MoveTo");
  }
}

TEST(Follower, TheNextRecordComesFirst)
{
  lm_nav::core::PackedRoute route({{1, Direction::F, 2, Direction::R, "a"}, {1, Direction::F, 3, Direction::L, "b"}},
                                  "food");
  lm_nav::core::Follower f(route.plan(lm_nav::core::FrontSides::Bypass), "food", lm_nav::core::FollowerParams(),
                           lm_nav::core::Rng(1));
  lm_nav::core::Observation both;
  both.landmarks = {{"a", 40, Direction::FR, 10}, {"b", 140, Direction::FL, 10}};
  f.step(both);
  EXPECT_EQ(f.currentPoint(), 1);
  EXPECT_EQ(f.activeAutomaton(), "BypassRight");
  lm_nav::core::Observation only_a;
  only_a.landmarks = {{"a", 40, Direction::FR, 10}};
  f.step(only_a);
  EXPECT_EQ(f.currentPoint(), 1) << "CurrPoint never goes back";
  // b has left the view: the bypass takes its final arc, then the follower is lost and circles.
  EXPECT_EQ(f.activeAutomaton(), "BypassRight");
  EXPECT_EQ(f.activeState(), "T");
  f.step(only_a);
  EXPECT_EQ(f.currentPoint(), 1);
  EXPECT_TRUE(f.activeAutomaton() == "AroundL" || f.activeAutomaton() == "AroundR") << f.activeAutomaton();
  // b back in view is ObjX visible again: a new bypass of it (a bypassed record is not spent).
  f.step(both);
  EXPECT_EQ(f.activeAutomaton(), "BypassRight");
  EXPECT_NE(f.activeState(), "T");
}

/// A route of `n` records of distinct landmarks r0, r1, ..., each passed on the right.
lm_nav::core::PackedRoute distinctRoute(int n)
{
  std::vector<lm_nav::core::RouteRecord> recs;
  for (int i = 0; i < n; ++i)
    recs.push_back({i + 1, Direction::F, i + 2, Direction::R, "r" + std::to_string(i)});
  return lm_nav::core::PackedRoute(recs, "food");
}

/// CurrPoint after a fresh follower's first tick, seeing the landmarks of the given records.
int pointAfterSeeing(const lm_nav::core::PackedRoute& route, const std::vector<int>& seen, int max_skip)
{
  lm_nav::core::FollowerParams fp;
  fp.max_skip = max_skip;
  lm_nav::core::Follower f(route.plan(lm_nav::core::FrontSides::Bypass), "food", fp, lm_nav::core::Rng(1));
  lm_nav::core::Observation obs;
  for (int i : seen)
    obs.landmarks.push_back({"r" + std::to_string(i), 90, Direction::F, 10});
  f.step(obs);
  return f.activeAutomaton() == "BypassLeft" ? f.currentPoint() : -1;
}

TEST(Follower, ACutSkipsAtMostMaxSkipRecords)
{
  const lm_nav::core::PackedRoute route = distinctRoute(8);
  for (int k = 0; k <= 3; ++k)
  {
    // From CurrPoint 0 the next record is 1; record 1 + k skips exactly k records, 2 + k one more.
    EXPECT_EQ(pointAfterSeeing(route, {1 + k}, k), 1 + k) << "k = " << k;
    EXPECT_EQ(pointAfterSeeing(route, {2 + k}, k), -1) << "k = " << k << ": the cut is refused, the follower is lost";
    // Furthest within the bound, not beyond it.
    EXPECT_EQ(pointAfterSeeing(route, {1 + k, 2 + k, 7}, k), 1 + k) << "k = " << k;
  }
  // k = 0: the current and the next record only, as without any look-ahead.
  EXPECT_EQ(pointAfterSeeing(route, {0}, 0), 0);
  EXPECT_EQ(pointAfterSeeing(route, {1}, 0), 1);
  // The last record: reached by a bound that ends exactly there or beyond, or by no bound (-1).
  EXPECT_EQ(pointAfterSeeing(route, {7}, 6), 7);
  EXPECT_EQ(pointAfterSeeing(route, {7}, 5), -1);
  EXPECT_EQ(pointAfterSeeing(route, {7}, -1), 7);
  EXPECT_EQ(pointAfterSeeing(route, {7}, std::numeric_limits<int>::max()), 7) << "no overflow at the largest bound";
  // A one-record route has no next record; its only record is still acted on.
  EXPECT_EQ(pointAfterSeeing(distinctRoute(1), {0}, 0), 0);
}

TEST(Follower, ABoundedCutOnAnEmptyRouteSearches)
{
  for (const int k : {-1, 0, 5})
  {
    lm_nav::core::FollowerParams fp;
    fp.max_skip = k;
    lm_nav::core::Follower f({}, "food", fp, lm_nav::core::Rng(1));
    lm_nav::core::Observation obs;
    obs.landmarks = {{"r0", 90, Direction::F, 10}};
    f.step(obs);
    EXPECT_EQ(f.currentPoint(), 0);
    EXPECT_TRUE(f.searching()) << "k = " << k;
  }
}

TEST(Follower, ReflexGetsRoundAnObstacleBetweenItAndTheNextLandmark)
{
  lm_nav::core::World w = corridorWorld();
  w.setObstacleBlocks({{18, 12, 5, 2}});
  w.addLandmark({{20, 24}, "E", {}});
  w.setTarget({"food", {20, 55}});
  lm_nav::core::SimParams sp;
  sp.sensors.occlusion = false;  // E stays in view behind the wall
  const lm_nav::core::PackedRoute route({{1, Direction::F, 20, Direction::F, "E"}}, "food");
  const lm_nav::core::Episode e =
      follow(w, route.plan(lm_nav::core::FrontSides::Bypass), 400, 5, sp, lm_nav::core::FollowerParams());
  bool reflex = false, reached = false;
  for (const auto& t : e.trace)
  {
    reflex = reflex || t.automaton == "Reflex";
    reached = reached || (t.automaton == "MoveTo" && t.state == "T");
  }
  EXPECT_TRUE(reflex);
  EXPECT_TRUE(reached);
  for (const Pose& p : e.trajectory)
    ASSERT_TRUE(w.isFree(lm_nav::core::World::cellOf(p.x, p.y)));
}

TEST(Follower, EmptyRouteStillFindsAVisibleGoal)
{
  lm_nav::core::World w = corridorWorld();
  w.setTarget({"food", {20, 15}});
  const lm_nav::core::Episode e = follow(w, {}, 100, 1, lm_nav::core::SimParams(), lm_nav::core::FollowerParams());
  EXPECT_TRUE(e.done);
  EXPECT_EQ(e.trace.back().automaton, "EndOfPath");
}

TEST(Follower, HugeRouteIsFollowedWithoutTrouble)
{
  // 5000 records of landmarks that are not there: the follower circles, CurrPoint stays 0.
  std::vector<lm_nav::core::RouteRecord> recs;
  for (int i = 0; i < 5000; ++i)
    recs.push_back({i, Direction::F, i + 1, Direction::R, "ghost" + std::to_string(i)});
  const lm_nav::core::PackedRoute route(recs, "food");
  lm_nav::core::World w = corridorWorld();
  w.setTarget({"food", {20, 55}});
  const lm_nav::core::Episode e = follow(w, route.plan(lm_nav::core::FrontSides::Bypass), 200, 1,
                                         lm_nav::core::SimParams(), lm_nav::core::FollowerParams());
  EXPECT_EQ(e.trace.back().current_point, 0);
}

/// The side of each new search (a first Around tick since a route behaviour acted): 'L' or 'R'.
std::string searchSides(const lm_nav::core::Episode& e)
{
  std::string sides;
  bool route_acted = true;
  for (const auto& t : e.trace)
  {
    const bool around = t.automaton == "AroundL" || t.automaton == "AroundR";
    if (around && route_acted)
      sides += t.automaton.back();
    if (around)
      route_acted = false;
    else if (t.automaton == "MoveTo" || t.automaton.rfind("Bypass", 0) == 0)
      route_acted = true;
  }
  return sides;
}

TEST(Follower, ASearchStartingAgainAtARecordCirclesTheOtherWay)
{
  // One bypassed landmark the follower keeps coming back to, the spiral restarted on every return
  // (search_keeps_phase off): each search from that record is a new one. With the retry rule the
  // sides alternate; without it each is drawn at random and repeats a failed one now and then.
  lm_nav::core::World w(80, 80, lm_nav::core::Topology::Bounded);
  w.setHome(lm_nav::core::Home{{40, 30}, 90.0, "nest"});
  w.addLandmark({{40, 40}, "X", {}});
  w.setTarget({"food", {75, 75}});
  const lm_nav::core::PackedRoute route({{1, Direction::F, 20, Direction::R, "X"}}, "food");
  lm_nav::core::SimParams sim;
  sim.sensors.view_range = 12;
  std::string firsts;
  int repeats_off = 0;
  for (uint64_t seed = 1; seed <= 6; ++seed)
  {
    lm_nav::core::FollowerParams fp;
    fp.search_keeps_phase = false;
    fp.retry_other_side = true;
    const std::string on = searchSides(follow(w, route.plan(lm_nav::core::FrontSides::Bypass), 400, seed, sim, fp));
    ASSERT_GE(on.size(), 3u) << "seed " << seed << ": the follower came back to X";
    for (size_t i = 1; i < on.size(); ++i)
      EXPECT_NE(on[i], on[i - 1]) << "seed " << seed << " sides " << on;
    firsts += on[0];
    fp.retry_other_side = false;
    const std::string off = searchSides(follow(w, route.plan(lm_nav::core::FrontSides::Bypass), 400, seed, sim, fp));
    for (size_t i = 1; i < off.size(); ++i)
      repeats_off += off[i] == off[i - 1];
  }
  EXPECT_NE(firsts.find('L'), std::string::npos) << "the first search is still random: " << firsts;
  EXPECT_NE(firsts.find('R'), std::string::npos) << "the first search is still random: " << firsts;
  EXPECT_GT(repeats_off, 0) << "without the rule a side repeats";
}

TEST(Follower, NothingActedOnLeavesTheSearchOnItsFirstSide)
{
  // The edges: an empty route and a route whose landmark is never seen. Nothing was acted on, so
  // no search is a retry: one spiral, on one side, for the whole budget.
  lm_nav::core::World w(60, 60, lm_nav::core::Topology::Bounded);
  w.setHome(lm_nav::core::Home{{30, 30}, 90.0, "nest"});
  w.setTarget({"food", {55, 55}});
  const lm_nav::core::PackedRoute ghost({{1, Direction::F, 2, Direction::R, "ghost"}}, "food");
  for (const auto& plan : {std::vector<lm_nav::core::PlanStep>{}, ghost.plan(lm_nav::core::FrontSides::Bypass)})
  {
    lm_nav::core::FollowerParams fp;
    fp.home_walk_cap = 0;
    const lm_nav::core::Episode e = follow(w, plan, 300, 3, lm_nav::core::SimParams(), fp);
    ASSERT_FALSE(e.done);
    EXPECT_EQ(searchSides(e).size(), 1u) << plan.size() << " records";
    // Reflex may break in at the walls; every search tick circles the first one's way.
    for (const auto& t : e.trace)
    {
      if (t.automaton != "Reflex")
      {
        EXPECT_EQ(t.automaton, e.trace.front().automaton) << plan.size() << " records";
      }
    }
  }
}

/// A follower (empty route) blocked on both sides once, then clear: the ticks its Reflex backed off
/// and turned.
std::pair<int, int> reflexEpisode(const lm_nav::core::FollowerParams& fp, uint64_t seed)
{
  lm_nav::core::Follower f({}, "food", fp, lm_nav::core::Rng(seed));
  lm_nav::core::Observation blocked;
  blocked.obstacle_left = blocked.obstacle_right = true;
  const lm_nav::core::Observation clear;
  int back = 0, turn = 0;
  for (int tick = 0; tick < 20; ++tick)
  {
    const Action a = f.step(tick == 0 ? blocked : clear);
    if (f.activeAutomaton() != "Reflex")
      break;
    back += a == Action::GoBack;
    turn += a == Action::GoLeft || a == Action::GoRight;
  }
  return {back, turn};
}

/// Over 200 seeds: the smallest and largest back-off and turn a follower's Reflex took, and how
/// often it turned the smallest number of ticks.
std::array<int, 4> reflexRange(const lm_nav::core::FollowerParams& fp, int* fewest_turns = nullptr)
{
  std::array<int, 4> r{99, 0, 99, 0};
  std::vector<int> turns;
  for (uint64_t seed = 1; seed <= 200; ++seed)
  {
    const auto [back, turn] = reflexEpisode(fp, seed);
    r = {std::min(r[0], back), std::max(r[1], back), std::min(r[2], turn), std::max(r[3], turn)};
    turns.push_back(turn);
  }
  if (fewest_turns)
    *fewest_turns = static_cast<int>(std::count(turns.begin(), turns.end(), r[2]));
  return r;
}

TEST(Follower, ItsPlanIsTheRouteReadWithItsFrontSides)
{
  using lm_nav::core::RouteRecord;
  // An FR record (bypassed keeping it on the right, or moved to), then an L record.
  const lm_nav::core::PackedRoute route(
      {RouteRecord{1, Direction::FR, 4, Direction::FR, "A"}, RouteRecord{2, Direction::FL, 6, Direction::L, "B"}},
      "food");
  lm_nav::core::FollowerParams fp;
  auto behaviours = [](const std::vector<lm_nav::core::PlanStep>& plan)
  {
    std::string s;
    for (const auto& step : plan)
      s += step.colour + ":" + lm_nav::core::toString(step.behaviour) + " ";
    return s;
  };
  EXPECT_EQ(behaviours(lm_nav::core::followerPlan(route, fp)), "A:BypassLeft B:BypassRight ");
  // Home: the records in reverse, the bypass sides swapped.
  EXPECT_EQ(behaviours(lm_nav::core::followerPlan(route, fp, true)), "B:BypassLeft A:BypassRight ");
  fp.side_bypass = false;
  EXPECT_EQ(behaviours(lm_nav::core::followerPlan(route, fp)), "A:MoveTo B:BypassRight ");
  EXPECT_EQ(behaviours(lm_nav::core::followerPlan(route, fp, true)), "B:BypassLeft A:MoveTo ");
  EXPECT_TRUE(lm_nav::core::followerPlan(lm_nav::core::PackedRoute({}, "food"), fp, true).empty());
}

TEST(Follower, ItsReflexStaysWithinTheCapsTheScoutsDoesNot)
{
  lm_nav::core::FollowerParams fp;  // the shared Reflex: back 1-2, turn 1-3; caps 1 and 2
  int ones = 0;
  EXPECT_EQ(reflexRange(fp, &ones), (std::array<int, 4>{1, 1, 1, 2})) << "both turn counts up to the cap occur";
  // Drawn within the cap (1 or 2 alike), not drawn from 1-3 and clipped (2 twice as often as 1).
  EXPECT_GT(ones, 75);
  EXPECT_LT(ones, 125);
  fp.reflex_back_cap = fp.reflex_turn_cap = 0;
  EXPECT_EQ(reflexRange(fp), (std::array<int, 4>{1, 2, 1, 3})) << "no cap: the scout's Reflex";
  fp.reflex_back_cap = 2;
  fp.reflex_turn_cap = 3;
  EXPECT_EQ(reflexRange(fp), (std::array<int, 4>{1, 2, 1, 3})) << "a cap at the maximum changes nothing";
  fp.reflex_turn_cap = 1;
  EXPECT_EQ(reflexRange(fp), (std::array<int, 4>{1, 2, 1, 1}));
}

TEST(Follower, ACapBelowTheReflexMinimumBringsTheMinimumDown)
{
  lm_nav::core::FollowerParams fp;
  fp.reflex.back_min = fp.reflex.back_max = 2;
  fp.reflex.turn_min = 3;  // above the cap: a follower built with it draws 2
  fp.reflex.turn_max = 4;
  fp.reflex_turn_cap = 2;
  const lm_nav::core::ReflexParams r = fp.cappedReflex();
  EXPECT_EQ(r.back_min, 1);
  EXPECT_EQ(r.back_max, 1);
  EXPECT_EQ(r.turn_min, 2);
  EXPECT_EQ(r.turn_max, 2);
  EXPECT_EQ(r.fwd_min, fp.reflex.fwd_min) << "the forward part is not capped";
  EXPECT_EQ(r.fwd_max, fp.reflex.fwd_max);
  EXPECT_EQ(reflexRange(fp), (std::array<int, 4>{1, 1, 2, 2}));
  fp.reflex_turn_cap = -1;
  EXPECT_EQ(lm_nav::test::errorOf<std::invalid_argument>([&] { fp.validate(); }),
            "parameter 'reflex_turn_cap' = -1: must be >= 0");
  fp.reflex_turn_cap = 0;
  fp.reflex_back_cap = -3;
  EXPECT_EQ(lm_nav::test::errorOf<std::invalid_argument>([&] { fp.validate(); }),
            "parameter 'reflex_back_cap' = -3: must be >= 0");
  EXPECT_EQ(lm_nav::test::errorOf<std::invalid_argument>(
                [&] { lm_nav::core::Follower f({}, "food", fp, lm_nav::core::Rng(1)); }),
            "parameter 'reflex_back_cap' = -3: must be >= 0")
      << "the follower refuses it too";
}

TEST(Homing, TurnsRoundFirst)
{
  lm_nav::core::Follower f({}, "nest", lm_nav::core::FollowerParams(), lm_nav::core::Rng(1), 4);
  lm_nav::core::Observation nothing;
  for (int i = 0; i < 4; ++i)
  {
    EXPECT_EQ(f.step(nothing), Action::GoLeft);
    EXPECT_EQ(f.activeAutomaton(), "TurnRound");
  }
  f.step(nothing);
  EXPECT_NE(f.activeAutomaton(), "TurnRound");
  EXPECT_EQ(lm_nav::core::turnRoundTicks(lm_nav::core::KinematicsParams()), 4);
}

TEST(Homing, ReturnsHomeOnSeededWorlds)
{
  int tried = 0, homed = 0, follower_tried = 0, follower_homed = 0;
  for (uint64_t seed = 1; seed <= 12; ++seed)
  {
    lm_nav::lab::GeneratorParams gp;
    gp.obstacles = seed % 2 == 0;
    lm_nav::core::Rng rng(seed);
    const lm_nav::core::World world = lm_nav::lab::generateWorld(gp, rng);
    const lm_nav::lab::TrialResult r = lm_nav::lab::runTrial(world, lm_nav::core::TrialParams(), seed);
    if (!r.scout_found)
      continue;
    ++tried;
    homed += r.scout_homed;
    if (r.scout_homed)
    {
      const Pose& end = r.scout_home.trajectory.back();
      EXPECT_LE(std::hypot(end.x - world.home().cell.x - 0.5, end.y - world.home().cell.y - 0.5), 2.5);
      EXPECT_EQ(r.scout_home.trace.front().automaton, "TurnRound");
    }
    if (r.followers.front().home_run)
    {
      ++follower_tried;
      follower_homed += r.followers.front().homed;
    }
  }
  ASSERT_GE(tried, 8);
  EXPECT_GE(homed, tried * 3 / 4) << homed << " of " << tried;
  EXPECT_GE(follower_homed, follower_tried * 3 / 4) << follower_homed << " of " << follower_tried;
}

TEST(Trial, SameSeedSameTrialFigureForFigure)
{
  lm_nav::lab::GeneratorParams gp;
  gp.obstacles = true;
  gp.layout = lm_nav::lab::LandmarkLayout::Irregular;
  lm_nav::core::Rng r1(8), r2(8);
  const lm_nav::core::World w1 = lm_nav::lab::generateWorld(gp, r1), w2 = lm_nav::lab::generateWorld(gp, r2);
  const auto a = lm_nav::lab::runTrial(w1, lm_nav::core::TrialParams(), 8);
  const auto b = lm_nav::lab::runTrial(w2, lm_nav::core::TrialParams(), 8);
  EXPECT_EQ(lm_nav::lab::trialCsvRows(a), lm_nav::lab::trialCsvRows(b));
  const auto& fa = a.followers.at(0).run.trajectory;
  const auto& fb = b.followers.at(0).run.trajectory;
  ASSERT_EQ(fa.size(), fb.size());
  for (size_t i = 0; i < fa.size(); ++i)
  {
    ASSERT_EQ(fa[i].x, fb[i].x);
    ASSERT_EQ(fa[i].heading_deg, fb[i].heading_deg);
  }
  const auto c = lm_nav::lab::runTrial(w1, lm_nav::core::TrialParams(), 9);
  EXPECT_NE(lm_nav::lab::trialCsvRows(a), lm_nav::lab::trialCsvRows(c));
}

TEST(Trial, RouteClassesAndBudget)
{
  EXPECT_EQ(lm_nav::lab::routeClassOf(150), lm_nav::lab::RouteClass::Short);
  EXPECT_EQ(lm_nav::lab::routeClassOf(151), lm_nav::lab::RouteClass::Medium);
  EXPECT_EQ(lm_nav::lab::routeClassOf(250), lm_nav::lab::RouteClass::Medium);
  EXPECT_EQ(lm_nav::lab::routeClassOf(251), lm_nav::lab::RouteClass::Long);
  lm_nav::core::TrialParams p;
  auto error = [](const std::string& spec)
  {
    lm_nav::core::TrialParams fresh;
    return lm_nav::test::errorOf<std::invalid_argument>([&] { lm_nav::core::applyTrialSpec(fresh, spec); });
  };
  EXPECT_EQ(error("max_ticks=0"), "parameter 'max_ticks' = 0: must be >= 1");
  EXPECT_EQ(error("max_ticks=1000001"), "parameter 'max_ticks' = 1000001: must be <= 1000000");
  EXPECT_EQ(error("max_ticks=1000000"), "") << "the limit itself is allowed";
  EXPECT_EQ(error("max_skip=-2"), "parameter 'max_skip' = -2: must be >= -1");
  EXPECT_EQ(error("max_skip=-1"), "") << "-1 is no limit";
  EXPECT_EQ(error("max_skip=0"), "");
  EXPECT_EQ(error("cut=sideways"), "parameter 'cut' = 'sideways': expected furthest or nearest");
  EXPECT_EQ(error("speed=3"), "unknown trial parameter 'speed'");
  EXPECT_EQ(error("homing=maybe"), "parameter 'homing' = 'maybe': expected yes or no");
  EXPECT_EQ(error("view_range=0"), "parameter 'view_range' = 0: must be > 0");
  lm_nav::core::applyTrialSpec(p, "full_budget=no,cut=nearest,reflex_fwd_max=5,max_skip=3");
  EXPECT_EQ(p.follower.max_skip, 3);
  EXPECT_FALSE(p.full_budget);
  EXPECT_EQ(p.follower.cut, lm_nav::core::CutChoice::Nearest);
  EXPECT_EQ(p.scout.reflex.fwd_max, 5);
  EXPECT_EQ(p.follower.reflex.fwd_max, 5);
  // The caps are the follower's alone, and do not depend on the order of the keys.
  lm_nav::core::TrialParams a, b;
  lm_nav::core::applyTrialSpec(a, "reflex_turn_cap=1,reflex_turn_max=4");
  lm_nav::core::applyTrialSpec(b, "reflex_turn_max=4,reflex_turn_cap=1");
  EXPECT_EQ(lm_nav::core::trialParamSpec(a), lm_nav::core::trialParamSpec(b));
  EXPECT_EQ(a.scout.reflex.turn_max, 4);
  EXPECT_EQ(a.follower.cappedReflex().turn_max, 1);
  EXPECT_EQ(error("reflex_back_cap=-1"), "parameter 'reflex_back_cap' = -1: must be >= 0");
}
}  // namespace
