#include <gtest/gtest.h>

#include <stdexcept>

#include "../error_of.h"
#include "lm_nav/core/world.h"

using lm_nav::core::Cell;
using lm_nav::core::Topology;
using lm_nav::core::World;

namespace
{
using lm_nav::test::errorOf;

TEST(World, RefusesNonPositiveSize)
{
  EXPECT_EQ(errorOf([] { World(-5, 10, Topology::Bounded); }), "parameter 'width' = -5: must be >= 1");
  EXPECT_EQ(errorOf([] { World(10, 0, Topology::Bounded); }), "parameter 'height' = 0: must be >= 1");
}

TEST(World, WrapOnTorusClipOnBounded)
{
  World torus(10, 8, Topology::Torus);
  EXPECT_EQ(*torus.wrap(Cell{-1, 0}), (Cell{9, 0}));
  EXPECT_EQ(*torus.wrap(Cell{10, 0}), (Cell{0, 0}));
  EXPECT_EQ(*torus.wrap(Cell{3, -1}), (Cell{3, 7}));
  EXPECT_EQ(*torus.wrap(Cell{3, 8}), (Cell{3, 0}));
  EXPECT_EQ(*torus.wrap(Cell{-21, 17}), (Cell{9, 1}));
  World bounded(10, 8, Topology::Bounded);
  EXPECT_FALSE(bounded.wrap(Cell{-1, 0}).has_value());
  EXPECT_FALSE(bounded.wrap(Cell{0, 8}).has_value());
  EXPECT_EQ(*bounded.wrap(Cell{9, 7}), (Cell{9, 7}));
}

TEST(World, DisplacementTakesTheShortWayRoundATorus)
{
  World torus(100, 100, Topology::Torus);
  double dx, dy;
  torus.displacement(1.5, 50.5, 98.5, 50.5, dx, dy);
  EXPECT_DOUBLE_EQ(dx, -3.0);
  EXPECT_DOUBLE_EQ(dy, 0.0);
  torus.displacement(50.5, 99.5, 50.5, 0.5, dx, dy);
  EXPECT_DOUBLE_EQ(dy, 1.0);
  World bounded(100, 100, Topology::Bounded);
  bounded.displacement(1.5, 50.5, 98.5, 50.5, dx, dy);
  EXPECT_DOUBLE_EQ(dx, 97.0);
}

TEST(World, BlocksWrapOnTorusAndClipOnBounded)
{
  World torus(10, 10, Topology::Torus);
  torus.setHome(lm_nav::core::Home{Cell{5, 5}, 90.0, "nest"});
  torus.setObstacleBlocks({lm_nav::core::ObstacleBlock{9, 9, 2, 2}});
  EXPECT_EQ(torus.obstacleCellCount(), 4);
  EXPECT_TRUE(torus.isObstacle(Cell{0, 0}));
  EXPECT_TRUE(torus.isObstacle(Cell{9, 0}));
  World bounded(10, 10, Topology::Bounded);
  bounded.setHome(lm_nav::core::Home{Cell{5, 5}, 90.0, "nest"});
  bounded.setObstacleBlocks({lm_nav::core::ObstacleBlock{9, 9, 2, 2}});
  EXPECT_EQ(bounded.obstacleCellCount(), 1);
}

TEST(World, OccupancyRules)
{
  World w(20, 20, Topology::Bounded);
  w.setHome(lm_nav::core::Home{Cell{1, 1}, 90.0, "nest"});
  w.setObstacleBlocks({lm_nav::core::ObstacleBlock{5, 5, 2, 1}});
  w.addLandmark(lm_nav::core::Landmark{Cell{10, 10}, "red", {}});
  w.setTarget(lm_nav::core::Target{"food", Cell{15, 15}});
  EXPECT_TRUE(w.blocksMovement(Cell{5, 5}));
  EXPECT_TRUE(w.blocksSight(Cell{5, 5}));
  EXPECT_TRUE(w.blocksMovement(Cell{10, 10}));
  EXPECT_TRUE(w.blocksSight(Cell{10, 10}));
  EXPECT_TRUE(w.blocksMovement(Cell{15, 15}));
  EXPECT_FALSE(w.blocksSight(Cell{15, 15}));   // the target blocks movement, not sight
  EXPECT_FALSE(w.blocksMovement(Cell{1, 1}));  // the nest blocks nothing
  EXPECT_EQ(w.landmarkAt(Cell{10, 10}), 0);
  EXPECT_EQ(w.landmarkAt(Cell{11, 10}), -1);
}

TEST(World, LandmarkErrorsNameWhatIsWrong)
{
  World w(20, 20, Topology::Bounded);
  w.setHome(lm_nav::core::Home{Cell{1, 1}, 90.0, "nest"});
  w.addLandmark(lm_nav::core::Landmark{Cell{10, 10}, "red", {}});
  EXPECT_EQ(errorOf(
                [&] {
                  w.addLandmark(lm_nav::core::Landmark{Cell{20, 3}, "blue", {}});
                }),
            "landmark 'blue' at (20, 3) is off the 20 x 20 grid");
  EXPECT_EQ(errorOf(
                [&] {
                  w.addLandmark(lm_nav::core::Landmark{Cell{3, 3}, "red", {}});
                }),
            "duplicate landmark colour 'red'");
  EXPECT_EQ(errorOf(
                [&] {
                  w.addLandmark(lm_nav::core::Landmark{Cell{10, 10}, "blue", {}});
                }),
            "landmark 'blue' at (10, 10) is on an occupied cell");
  EXPECT_EQ(errorOf(
                [&] {
                  w.setObstacleBlocks({lm_nav::core::ObstacleBlock{9, 9, 3, 3}});
                }),
            "obstacle block 0 covers landmark 'red' at (10, 10)");
  EXPECT_EQ(errorOf(
                [&] {
                  w.setObstacleBlocks({lm_nav::core::ObstacleBlock{0, 0, 2, 2}});
                }),
            "obstacle block 0 covers home at (1, 1)");
}

TEST(World, ReachabilityFollowsFreeCells)
{
  World w(10, 3, Topology::Bounded);
  w.setHome(lm_nav::core::Home{Cell{0, 1}, 90.0, "nest"});
  w.setObstacleBlocks({lm_nav::core::ObstacleBlock{5, 0, 1, 3}});  // a wall across the grid
  auto reach = w.reachableFrom(Cell{0, 1});
  EXPECT_TRUE(reach[1 * 10 + 4]);
  EXPECT_FALSE(reach[1 * 10 + 6]);
  World t(10, 3, Topology::Torus);  // on a torus the wall can be walked round across the seam
  t.setHome(lm_nav::core::Home{Cell{0, 1}, 90.0, "nest"});
  t.setObstacleBlocks({lm_nav::core::ObstacleBlock{5, 0, 1, 3}});
  reach = t.reachableFrom(Cell{0, 1});
  EXPECT_TRUE(reach[1 * 10 + 6]);
}
}  // namespace
