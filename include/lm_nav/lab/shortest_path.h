// Shortest paths on the grid, from ground truth: the oracle baselines' planner (the physical limit
// a robot could reach knowing the map and its pose; no robot of the method may use it).
#ifndef LM_NAV_LAB_SHORTEST_PATH_H
#define LM_NAV_LAB_SHORTEST_PATH_H

#include <cstdint>
#include <vector>

#include "lm_nav/core/world.h"

namespace lm_nav
{
namespace lab
{
/// Path costs in millionths of a cell: a move to a side neighbour costs 1,000,000, a diagonal one
/// 1,414,214 (sqrt 2, rounded). Integers, so that every search agrees exactly on ties.
constexpr int64_t kStraightCost = 1000000;
constexpr int64_t kDiagonalCost = 1414214;

struct GridPath
{
  std::vector<core::Cell> cells;  ///< from the start to the goal, both included; empty: unreachable
  int64_t cost = 0;               ///< in millionths of a cell
};

/// A* over the 8-connected grid (wrapped on a torus): a move enters a cell that does not block
/// movement, and a diagonal move only when both side cells it passes are free too (no corner is
/// cut). The goal may itself block movement (the target does: a robot reaches it from beside it).
/// Ties are broken the same way in every run. Throws std::invalid_argument for a start or goal
/// off the grid.
GridPath shortestPath(const core::World& world, core::Cell start, core::Cell goal);

}  // namespace lab
}  // namespace lm_nav

#endif  // LM_NAV_LAB_SHORTEST_PATH_H
