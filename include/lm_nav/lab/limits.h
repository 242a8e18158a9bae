// The documented limits of world files, generated worlds and batches (doc/tools.md, "Limits and exit
// statuses"): inputs beyond them are refused, naming the limit, before anything is allocated.
#ifndef LM_NAV_LAB_LIMITS_H
#define LM_NAV_LAB_LIMITS_H

#include <cstdint>

namespace lm_nav
{
namespace lab
{
/// Each side of a world, in cells.
constexpr int64_t kMaxWorldSide = 100000;
/// width x height: the grid, its coverage map and its picture (6 pixels a cell) stay in memory.
constexpr int64_t kMaxWorldCells = 1000000;
/// Obstacle blocks and landmarks in a world file.
constexpr int64_t kMaxObstacleBlocks = 100000;
constexpr int64_t kMaxLandmarks = 100000;
/// The cells of all obstacle blocks of a world file, summed (overlaps counted each time).
constexpr int64_t kMaxBlockCells = 4000000;
/// A world file's bytes, read only when within (a world at every other limit, with short colour
/// names, takes about 6 MB), and its YAML nodes: 16 a landmark, 5 a block, and the rest. Within
/// them a tool reading a world takes at most about 1.2 GB (yaml-cpp's nodes, ~500 bytes each).
constexpr int64_t kMaxWorldFileBytes = 16 * 1024 * 1024;
constexpr int64_t kMaxWorldNodes = kMaxLandmarks * 16 + kMaxObstacleBlocks * 5 + 1000;
/// Generated obstacle blocks: the largest side.
constexpr int64_t kMaxBlockSide = 1000;
/// Sensor range, in cells (coverage checks grow with its square).
constexpr double kMaxViewRange = 1000.0;
/// Trials per kind (lm_experiment, lm_wire_survey) and worker threads.
constexpr int64_t kMaxTrials = 100000;
constexpr int64_t kMaxJobs = 256;

}  // namespace lab
}  // namespace lm_nav

#endif  // LM_NAV_LAB_LIMITS_H
