#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "lm_nav/core/rng.h"
#include "lm_nav/core/world.h"
#include "lm_nav_test/error_of.h"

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

namespace
{
using lm_nav::core::ObstacleBlock;

/// Random blocks, some larger than the grid, some off it, many across the seam of a torus.
std::vector<ObstacleBlock> randomBlocks(lm_nav::core::Rng& rng, const World& w, int n)
{
  std::vector<ObstacleBlock> blocks;
  for (int i = 0; i < n; ++i)
  {
    const int big = rng.uniformInt(0, 9) == 0 ? 3 * std::max(w.width(), w.height()) : 6;
    blocks.push_back(ObstacleBlock{rng.uniformInt(-2 * w.width(), 3 * w.width()),
                                   rng.uniformInt(-2 * w.height(), 3 * w.height()), rng.uniformInt(1, big),
                                   rng.uniformInt(1, big)});
  }
  return blocks;
}

/// The obstacle mask the blocks' cells give, one cell at a time (forEachBlockCell()).
std::vector<uint8_t> cellByCell(const World& w, const std::vector<ObstacleBlock>& blocks)
{
  std::vector<uint8_t> mask(w.cellCount(), 0);
  for (const ObstacleBlock& b : blocks)
    w.forEachBlockCell(b, [&](Cell c) { mask[w.cellIndex(c)] = 1; });
  return mask;
}

/// Breadth first over free cells, the plain way: the oracle of reachableFrom().
std::vector<uint8_t> plainReach(const World& w, Cell from)
{
  std::vector<uint8_t> seen(w.cellCount(), 0);
  if (!w.isFree(from))
    return seen;
  std::vector<Cell> queue{from};
  seen[w.cellIndex(from)] = 1;
  for (size_t head = 0; head < queue.size(); ++head)
  {
    const Cell c = queue[head];
    const Cell next[] = {{c.x + 1, c.y}, {c.x - 1, c.y}, {c.x, c.y + 1}, {c.x, c.y - 1}};
    for (Cell n : next)
    {
      auto m = w.wrap(n);
      if (m && w.isFree(*m) && !seen[w.cellIndex(*m)])
      {
        seen[w.cellIndex(*m)] = 1;
        queue.push_back(*m);
      }
    }
  }
  return seen;
}

TEST(World, BlocksSetByRowsAgreeWithTheirCellsOneByOne)
{
  // Bounded and torus, grids of one row or column up, blocks larger than the grid, off it and
  // across the seam: the mask and the sight mask as the blocks' cells give them.
  lm_nav::core::Rng rng(41);
  const int sides[][2] = {{1, 1}, {1, 7}, {9, 1}, {2, 2}, {13, 8}, {40, 40}, {100, 3}};
  int rounds = 0;
  for (const auto& side : sides)
  {
    for (Topology t : {Topology::Bounded, Topology::Torus})
    {
      for (int round = 0; round < 40; ++round, ++rounds)
      {
        World w(side[0], side[1], t);
        const std::vector<ObstacleBlock> blocks = randomBlocks(rng, w, rng.uniformInt(0, 12));
        // Home on a cell no block covers, or no world to set them on.
        const std::vector<uint8_t> mask = cellByCell(w, blocks);
        size_t home = 0;
        while (home < mask.size() && mask[home])
          ++home;
        if (home == mask.size())
          continue;
        w.setHome(
            lm_nav::core::Home{Cell{static_cast<int>(home) % side[0], static_cast<int>(home) / side[0]}, 90.0, "nest"});
        w.setObstacleBlocks(blocks);
        int count = 0;
        for (int y = 0; y < side[1]; ++y)
        {
          for (int x = 0; x < side[0]; ++x)
          {
            const Cell c{x, y};
            ASSERT_EQ(w.isObstacle(c), mask[w.cellIndex(c)] != 0) << side[0] << "x" << side[1] << " round " << round;
            ASSERT_EQ(w.blocksSight(c), mask[w.cellIndex(c)] != 0);
            count += mask[w.cellIndex(c)];
          }
        }
        EXPECT_EQ(w.obstacleCellCount(), count);
      }
    }
  }
  EXPECT_GT(rounds, 400);
}

TEST(World, BlockRefusalsNameTheFirstBlockAtFaultAndChangeNothing)
{
  World w(20, 20, Topology::Torus);
  w.setHome(lm_nav::core::Home{Cell{1, 1}, 90.0, "nest"});
  w.addLandmark(lm_nav::core::Landmark{Cell{10, 10}, "red", {}});
  w.setTarget(lm_nav::core::Target{"food", Cell{15, 15}});
  w.setObstacleBlocks({ObstacleBlock{4, 4, 2, 2}});
  const std::vector<uint8_t> before = w.sightMask();
  // Block 1 covers the target, block 2 has no size, block 3 covers the landmark: block 1 is named.
  EXPECT_EQ(errorOf(
                [&]
                {
                  w.setObstacleBlocks({ObstacleBlock{0, 5, 2, 2}, ObstacleBlock{14, 14, 2, 2},
                                       ObstacleBlock{3, 3, 0, 2}, ObstacleBlock{9, 9, 3, 3}});
                }),
            "obstacle block 1 covers the target at (15, 15)");
  EXPECT_EQ(errorOf(
                [&] {
                  w.setObstacleBlocks({ObstacleBlock{3, 3, 2, -1}, ObstacleBlock{9, 9, 3, 3}});
                }),
            "obstacle block 0 has a non-positive size 2 x -1");
  // Across the seam onto home: the cell named is the first of the block's cells that is refused.
  EXPECT_EQ(errorOf(
                [&] {
                  w.setObstacleBlocks({ObstacleBlock{2, 2, 1, 1}, ObstacleBlock{19, 19, 3, 3}});
                }),
            "obstacle block 1 covers home at (1, 1)");
  EXPECT_EQ(errorOf(
                [&] {
                  w.setObstacleBlocks({ObstacleBlock{-11, -11, 2, 2}});
                }),
            "obstacle block 0 covers landmark 'red' at (10, 10)");
  EXPECT_EQ(w.sightMask(), before);
  EXPECT_EQ(w.obstacleBlocks().size(), 1u);
}

TEST(World, ScanlineReachabilityAgreesWithBreadthFirst)
{
  // Random walls on bounded and torus grids (one row, one column, the seam), from random cells,
  // with and without a target in the way.
  lm_nav::core::Rng rng(43);
  const int sides[][2] = {{1, 1}, {1, 9}, {11, 1}, {2, 2}, {12, 7}, {30, 30}, {64, 5}};
  size_t reached = 0;
  for (const auto& side : sides)
  {
    for (Topology t : {Topology::Bounded, Topology::Torus})
    {
      for (int round = 0; round < 30; ++round)
      {
        World w(side[0], side[1], t);
        const Cell home{rng.uniformInt(0, side[0] - 1), rng.uniformInt(0, side[1] - 1)};
        w.setHome(lm_nav::core::Home{home, 90.0, "nest"});
        std::vector<ObstacleBlock> blocks;
        for (const ObstacleBlock& b : randomBlocks(rng, w, rng.uniformInt(0, 10)))
        {
          bool clear = true;
          w.forEachBlockCell(b, [&](Cell c) { clear = clear && c != home; });
          if (clear && b.w < 4 * side[0] && b.h < 4 * side[1])
            blocks.push_back(b);
        }
        w.setObstacleBlocks(blocks);
        const Cell target{rng.uniformInt(0, side[0] - 1), rng.uniformInt(0, side[1] - 1)};
        if (round % 2 && w.isFree(target) && target != home)
          w.setTarget(lm_nav::core::Target{"food", target});
        for (int k = 0; k < 3; ++k)
        {
          const Cell from = k == 0 ? home : Cell{rng.uniformInt(0, side[0] - 1), rng.uniformInt(0, side[1] - 1)};
          const std::vector<uint8_t> expected = plainReach(w, from);
          ASSERT_EQ(w.reachableFrom(from), expected) << side[0] << "x" << side[1] << " round " << round;
          for (uint8_t r : expected)
            reached += r;
        }
      }
    }
  }
  EXPECT_GT(reached, 10000u);  // the cases do reach far
}
}  // namespace
