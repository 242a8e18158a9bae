#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "lm_nav/lab/off_route.h"
#include "lm_nav/lab/trial.h"
#include "lm_nav/lab/world_io.h"
#include "lm_nav_test/error_of.h"

using lm_nav::core::Cell;
using lm_nav::core::PackedRoute;
using lm_nav::core::Pose;
using lm_nav::core::RouteRecord;
using lm_nav::core::SensorParams;
using lm_nav::core::Topology;
using lm_nav::core::World;
using lm_nav::lab::FollowerKind;
using lm_nav::lab::kOffRouteCells;
using lm_nav::lab::offRouteTicks;
using lm_nav::lab::RouteLandmarks;

namespace
{
World empty(Topology t = Topology::Bounded)
{
  World w(100, 100, t);
  w.setHome(lm_nav::core::Home{Cell{10, 10}, 90.0, "nest"});
  return w;
}

std::vector<Pose> poses(const std::vector<Cell>& cells)
{
  std::vector<Pose> out;
  for (const Cell& c : cells)
    out.push_back(lm_nav::core::poseAt(c, 90.0));
  return out;
}

int offOne(const World& w, const std::vector<Cell>& route, Cell at, int radius = kOffRouteCells)
{
  return offRouteTicks(w, poses(route), poses({at}), 1, radius);
}

TEST(OffRoute, TheRadiusIsChebyshevAndInclusive)
{
  const World w = empty();
  const std::vector<Cell> route{{50, 50}, {50, 51}, {50, 52}};
  EXPECT_EQ(offOne(w, route, {50, 51}), 0) << "on the path";
  EXPECT_EQ(offOne(w, route, {50 + kOffRouteCells, 52 + kOffRouteCells}), 0) << "the corner of the square";
  EXPECT_EQ(offOne(w, route, {50 + kOffRouteCells + 1, 51}), 1);
  EXPECT_EQ(offOne(w, route, {50, 52 + kOffRouteCells + 1}), 1);
  EXPECT_EQ(offOne(w, route, {50 - kOffRouteCells, 50 - kOffRouteCells}), 0);
  EXPECT_EQ(offOne(w, route, {50 - kOffRouteCells - 1, 50}), 1);
  EXPECT_EQ(offOne(w, route, {50, 51}, 0), 0) << "radius 0: the path's own cells only";
  EXPECT_EQ(offOne(w, route, {51, 51}, 0), 1);
}

TEST(OffRoute, TheTorusSeamIsNear)
{
  const std::vector<Cell> route{{0, 40}, {0, 41}};
  EXPECT_EQ(offOne(empty(Topology::Torus), route, {99, 40}), 0) << "one cell across the seam";
  EXPECT_EQ(offOne(empty(Topology::Bounded), route, {99, 40}), 1) << "99 cells on a bounded grid";
  // In y: from row 99 across the seam, row kOffRouteCells - 1 is kOffRouteCells rows away.
  EXPECT_EQ(offOne(empty(Topology::Torus), {{5, 99}}, {5, kOffRouteCells - 1}), 0);
  EXPECT_EQ(offOne(empty(Topology::Torus), {{5, 99}}, {5, kOffRouteCells}), 1);
  EXPECT_EQ(offOne(empty(Topology::Bounded), {{5, 99}}, {5, kOffRouteCells - 1}), 1);
  EXPECT_EQ(offOne(empty(Topology::Bounded), {{0, 0}}, {kOffRouteCells, kOffRouteCells}), 0)
      << "a corner of the bounded grid: the square is clipped, not wrapped";
  EXPECT_EQ(offOne(empty(Topology::Bounded), {{0, 0}}, {99, 99}), 1);
}

TEST(OffRoute, OnlyTheFirstTicksCountAndAnEmptyRouteIsOffEverywhere)
{
  const World w = empty();
  const std::vector<Pose> route = poses({{20, 20}});
  const std::vector<Pose> run = poses({{20, 20}, {80, 80}, {80, 81}, {20, 21}});
  EXPECT_EQ(offRouteTicks(w, route, run, 4), 2);
  EXPECT_EQ(offRouteTicks(w, route, run, 2), 1) << "the last two poses are beyond the ticks";
  EXPECT_EQ(offRouteTicks(w, route, run, 0), 0);
  EXPECT_EQ(offRouteTicks(w, {}, run, 4), 4);
}

TEST(OffRoute, BadInputsAreRefusedNamingThem)
{
  const World w = empty();
  EXPECT_EQ(lm_nav::test::errorOf(
                [&] {
                  offRouteTicks(w, poses({{1, 1}}), poses({{1, 1}}), 2);
                }),
            "offRouteTicks: 1 poses for 2 ticks");
  EXPECT_EQ(lm_nav::test::errorOf(
                [&] {
                  offRouteTicks(w, poses({{1, 1}}), poses({{1, 1}}), 1, -1);
                }),
            "offRouteTicks: radius -1 is negative");
}

const World& defaultWorld()
{
  static const World w = lm_nav::lab::loadWorld(std::string(LM_NAV_CONFIG_DIR) + "/worlds/default.yaml");
  return w;
}

/// Seeds 1-12 on the default world with the default parameters, route, none and replay on each
/// route: run once, judged by the off-route and the blind tests alike.
const std::vector<lm_nav::lab::TrialResult>& defaultTrials()
{
  static const std::vector<lm_nav::lab::TrialResult> trials = []
  {
    std::vector<lm_nav::lab::TrialResult> out;
    for (uint64_t seed = 1; seed <= 12; ++seed)
      out.push_back(lm_nav::lab::runTrial(defaultWorld(), lm_nav::core::TrialParams(), seed,
                                          {FollowerKind::Route, FollowerKind::None, FollowerKind::Replay}));
    return out;
  }();
  return trials;
}

TEST(OffRoute, OnTrialsReplayNeverLeavesThePathAndTheRouteStaysNearerThanNoRoute)
{
  long route_off = 0, none_off = 0, route_ticks = 0, none_ticks = 0;
  for (const auto& r : defaultTrials())
  {
    const uint64_t seed = r.seed;
    if (!r.scout_found)
      continue;
    const auto* replay = r.follower(FollowerKind::Replay);
    ASSERT_NE(replay, nullptr);
    EXPECT_EQ(replay->off_route_ticks, 0) << "seed " << seed << ": the scout's own actions, without slip";
    for (const auto kind : {FollowerKind::Route, FollowerKind::None})
    {
      const auto* f = r.follower(kind);
      EXPECT_LE(f->off_route_ticks, f->steps) << "seed " << seed;
    }
    route_off += r.follower(FollowerKind::Route)->off_route_ticks;
    route_ticks += r.follower(FollowerKind::Route)->steps;
    none_off += r.follower(FollowerKind::None)->off_route_ticks;
    none_ticks += r.follower(FollowerKind::None)->steps;
  }
  ASSERT_GT(none_off, 0) << "the follower without a route must stray for this test to say anything";
  EXPECT_LT(static_cast<double>(route_off) / route_ticks, static_cast<double>(none_off) / none_ticks);
}

World withLandmarks(const std::vector<std::pair<Cell, std::string>>& landmarks)
{
  World w = empty();
  for (const auto& [cell, colour] : landmarks)
    w.addLandmark(lm_nav::core::Landmark{cell, colour, {}});
  return w;
}

PackedRoute routeOf(const std::vector<std::string>& colours)
{
  std::vector<RouteRecord> records;
  for (const std::string& c : colours)
    records.push_back(RouteRecord{1, lm_nav::core::Direction::F, 2, lm_nav::core::Direction::R, c});
  return PackedRoute(records, "food");
}

int blindAt(const World& w, const PackedRoute& route, Cell at, double heading)
{
  return RouteLandmarks(w, SensorParams(), route).blindTicks({lm_nav::core::poseAt(at, heading)}, 1);
}

TEST(BlindTicks, TheFieldOfViewEndsAbeamAndTheRangeAtViewRange)
{
  const World w = withLandmarks({{{50, 50}, "red"}});
  const PackedRoute route = routeOf({"red"});
  EXPECT_EQ(blindAt(w, route, {40, 50}, 90.0), 0) << "abeam on the right: bearing 0, the edge of the view";
  EXPECT_EQ(blindAt(w, route, {60, 50}, 90.0), 0) << "abeam on the left: bearing 180";
  EXPECT_EQ(blindAt(w, route, {40, 51}, 90.0), 1) << "just behind abeam";
  EXPECT_EQ(blindAt(w, route, {50, 30}, 90.0), 0) << "straight ahead at view range (20 cells)";
  EXPECT_EQ(blindAt(w, route, {50, 29}, 90.0), 1) << "one cell beyond view range";
  EXPECT_EQ(blindAt(w, route, {50, 45}, 270.0), 1) << "behind";
}

TEST(BlindTicks, AnObstacleHidesALandmarkAndOnlyTheRoutesLandmarksCount)
{
  World w = withLandmarks({{{50, 50}, "red"}, {{40, 44}, "green"}, {{60, 44}, "blue"}});
  w.setObstacleBlocks({lm_nav::core::ObstacleBlock{50, 47, 1, 1}});
  EXPECT_EQ(blindAt(w, routeOf({"red"}), {50, 44}, 90.0), 1)
      << "the line of sight is blocked, green is not the route's";
  EXPECT_EQ(blindAt(w, routeOf({"red", "green"}), {50, 44}, 90.0), 0) << "green, abeam on the left, is";
  EXPECT_EQ(blindAt(w, routeOf({"blue"}), {50, 44}, 90.0), 0);
  EXPECT_EQ(blindAt(w, routeOf({"blue"}), {50, 44}, 180.0), 1) << "blue behind, green ahead but not the route's";
  w.setObstacleBlocks({});
  EXPECT_EQ(blindAt(w, routeOf({"red"}), {50, 44}, 90.0), 0) << "the obstacle gone";
}

TEST(BlindTicks, TheSensorsGivenSetTheRangeAndTheOcclusion)
{
  World w = withLandmarks({{{50, 50}, "red"}});
  const std::vector<Pose> at = {lm_nav::core::poseAt({50, 35}, 90.0)};  // 15 cells short of it
  SensorParams near;
  near.view_range = 10.0;
  EXPECT_EQ(RouteLandmarks(w, near, routeOf({"red"})).blindTicks(at, 1), 1) << "view range 10";
  EXPECT_EQ(RouteLandmarks(w, SensorParams(), routeOf({"red"})).blindTicks(at, 1), 0) << "view range 20";
  w.setObstacleBlocks({lm_nav::core::ObstacleBlock{50, 40, 1, 1}});
  SensorParams through;
  through.occlusion = false;
  EXPECT_EQ(RouteLandmarks(w, SensorParams(), routeOf({"red"})).blindTicks(at, 1), 1) << "hidden";
  EXPECT_EQ(RouteLandmarks(w, through, routeOf({"red"})).blindTicks(at, 1), 0) << "occlusion off";
}

TEST(BlindTicks, ATorusSeesAcrossTheSeam)
{
  World torus = empty(Topology::Torus), bounded = empty(Topology::Bounded);
  for (World* w : {&torus, &bounded})
    w->addLandmark(lm_nav::core::Landmark{{2, 50}, "red", {}});
  EXPECT_EQ(blindAt(torus, routeOf({"red"}), {95, 50}, 0.0), 0) << "7 cells ahead across the seam";
  EXPECT_EQ(blindAt(bounded, routeOf({"red"}), {95, 50}, 0.0), 1) << "93 cells behind on a bounded grid";
}

TEST(BlindTicks, AnEmptyRouteIsBlindEverywhereAndOnlyTheFirstTicksCount)
{
  const World w = withLandmarks({{{50, 50}, "red"}});
  const std::vector<Pose> run = poses({{50, 45}, {90, 90}, {50, 46}});
  EXPECT_EQ(RouteLandmarks(w, SensorParams(), routeOf({})).blindTicks(run, 3), 3);
  EXPECT_EQ(RouteLandmarks(w, SensorParams(), routeOf({"red", "red"})).blindTicks(run, 3), 1);
  EXPECT_EQ(RouteLandmarks(w, SensorParams(), routeOf({"red"})).blindTicks(run, 1), 0);
  EXPECT_EQ(RouteLandmarks(w, SensorParams(), routeOf({"red"})).blindTicks(run, 0), 0);
}

TEST(BlindTicks, BadInputsAreRefusedNamingThem)
{
  const World w = withLandmarks({{{50, 50}, "red"}});
  EXPECT_EQ(lm_nav::test::errorOf(
                [&] {
                  RouteLandmarks(w, SensorParams(), routeOf({"red", "green"}));
                }),
            "blindTicks: record colour 'green' is no landmark of the world");
  EXPECT_EQ(lm_nav::test::errorOf(
                [&] {
                  RouteLandmarks(w, SensorParams(), routeOf({"red"})).blindTicks(poses({{1, 1}}), 2);
                }),
            "blindTicks: 1 poses for 2 ticks");
}

TEST(BlindTicks, OnTrialsReplayIsAsBlindAsTheScoutAndTheRouteSeesMoreThanNoRoute)
{
  long route_blind = 0, none_blind = 0, route_ticks = 0, none_ticks = 0;
  for (const auto& r : defaultTrials())
  {
    const uint64_t seed = r.seed;
    if (!r.scout_found)
    {
      EXPECT_EQ(r.scout_blind_ticks, 0) << "seed " << seed << ": no route, nothing judged";
      continue;
    }
    EXPECT_LE(r.scout_blind_ticks, r.scout_steps) << "seed " << seed;
    EXPECT_EQ(r.follower(FollowerKind::Replay)->blind_ticks, r.scout_blind_ticks)
        << "seed " << seed << ": the scout's own actions, without slip";
    route_blind += r.follower(FollowerKind::Route)->blind_ticks;
    route_ticks += r.follower(FollowerKind::Route)->steps;
    none_blind += r.follower(FollowerKind::None)->blind_ticks;
    none_ticks += r.follower(FollowerKind::None)->steps;
  }
  ASSERT_GT(route_ticks, 0);
  EXPECT_LT(static_cast<double>(route_blind) / route_ticks, static_cast<double>(none_blind) / none_ticks);
}

TEST(BlindTicks, TrialsJudgeWithTheTrialsSensors)
{
  const World& w = defaultWorld();
  lm_nav::core::TrialParams params;
  params.sim.sensors.view_range = 10.0;
  int differs = 0;
  for (uint64_t seed = 1; seed <= 6; ++seed)
  {
    const auto r = lm_nav::lab::runTrial(w, params, seed);
    if (!r.scout_found)
      continue;
    const auto steps = static_cast<size_t>(r.scout_steps);
    EXPECT_EQ(RouteLandmarks(w, params.sim.sensors, r.scout.packed).blindTicks(r.scout.trajectory, steps),
              r.scout_blind_ticks)
        << "seed " << seed;
    differs +=
        RouteLandmarks(w, SensorParams(), r.scout.packed).blindTicks(r.scout.trajectory, steps) != r.scout_blind_ticks;
  }
  EXPECT_GT(differs, 0) << "view range 20 would judge these scouts otherwise";
}

TEST(BlindTicks, UnderColourConfusionTheRecordsStillNameLandmarksAndReplayMatchesTheScout)
{
  // A confused landmark is reported with another landmark's colour: the records name only the
  // world's landmarks, so judging them never throws, and replay still walks the scout's cells.
  const World& w = defaultWorld();
  lm_nav::core::TrialParams params;
  params.sim.sensors.colour_confusion_prob = 0.5;
  int routes = 0;
  for (uint64_t seed = 1; seed <= 10; ++seed)
  {
    const auto r = lm_nav::lab::runTrial(w, params, seed, {FollowerKind::Route, FollowerKind::Replay});
    if (!r.scout_found)
      continue;
    ++routes;
    EXPECT_EQ(r.follower(FollowerKind::Replay)->blind_ticks, r.scout_blind_ticks) << "seed " << seed;
  }
  EXPECT_GT(routes, 0);
}

}  // namespace
