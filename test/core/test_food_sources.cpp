// Food sources of a colony's world: where they may go, how they block and are seen, and how they
// run out.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "lm_nav/core/rng.h"
#include "lm_nav/core/sensors.h"
#include "lm_nav/core/world.h"
#include "lm_nav_test/error_of.h"

using lm_nav::core::Cell;
using lm_nav::core::FoodSource;
using lm_nav::core::Landmark;
using lm_nav::core::ObstacleBlock;
using lm_nav::core::Topology;
using lm_nav::core::World;

namespace
{
using lm_nav::test::errorOf;

World emptyWorld()
{
  World w(20, 20, Topology::Bounded);
  w.setHome({Cell{2, 2}, 90.0, "nest"});
  return w;
}

TEST(FoodSources, RefuseEachBadPlaceAndAmount)
{
  World w = emptyWorld();
  w.addLandmark(Landmark{Cell{5, 5}, "lm_00", {}});
  w.setObstacleBlocks({ObstacleBlock{10, 10, 2, 2}});
  w.addSource(FoodSource{"food", Cell{15, 15}, 3});
  EXPECT_EQ(errorOf(
                [&] {
                  w.addSource(FoodSource{"food", Cell{20, 3}, 1});
                }),
            "food source 'food' at (20, 3) is off the 20 x 20 grid");
  EXPECT_EQ(errorOf(
                [&] {
                  w.addSource(FoodSource{"food", Cell{5, 5}, 1});
                }),
            "food source 'food' at (5, 5) is on an occupied cell");
  EXPECT_EQ(errorOf(
                [&] {
                  w.addSource(FoodSource{"food", Cell{11, 11}, 1});
                }),
            "food source 'food' at (11, 11) is on an occupied cell");
  EXPECT_EQ(errorOf(
                [&] {
                  w.addSource(FoodSource{"food", Cell{15, 15}, 1});
                }),
            "food source 'food' at (15, 15) is on an occupied cell");
  EXPECT_EQ(errorOf(
                [&] {
                  w.addSource(FoodSource{"food", Cell{2, 2}, 1});
                }),
            "food source 'food' at (2, 2) is on home");
  EXPECT_EQ(errorOf(
                [&] {
                  w.addSource(FoodSource{"food", Cell{8, 8}, 0});
                }),
            "food source 'food' at (8, 8): amount 0 is outside 1..1000000");
  EXPECT_EQ(errorOf(
                [&] {
                  w.addSource(FoodSource{"food", Cell{8, 8}, 1000001});
                }),
            "food source 'food' at (8, 8): amount 1000001 is outside 1..1000000");
  EXPECT_EQ(errorOf(
                [&] {
                  w.addSource(FoodSource{"lm_00", Cell{8, 8}, 1});
                }),
            "food source 'lm_00' at (8, 8): the colour is also a landmark's");
  EXPECT_EQ(errorOf(
                [&] {
                  w.addSource(FoodSource{"nest", Cell{8, 8}, 1});
                }),
            "food source 'nest' at (8, 8): the colour is the nest's");
  EXPECT_EQ(errorOf(
                [&] {
                  w.addLandmark(Landmark{Cell{6, 6}, "food", {}});
                }),
            "landmark colour 'food' is a food source's colour");
  EXPECT_EQ(errorOf(
                [&] {
                  w.setObstacleBlocks({ObstacleBlock{14, 14, 2, 2}});
                }),
            "obstacle block 0 covers food source 'food' at (15, 15)");
  EXPECT_EQ(w.sources().size(), 1u);
}

TEST(FoodSources, OfOneColourAndNeverTheTargets)
{
  World w = emptyWorld();
  w.addSource(FoodSource{"food", Cell{8, 8}, 1});
  EXPECT_EQ(errorOf(
                [&] {
                  w.addSource(FoodSource{"berry", Cell{9, 9}, 1});
                }),
            "food source 'berry' at (9, 9): the colour differs from the first source's ('food'); a colony's food is "
            "of one colour");
  EXPECT_EQ(errorOf(
                [&] {
                  w.setTarget({"food", Cell{12, 12}});
                }),
            "target at (12, 12): a food source has its colour 'food'");
  EXPECT_EQ(errorOf([&] { w.setTarget({"gold", Cell{8, 8}}); }), "target at (8, 8): a food source has its cell");
  World t = emptyWorld();
  t.setTarget({"food", Cell{12, 12}});
  EXPECT_EQ(errorOf(
                [&] {
                  t.addSource(FoodSource{"food", Cell{9, 9}, 1});
                }),
            "food source 'food' at (9, 9): the colour is the target's");
}

TEST(FoodSources, NearestFirstAsTheRobotSensesThemUnderNoise)
{
  World w = emptyWorld();
  w.addSource(FoodSource{"food", Cell{2, 9}, 1});
  w.addSource(FoodSource{"food", Cell{2, 10}, 1});
  lm_nav::core::SensorParams sp;
  sp.distance_noise_pct = 40.0;
  lm_nav::core::Rng rng(7);
  const lm_nav::core::Pose pose = lm_nav::core::poseAt(Cell{2, 2}, 90.0);
  int swapped = 0;
  for (int k = 0; k < 200; ++k)
  {
    const auto obs = lm_nav::core::observe(w, pose, false, 1, sp, rng);
    ASSERT_GE(obs.objects.size(), 2u);
    EXPECT_LE(obs.objects[0].distance, obs.objects[1].distance);  // ordered by what is sensed
    swapped += obs.objects[0].distance > 7.5 ? 1 : 0;             // the farther one sensed as nearer
  }
  EXPECT_GT(swapped, 0);
}

TEST(FoodSources, AWorldHoldsAtMostTheLimit)
{
  World w(100, 100, Topology::Bounded);
  for (int i = 0; i < lm_nav::core::kMaxFoodSources; ++i)
    w.addSource(FoodSource{"food", Cell{i, 60}, 1});
  EXPECT_EQ(errorOf(
                [&] {
                  w.addSource(FoodSource{"food", Cell{70, 70}, 1});
                }),
            "food source 'food' at (70, 70): a world holds at most 64 food sources");
}

TEST(FoodSources, BlockUntilTheLastUnitIsTaken)
{
  World w = emptyWorld();
  w.addSource(FoodSource{"food", Cell{8, 8}, 2});
  EXPECT_TRUE(w.blocksMovement(Cell{8, 8}));
  EXPECT_FALSE(w.blocksSight(Cell{8, 8}));
  EXPECT_EQ(w.sourceAt(Cell{8, 8}), 0);
  EXPECT_FALSE(w.reachableFrom(Cell{2, 2})[w.cellIndex(Cell{8, 8})]);
  EXPECT_TRUE(w.takeUnit(0));
  EXPECT_TRUE(w.blocksMovement(Cell{8, 8}));
  EXPECT_TRUE(w.takeUnit(0));
  EXPECT_EQ(w.sources()[0].amount, 0);
  EXPECT_FALSE(w.blocksMovement(Cell{8, 8}));
  EXPECT_EQ(w.sourceAt(Cell{8, 8}), -1);
  EXPECT_TRUE(w.reachableFrom(Cell{2, 2})[w.cellIndex(Cell{8, 8})]);
  EXPECT_FALSE(w.takeUnit(0));
  EXPECT_THROW(w.takeUnit(1), std::out_of_range);
}

TEST(FoodSources, SeenNearestFirstAndNotOnceEmpty)
{
  World w = emptyWorld();
  w.addSource(FoodSource{"food", Cell{2, 12}, 1});  // 10 ahead
  w.addSource(FoodSource{"food", Cell{2, 6}, 1});   // 4 ahead
  w.addSource(FoodSource{"food", Cell{4, 8}, 1});   // about 6.3 ahead, to the right
  lm_nav::core::SensorParams sp;
  lm_nav::core::Rng rng(1);
  const lm_nav::core::Pose pose = lm_nav::core::poseAt(Cell{2, 2}, 90.0);
  auto obs = lm_nav::core::observe(w, pose, false, 1, sp, rng);
  std::vector<std::string> colours;
  std::vector<double> distances;
  for (const auto& o : obs.objects)
  {
    colours.push_back(o.colour);
    distances.push_back(o.distance);
  }
  ASSERT_EQ(colours, (std::vector<std::string>{"food", "food", "food", "nest"}));
  EXPECT_DOUBLE_EQ(distances[0], 4.0);
  EXPECT_GT(distances[1], 4.0);
  EXPECT_LT(distances[1], 10.0);
  EXPECT_DOUBLE_EQ(distances[2], 10.0);
  w.takeUnit(1);
  obs = lm_nav::core::observe(w, pose, false, 1, sp, rng);
  ASSERT_EQ(obs.objects.size(), 3u);
  EXPECT_DOUBLE_EQ(obs.findObject("food")->distance, distances[1]);  // the nearest is gone: the next one first
}

}  // namespace
