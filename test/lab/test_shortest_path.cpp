// The oracle baselines' planner against plain Dijkstra on random worlds, bounded and toroidal: the
// same cost, and a path that is legal move by move.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <limits>
#include <optional>
#include <vector>

#include "lm_nav/core/rng.h"
#include "lm_nav/lab/shortest_path.h"
#include "lm_nav_test/error_of.h"

namespace
{
using lm_nav::core::Cell;
using lm_nav::core::Topology;
using lm_nav::core::World;
using lm_nav::lab::kDiagonalCost;
using lm_nav::lab::kStraightCost;

/// Whether a move from `a` to `b` is one the planner may take (a neighbour, free or the goal, no
/// corner cut), and its cost; nullopt when it is not.
std::optional<int64_t> moveCost(const World& w, Cell a, Cell b, Cell goal)
{
  for (int dx = -1; dx <= 1; ++dx)
  {
    for (int dy = -1; dy <= 1; ++dy)
    {
      if ((dx == 0 && dy == 0) || w.wrap(Cell{a.x + dx, a.y + dy}) != std::optional<Cell>(b))
        continue;
      if (w.blocksMovement(b) && !(b == goal))
        return std::nullopt;
      if (dx != 0 && dy != 0)
      {
        const auto sa = w.wrap(Cell{a.x + dx, a.y});
        const auto sb = w.wrap(Cell{a.x, a.y + dy});
        if (!sa || !sb || w.blocksMovement(*sa) || w.blocksMovement(*sb))
          return std::nullopt;
        return kDiagonalCost;
      }
      return kStraightCost;
    }
  }
  return std::nullopt;
}

/// Plain Dijkstra, every cell scanned for the nearest open one: slow and obviously right.
int64_t dijkstra(const World& w, Cell start, Cell goal)
{
  const int n = w.width() * w.height();
  const auto cellAt = [&](int i) { return Cell{i % w.width(), i / w.width()}; };
  std::vector<int64_t> dist(static_cast<size_t>(n), std::numeric_limits<int64_t>::max());
  std::vector<bool> done(static_cast<size_t>(n), false);
  dist[w.cellIndex(start)] = 0;
  for (;;)
  {
    int best = -1;
    for (int i = 0; i < n; ++i)
    {
      if (!done[static_cast<size_t>(i)] && dist[static_cast<size_t>(i)] != std::numeric_limits<int64_t>::max() &&
          (best < 0 || dist[static_cast<size_t>(i)] < dist[static_cast<size_t>(best)]))
        best = i;
    }
    if (best < 0)
      return -1;
    const Cell c = cellAt(best);
    if (c == goal)
      return dist[static_cast<size_t>(best)];
    done[static_cast<size_t>(best)] = true;
    if (w.blocksMovement(c) && !(c == start))
      continue;  // only the goal may be a blocked cell, and it ends the search
    for (int i = 0; i < n; ++i)
    {
      const auto m = moveCost(w, c, cellAt(i), goal);
      if (m && dist[static_cast<size_t>(best)] + *m < dist[static_cast<size_t>(i)])
        dist[static_cast<size_t>(i)] = dist[static_cast<size_t>(best)] + *m;
    }
  }
}

World randomWorld(lm_nav::core::Rng& rng, Topology topology)
{
  const int width = rng.uniformInt(3, 14);
  const int height = rng.uniformInt(3, 14);
  World w(width, height, topology);
  std::vector<lm_nav::core::ObstacleBlock> blocks;
  const int count = rng.uniformInt(0, width * height / 3);
  const Cell home = w.home().cell;
  for (int i = 0; i < count; ++i)
  {
    const int bw = rng.uniformInt(1, 3);  // within the grid: no block wraps
    const lm_nav::core::ObstacleBlock b{rng.uniformInt(0, width - bw), rng.uniformInt(0, height - 1), bw, 1};
    if (!(home.y == b.y && home.x >= b.x && home.x < b.x + b.w))  // a block may not cover home
      blocks.push_back(b);
  }
  w.setObstacleBlocks(blocks);
  return w;
}

TEST(ShortestPath, CostsWhatPlainDijkstraFindsAndEveryMoveIsLegal)
{
  lm_nav::core::Rng rng(7);
  int reachable = 0, unreachable = 0, across_seam = 0;
  for (int trial = 0; trial < 400; ++trial)
  {
    const Topology topology = trial % 2 == 0 ? Topology::Bounded : Topology::Torus;
    const World w = randomWorld(rng, topology);
    const Cell start{rng.uniformInt(0, w.width() - 1), rng.uniformInt(0, w.height() - 1)};
    const Cell goal{rng.uniformInt(0, w.width() - 1), rng.uniformInt(0, w.height() - 1)};
    const auto path = lm_nav::lab::shortestPath(w, start, goal);
    const int64_t expected = dijkstra(w, start, goal);
    if (expected < 0)
    {
      EXPECT_TRUE(path.cells.empty()) << "trial " << trial;
      ++unreachable;
      continue;
    }
    ++reachable;
    ASSERT_FALSE(path.cells.empty()) << "trial " << trial;
    EXPECT_EQ(path.cost, expected) << "trial " << trial;
    EXPECT_EQ(path.cells.front(), start);
    EXPECT_EQ(path.cells.back(), goal);
    int64_t sum = 0;
    for (size_t k = 1; k < path.cells.size(); ++k)
    {
      const auto m = moveCost(w, path.cells[k - 1], path.cells[k], goal);
      ASSERT_TRUE(m.has_value()) << "trial " << trial << ": an illegal move at " << k;
      sum += *m;
      across_seam +=
          std::abs(path.cells[k].x - path.cells[k - 1].x) > 1 || std::abs(path.cells[k].y - path.cells[k - 1].y) > 1;
    }
    EXPECT_EQ(sum, path.cost) << "trial " << trial;
  }
  // The random worlds reach every case: paths found, walled-off goals, paths across a torus seam.
  EXPECT_GT(reachable, 200);
  EXPECT_GT(unreachable, 20);
  EXPECT_GT(across_seam, 20);
  std::printf("shortest paths: %d found, %d unreachable, %d moves across a seam\n", reachable, unreachable,
              across_seam);
}

TEST(ShortestPath, EdgesOfTheGrid)
{
  World bounded(10, 4, Topology::Bounded);
  auto p = lm_nav::lab::shortestPath(bounded, {0, 0}, {0, 0});
  EXPECT_EQ(p.cells, (std::vector<Cell>{Cell{0, 0}})) << "the start is the goal";
  EXPECT_EQ(p.cost, 0);
  p = lm_nav::lab::shortestPath(bounded, {0, 1}, {9, 1});
  EXPECT_EQ(p.cost, 9 * kStraightCost) << "no way round the edge of a bounded grid";
  World torus(10, 4, Topology::Torus);
  p = lm_nav::lab::shortestPath(torus, {0, 1}, {9, 1});
  EXPECT_EQ(p.cells, (std::vector<Cell>{Cell{0, 1}, Cell{9, 1}})) << "one step across the seam";
  // A wall whose only gap is diagonal, between (2, 2) and (3, 1): the corner may not be cut.
  World wall(5, 5, Topology::Bounded);
  wall.setHome({{0, 4}, 90.0, "nest"});
  wall.setObstacleBlocks({{2, 0, 1, 2}, {3, 2, 2, 1}});
  EXPECT_TRUE(lm_nav::lab::shortestPath(wall, {0, 0}, {4, 0}).cells.empty());
  wall.setObstacleBlocks({{2, 0, 1, 2}, {4, 2, 1, 1}});  // (3, 2) open: round by it
  p = lm_nav::lab::shortestPath(wall, {0, 0}, {4, 0});
  ASSERT_FALSE(p.cells.empty());
  for (const Cell& c : p.cells)
    EXPECT_FALSE(wall.blocksMovement(c));
  EXPECT_EQ(p.cost, dijkstra(wall, {0, 0}, {4, 0}));
  EXPECT_GT(p.cost, 4 * kStraightCost) << "round the wall's end, not through it";
  // A goal that blocks movement (the target) is reached from beside it; one walled in is not.
  World target(5, 5, Topology::Bounded);
  target.setTarget({"food", {4, 4}});
  EXPECT_EQ(lm_nav::lab::shortestPath(target, {0, 0}, {4, 4}).cost, 4 * kDiagonalCost);
  World closed(5, 5, Topology::Bounded);
  closed.setObstacleBlocks({{3, 0, 1, 5}});
  EXPECT_TRUE(lm_nav::lab::shortestPath(closed, {0, 0}, {4, 4}).cells.empty());
  EXPECT_EQ(lm_nav::test::errorOf<std::invalid_argument>(
                [&] {
                  lm_nav::lab::shortestPath(closed, {0, 0}, {5, 0});
                }),
            "shortestPath: (5, 0) is off the 5 x 5 grid");
}
}  // namespace
