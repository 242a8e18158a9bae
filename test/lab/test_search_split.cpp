#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "lm_nav/lab/search_split.h"
#include "lm_nav/lab/trial.h"
#include "lm_nav/lab/world_io.h"
#include "lm_nav_test/error_of.h"

using lm_nav::core::Cell;
using lm_nav::core::PlanStep;
using lm_nav::core::Pose;
using lm_nav::core::SensorParams;
using lm_nav::core::Topology;
using lm_nav::core::TraceEntry;
using lm_nav::core::World;
using lm_nav::lab::FollowerKind;
using lm_nav::lab::SearchSplit;

namespace
{
// The robot stands at cell (50, 50) facing +y (heading 90): bearing b is world angle b.
const Pose kPose = lm_nav::core::poseAt(Cell{50, 50}, 90.0);

World worldWith(const std::vector<std::pair<std::string, Cell>>& landmarks, Topology t = Topology::Bounded)
{
  World w(100, 100, t);
  w.setHome(lm_nav::core::Home{Cell{10, 10}, 90.0, "nest"});
  for (const auto& [colour, cell] : landmarks)
    w.addLandmark({cell, colour, {}});
  return w;
}

std::vector<PlanStep> planOf(const std::vector<std::string>& colours)
{
  std::vector<PlanStep> plan;
  for (const std::string& c : colours)
  {
    PlanStep s;
    s.record = plan.size();
    s.colour = c;
    plan.push_back(s);
  }
  return plan;
}

TraceEntry tick(int current_point, bool searching = true)
{
  return TraceEntry{1, searching ? "AroundL" : "MoveTo", "S", lm_nav::core::Action::GoFwd, current_point, searching};
}

/// The class of one search tick at kPose with CurrPoint `current`.
SearchSplit one(const World& w, const std::vector<std::string>& plan, int current = -1,
                const SensorParams& sensors = SensorParams(), const Pose& pose = kPose)
{
  return lm_nav::lab::splitSearch(w, sensors, planOf(plan), {tick(current)}, {pose});
}

bool is(const SearchSplit& s, int in_view, int behind, int hidden, int out_of_range)
{
  return s.in_view == in_view && s.behind == behind && s.hidden == hidden && s.out_of_range == out_of_range;
}

TEST(SearchSplit, EachSearchTickCountsInItsClass)
{
  const World w = worldWith({{"ahead", {50, 60}},
                             {"at_range", {62, 66}},  // exactly 20 cells away (12, 16): within range
                             {"behind", {50, 40}},
                             {"behind_at_range", {50, 30}},
                             {"beyond", {36, 35}},  // 20.5 cells behind-left
                             {"far", {50, 75}},
                             {"right_edge", {60, 50}},    // bearing 0: in the field of view
                             {"past_right", {60, 49}}});  // bearing -5.7: behind
  EXPECT_TRUE(is(one(w, {"ahead"}), 1, 0, 0, 0));
  EXPECT_TRUE(is(one(w, {"at_range"}), 1, 0, 0, 0));
  EXPECT_TRUE(is(one(w, {"behind"}), 0, 1, 0, 0));
  EXPECT_TRUE(is(one(w, {"behind_at_range"}), 0, 1, 0, 0));
  EXPECT_TRUE(is(one(w, {"beyond"}), 0, 0, 0, 1));
  EXPECT_TRUE(is(one(w, {"far"}), 0, 0, 0, 1));
  EXPECT_TRUE(is(one(w, {"right_edge"}), 1, 0, 0, 0));
  EXPECT_TRUE(is(one(w, {"past_right"}), 0, 1, 0, 0));
  EXPECT_TRUE(is(one(w, {}), 0, 0, 0, 1)) << "an empty route has nothing ahead";
  EXPECT_TRUE(is(one(w, {"far", "behind", "ahead"}), 1, 0, 0, 0)) << "in view beats the rest, wherever it is";
}

TEST(SearchSplit, ALandmarkHiddenByAnObstacleIsHiddenAndBehindComesFirst)
{
  World w = worldWith({{"ahead", {50, 60}}, {"behind", {50, 40}}, {"far", {50, 75}}});
  w.setObstacleBlocks({{49, 55, 3, 1}});
  EXPECT_TRUE(is(one(w, {"ahead"}), 0, 0, 1, 0));
  EXPECT_TRUE(is(one(w, {"ahead", "behind"}), 0, 1, 0, 0));
  EXPECT_TRUE(is(one(w, {"behind", "ahead"}), 0, 1, 0, 0));
  EXPECT_TRUE(is(one(w, {"far", "ahead"}), 0, 0, 1, 0));
  SensorParams seeThrough;
  seeThrough.occlusion = false;
  EXPECT_TRUE(is(one(w, {"ahead"}, -1, seeThrough), 1, 0, 0, 0));
}

TEST(SearchSplit, OnlyRecordsAfterCurrPointCount)
{
  const World w = worldWith({{"ahead", {50, 60}}, {"behind", {50, 40}}, {"far", {50, 75}}});
  EXPECT_TRUE(is(one(w, {"ahead", "far"}, 0), 0, 0, 0, 1));
  EXPECT_TRUE(is(one(w, {"ahead", "behind", "far"}, 1), 0, 0, 0, 1));
  EXPECT_TRUE(is(one(w, {"ahead", "behind", "far"}, 0), 0, 1, 0, 0));
  EXPECT_TRUE(is(one(w, {"far", "ahead"}, 0), 1, 0, 0, 0));
  EXPECT_TRUE(is(one(w, {"ahead", "far"}, 1), 0, 0, 0, 1)) << "at the last record nothing lies ahead";
  EXPECT_TRUE(is(one(w, {"ahead"}, 5), 0, 0, 0, 1)) << "CurrPoint past the end";
}

TEST(SearchSplit, TheTorusWrapsTheRange)
{
  // 7 cells behind across the seam on a torus, 23 cells away on a bounded grid.
  const Pose pose = lm_nav::core::poseAt(Cell{50, 2}, 90.0);
  const std::vector<std::pair<std::string, Cell>> lm = {{"over_the_seam", {50, 95}}};
  EXPECT_TRUE(is(one(worldWith(lm, Topology::Torus), {"over_the_seam"}, -1, SensorParams(), pose), 0, 1, 0, 0));
  EXPECT_TRUE(is(one(worldWith(lm, Topology::Bounded), {"over_the_seam"}, -1, SensorParams(), pose), 0, 0, 0, 1));
}

TEST(SearchSplit, OnlySearchTicksAreCounted)
{
  const World w = worldWith({{"ahead", {50, 60}}, {"behind", {50, 40}}});
  const auto plan = planOf({"ahead", "behind"});
  const std::vector<TraceEntry> trace = {tick(-1, false), tick(0), tick(-1), tick(1, false), tick(1)};
  const std::vector<Pose> poses(trace.size(), kPose);
  const SearchSplit s = lm_nav::lab::splitSearch(w, SensorParams(), plan, trace, poses);
  EXPECT_TRUE(is(s, 1, 1, 0, 1)) << s.in_view << " " << s.behind << " " << s.hidden << " " << s.out_of_range;
  EXPECT_EQ(s.total(), 3);
  EXPECT_TRUE(is(lm_nav::lab::splitSearch(w, SensorParams(), plan, {}, {}), 0, 0, 0, 0)) << "an empty leg";
}

TEST(SearchSplit, ABadInputIsRefusedNamingIt)
{
  const World w = worldWith({{"ahead", {50, 60}}});
  EXPECT_EQ(lm_nav::test::errorOf(
                [&] {
                  lm_nav::lab::splitSearch(w, SensorParams(), planOf({"ahead"}), {tick(0), tick(0)}, {kPose});
                }),
            "splitSearch: 1 poses for 2 trace entries");
  EXPECT_EQ(lm_nav::test::errorOf(
                [&] {
                  one(w, {"ahead", "mauve"});
                }),
            "splitSearch: record colour 'mauve' is no landmark of the world");
}

TEST(SearchSplit, ATrialSplitsEveryTickItsRouteFollowerSearched)
{
  const World w = lm_nav::lab::loadWorld(std::string(LM_NAV_CONFIG_DIR) + "/worlds/default.yaml");
  int searched = 0;
  for (uint64_t seed = 1; seed <= 12; ++seed)
  {
    const auto r =
        lm_nav::lab::runTrial(w, lm_nav::core::TrialParams(), seed, {FollowerKind::Route, FollowerKind::None});
    if (!r.scout_found)
      continue;
    const auto* route = r.follower(FollowerKind::Route);
    ASSERT_NE(route, nullptr);
    EXPECT_EQ(route->search.total(), route->lost_ticks) << "seed " << seed;
    EXPECT_EQ(route->search.in_view, 0) << "seed " << seed << ": the look-ahead acts on any later record in view";
    EXPECT_EQ(r.follower(FollowerKind::None)->search.total(), 0) << "split for the route follower only";
    searched += route->lost_ticks > 0;
  }
  EXPECT_GE(searched, 3) << "too few trials searched to check anything";
}

}  // namespace
