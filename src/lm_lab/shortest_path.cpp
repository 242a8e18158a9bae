#include "lm_nav/lab/shortest_path.h"

#include <algorithm>
#include <cstdlib>
#include <queue>
#include <stdexcept>
#include <string>
#include <tuple>

namespace lm_nav
{
namespace lab
{
using namespace core;

namespace
{
/// The 8 moves, side ones first: the order ties are broken in.
constexpr int kMoves[8][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}, {1, 1}, {-1, 1}, {-1, -1}, {1, -1}};

/// Octile distance in millionths of a cell, across the seam on a torus: never more than the cost
/// of the shortest path, so A* returns a shortest one.
int64_t octile(const World& w, Cell a, Cell b)
{
  int64_t dx = std::abs(a.x - b.x);
  int64_t dy = std::abs(a.y - b.y);
  if (w.topology() == Topology::Torus)
  {
    dx = std::min<int64_t>(dx, w.width() - dx);
    dy = std::min<int64_t>(dy, w.height() - dy);
  }
  const int64_t diagonal = std::min(dx, dy);
  return diagonal * kDiagonalCost + (std::max(dx, dy) - diagonal) * kStraightCost;
}

std::string cellText(Cell c)
{
  return "(" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")";
}
}  // namespace

GridPath shortestPath(const World& world, Cell start, Cell goal)
{
  if (!world.inside(start) || !world.inside(goal))
    throw std::invalid_argument("shortestPath: " + cellText(world.inside(start) ? goal : start) + " is off the " +
                                std::to_string(world.width()) + " x " + std::to_string(world.height()) + " grid");
  const size_t n = static_cast<size_t>(world.width()) * static_cast<size_t>(world.height());
  std::vector<int64_t> cost(n, -1);
  std::vector<int32_t> parent(n, -1);
  std::vector<bool> closed(n, false);
  // (f, g, cell index): the smallest f first, then the smallest g... and the smallest index.
  using Entry = std::tuple<int64_t, int64_t, size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  const size_t from = world.cellIndex(start);
  const size_t to = world.cellIndex(goal);
  cost[from] = 0;
  open.emplace(octile(world, start, goal), 0, from);
  const auto cellAt = [&world](size_t i)
  {
    const int w = world.width();
    return Cell{static_cast<int>(i % static_cast<size_t>(w)), static_cast<int>(i / static_cast<size_t>(w))};
  };
  const auto passable = [&](std::optional<Cell> c) { return c && (!world.blocksMovement(*c) || *c == goal); };
  while (!open.empty())
  {
    const auto [f, g, i] = open.top();
    open.pop();
    if (closed[i])
      continue;
    closed[i] = true;
    if (i == to)
      break;
    const Cell c = cellAt(i);
    for (const auto& m : kMoves)
    {
      const auto next = world.wrap(Cell{c.x + m[0], c.y + m[1]});
      if (!passable(next))
        continue;
      const bool diagonal = m[0] != 0 && m[1] != 0;
      if (diagonal)
      {
        // Both side cells free: a diagonal move does not cut an obstacle's corner.
        const auto side_a = world.wrap(Cell{c.x + m[0], c.y});
        const auto side_b = world.wrap(Cell{c.x, c.y + m[1]});
        if (!side_a || !side_b || world.blocksMovement(*side_a) || world.blocksMovement(*side_b))
          continue;
      }
      const size_t j = world.cellIndex(*next);
      const int64_t through = g + (diagonal ? kDiagonalCost : kStraightCost);
      if (closed[j] || (cost[j] >= 0 && cost[j] <= through))
        continue;
      cost[j] = through;
      parent[j] = static_cast<int32_t>(i);
      open.emplace(through + octile(world, *next, goal), through, j);
    }
  }
  GridPath path;
  if (!closed[to])
    return path;
  path.cost = cost[to];
  for (int64_t i = static_cast<int64_t>(to); i >= 0; i = parent[static_cast<size_t>(i)])
  {
    path.cells.push_back(cellAt(static_cast<size_t>(i)));
    if (static_cast<size_t>(i) == from)
      break;
  }
  std::reverse(path.cells.begin(), path.cells.end());
  return path;
}

}  // namespace lab
}  // namespace lm_nav
