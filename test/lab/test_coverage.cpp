// uncoveredCells() (tabulated lines of sight over a padded mask) against a brute force that walks
// every line with lineOfSight(): bounded and torus, small grids where the range wraps, occlusion
// on and off, crowded obstacles.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "coverage_oracle.h"
#include "lm_nav/core/rng.h"
#include "lm_nav/core/sensors.h"
#include "lm_nav/lab/coverage.h"
#include "lm_nav/lab/generator.h"

using lm_nav::core::Cell;
using lm_nav::core::Topology;
using lm_nav::core::World;

namespace
{
/// Random blocks and landmarks, with no coverage repair: plenty of shadowed cells.
World randomWorld(int width, int height, Topology topology, int blocks, int landmarks, uint64_t seed)
{
  lm_nav::core::Rng rng(seed);
  World w(width, height, topology);
  w.setHome(lm_nav::core::Home{Cell{0, 0}, 90.0, "nest"});
  std::vector<lm_nav::core::ObstacleBlock> bs;
  for (int i = 0; i < blocks; ++i)
  {
    lm_nav::core::ObstacleBlock b{rng.uniformInt(0, width - 1), rng.uniformInt(0, height - 1), rng.uniformInt(1, 5),
                                  rng.uniformInt(1, 5)};
    bool clear = true;
    w.forEachBlockCell(b, [&](Cell c) { clear = clear && c != w.home().cell; });
    if (clear)
      bs.push_back(b);
  }
  w.setObstacleBlocks(bs);
  for (int i = 0, tries = 0; i < landmarks && tries < 1000; ++tries)
  {
    const Cell c{rng.uniformInt(0, width - 1), rng.uniformInt(0, height - 1)};
    if (!w.isFree(c) || c == w.home().cell)
      continue;
    w.addLandmark(lm_nav::core::Landmark{c, lm_nav::lab::landmarkColourName(i), {}});
    ++i;
  }
  return w;
}

struct Case
{
  int width;
  int height;
  Topology topology;
  int blocks;
  int landmarks;
  double range;
  bool occlusion;
};

TEST(Coverage, TabulatedLinesAgreeWithWalkingEveryLine)
{
  const Case cases[] = {
      {100, 100, Topology::Bounded, 60, 25, 20.0, true},
      {100, 100, Topology::Torus, 60, 25, 20.0, true},
      {60, 40, Topology::Bounded, 80, 12, 7.5, true},
      {60, 40, Topology::Torus, 80, 12, 7.5, true},
      {15, 9, Topology::Torus, 6, 3, 20.0, true},
      {15, 9, Topology::Bounded, 6, 3, 20.0, true},
      {30, 30, Topology::Torus, 20, 4, 14.0, true},
      {50, 50, Topology::Bounded, 40, 6, 10.0, false},
      {1, 1, Topology::Torus, 0, 0, 3.0, true},
      {200, 3, Topology::Torus, 10, 5, 70.0, true},
      // Disks that wrap or are clipped, with many landmarks: looked for nearest first, by bucket.
      {70, 50, Topology::Torus, 120, 60, 30.0, true},
      {70, 50, Topology::Bounded, 120, 60, 30.0, true},
      {90, 37, Topology::Torus, 150, 40, 120.0, true},
      {90, 37, Topology::Bounded, 150, 40, 120.0, true},
      {33, 47, Topology::Torus, 60, 30, 16.5, false},
  };
  size_t shadowed = 0;
  for (const Case& k : cases)
  {
    for (uint64_t seed = 1; seed <= 4; ++seed)
    {
      const World w = randomWorld(k.width, k.height, k.topology, k.blocks, k.landmarks, seed);
      const std::vector<Cell> expected = lm_nav::test::bruteForceUncovered(w, k.range, k.occlusion);
      const std::vector<Cell> got = lm_nav::lab::uncoveredCells(w, k.range, k.occlusion);
      ASSERT_EQ(got.size(), expected.size()) << k.width << "x" << k.height << " seed " << seed;
      for (size_t i = 0; i < got.size(); ++i)
        ASSERT_TRUE(got[i] == expected[i]) << k.width << "x" << k.height << " seed " << seed << " cell " << i;
      shadowed += got.size();
    }
  }
  EXPECT_GT(shadowed, 100u);  // the cases do exercise uncovered cells
}

/// Cells that see landmark `lm` (by cell index), walking every line.
std::vector<uint8_t> bruteForceSeenBy(const World& w, const lm_nav::core::Landmark& lm, double range, bool occlusion)
{
  std::vector<uint8_t> seen(w.cellCount(), 0);
  for (int y = 0; y < w.height(); ++y)
  {
    for (int x = 0; x < w.width(); ++x)
    {
      double dx, dy;
      w.displacement(x + 0.5, y + 0.5, lm.cell.x + 0.5, lm.cell.y + 0.5, dx, dy);
      if (std::hypot(dx, dy) <= range &&
          (!occlusion || lm_nav::core::lineOfSight(w, x + 0.5, y + 0.5, lm.cell.x + 0.5, lm.cell.y + 0.5)))
        seen[w.cellIndex(Cell{x, y})] = 1;
    }
  }
  return seen;
}

TEST(Coverage, KeptUpToDateAsBlocksMoveAndLandmarksComeAgreesWithWalkingEveryLine)
{
  // The grid follows the world through many changes (blocks moved, dropped and added, landmarks
  // added one by one or several at once) and after each one agrees with the brute force: the
  // counted coverage (torus and bounded), and the recounted one (a torus the range wraps onto, no
  // occlusion, a range beyond the tables).
  const Case cases[] = {
      {100, 100, Topology::Bounded, 60, 25, 20.0, true}, {100, 100, Topology::Torus, 60, 25, 20.0, true},
      {60, 40, Topology::Bounded, 80, 12, 7.5, true},    {45, 33, Topology::Torus, 50, 9, 10.0, true},
      {15, 9, Topology::Torus, 6, 3, 20.0, true},        {50, 50, Topology::Bounded, 40, 6, 10.0, false},
      {200, 3, Topology::Torus, 10, 5, 70.0, true},
  };
  size_t shadowed = 0, checks = 0;
  for (const Case& k : cases)
  {
    World w = randomWorld(k.width, k.height, k.topology, k.blocks, k.landmarks, 7);
    lm_nav::core::Rng rng(99);
    lm_nav::lab::CoverageGrid grid;
    grid.reset(w, k.range, k.occlusion);
    for (int step = 0; step < 12; ++step)
    {
      const std::vector<Cell> expected = lm_nav::test::bruteForceUncovered(w, k.range, k.occlusion);
      const std::vector<Cell> got = grid.uncovered(w);
      ASSERT_EQ(got.size(), expected.size()) << k.width << "x" << k.height << " step " << step;
      for (size_t i = 0; i < got.size(); ++i)
        ASSERT_TRUE(got[i] == expected[i]) << k.width << "x" << k.height << " step " << step << " cell " << i;
      shadowed += got.size();
      ++checks;
      // Some blocks move, one goes, one comes; then landmarks on free cells.
      std::vector<lm_nav::core::ObstacleBlock> blocks = w.obstacleBlocks();
      if (!blocks.empty())
        blocks.erase(blocks.begin() + rng.uniformInt(0, static_cast<int>(blocks.size()) - 1));
      for (auto& b : blocks)
      {
        if (rng.uniformInt(0, 3) == 0)
        {
          b.x = rng.uniformInt(0, k.width - 1);
          b.y = rng.uniformInt(0, k.height - 1);
        }
      }
      blocks.push_back(lm_nav::core::ObstacleBlock{rng.uniformInt(0, k.width - 1), rng.uniformInt(0, k.height - 1),
                                                   rng.uniformInt(1, 6), rng.uniformInt(1, 6)});
      std::vector<lm_nav::core::ObstacleBlock> clear;
      for (const auto& b : blocks)
      {
        bool ok = true;
        w.forEachBlockCell(b, [&](Cell c) { ok = ok && w.landmarkAt(c) < 0 && c != w.home().cell; });
        if (ok)
          clear.push_back(b);
      }
      w.setObstacleBlocks(clear);
      const int added = step % 3;  // 0, 1 or 2 landmarks, taken in by refresh()
      for (int i = 0, tries = 0; i < added && tries < 1000; ++tries)
      {
        const Cell c{rng.uniformInt(0, k.width - 1), rng.uniformInt(0, k.height - 1)};
        if (!w.isFree(c) || c == w.home().cell)
          continue;
        w.addLandmark(lm_nav::core::Landmark{c, "extra_" + std::to_string(step) + "_" + std::to_string(i), {}});
        ++i;
      }
      grid.refresh(w);
      // One more landmark taken in alone, and what it sees.
      for (int tries = 0; tries < 1000; ++tries)
      {
        const Cell c{rng.uniformInt(0, k.width - 1), rng.uniformInt(0, k.height - 1)};
        if (!w.isFree(c) || c == w.home().cell)
          continue;
        w.addLandmark(lm_nav::core::Landmark{c, "alone_" + std::to_string(step), {}});
        grid.landmarkAdded(w);
        std::vector<uint8_t> mask(w.cellCount(), 0);
        grid.markSeenBy(w, w.landmarks().size() - 1, mask);
        ASSERT_EQ(mask, bruteForceSeenBy(w, w.landmarks().back(), k.range, k.occlusion))
            << k.width << "x" << k.height << " step " << step;
        break;
      }
    }
  }
  EXPECT_EQ(checks, 7u * 12u);
  EXPECT_GT(shadowed, 100u);  // the cases do exercise uncovered cells
}
/// One cell of obstacle walked over a 26 x 22 grid, taken in after each step, checked against the
/// brute force each time; at most `edge_indices` tabulated for the disks past the edge.
void walkOneCellBlock(Topology t, double range, size_t edge_indices)
{
  World w(26, 22, t);
  w.setHome(lm_nav::core::Home{Cell{8, 8}, 90.0, "nest"});
  const std::vector<lm_nav::core::ObstacleBlock> fixed = {{5, 2, 2, 1}, {16, 9, 1, 3}, {22, 17, 2, 2}, {1, 14, 1, 2}};
  w.setObstacleBlocks(fixed);
  const Cell landmarks[] = {{3, 3}, {13, 11}, {24, 20}, {0, 12}, {20, 1}, {20, 9}};
  for (const Cell c : landmarks)
    w.addLandmark(
        lm_nav::core::Landmark{c, lm_nav::lab::landmarkColourName(static_cast<int>(w.landmarks().size())), {}});
  lm_nav::lab::CoverageGrid grid;
  grid.limitEdgeIndices(edge_indices);
  grid.reset(w, range, true);
  size_t steps = 0, shadowed = 0;
  for (int y = 0; y < w.height(); ++y)
  {
    for (int x = 0; x < w.width(); ++x)
    {
      if (!w.isFree(Cell{x, y}) || Cell{x, y} == w.home().cell)
        continue;
      std::vector<lm_nav::core::ObstacleBlock> blocks = fixed;
      blocks.push_back(lm_nav::core::ObstacleBlock{x, y, 1, 1});
      w.setObstacleBlocks(blocks);
      grid.refresh(w);
      const std::vector<Cell> expected = lm_nav::test::bruteForceUncovered(w, range);
      const std::vector<Cell> got = grid.uncovered(w);
      ASSERT_EQ(got.size(), expected.size()) << lm_nav::core::toString(t) << " block at " << x << ", " << y;
      for (size_t i = 0; i < got.size(); ++i)
        ASSERT_TRUE(got[i] == expected[i]) << lm_nav::core::toString(t) << " block at " << x << ", " << y;
      shadowed += got.size();
      ++steps;
    }
  }
  EXPECT_GT(steps, 500u);
  EXPECT_GT(shadowed, steps);  // shadowed cells at every step, on average
}

TEST(Coverage, KeptUpToDateAsOneCellBlockWalksOverEveryCell)
{
  // Every cell of every disk changes in turn (the first and last rows, across the seam of the
  // torus, off the edge of the bounded grid, a disk that just fits), among fixed blocks that
  // shadow cells. The disks past the edge are reached through tabulated cell indices, all of them,
  // one (a budget of 200 holds one disk), or none.
  for (const double range : {6.0, 6.5})
  {
    for (Topology t : {Topology::Bounded, Topology::Torus})
    {
      for (const size_t edge_indices : {size_t{1} << 20, size_t{200}, size_t{0}})
        walkOneCellBlock(t, range, edge_indices);
    }
  }
}
}  // namespace
