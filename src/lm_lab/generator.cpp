#include "lm_nav/lab/generator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "lm_nav/core/param_table.h"
#include "lm_nav/core/sensors.h"
#include "lm_nav/lab/coverage.h"
#include "lm_nav/lab/limits.h"

namespace lm_nav
{
namespace lab
{
using namespace core;

namespace
{
constexpr int kMoveRounds = 12;

double distanceBetween(const World& w, Cell a, Cell b)
{
  double dx, dy;
  w.displacement(a.x + 0.5, a.y + 0.5, b.x + 0.5, b.y + 0.5, dx, dy);
  return std::hypot(dx, dy);
}

/// Where distanceBetween(a, b) lies against [lo, hi], from the squared distance with a margin for
/// rounding: Outside and Inside are certain, Near needs the exact hypot.
enum class Band
{
  Outside,
  Near,
  Inside
};
/// The squared distance between the centres of two cells inside the grid, in whole cells.
int64_t squaredCells(const World& w, Cell a, Cell b, bool torus)
{
  const int64_t dx = seamOffset(b.x - a.x, w.width(), torus), dy = seamOffset(b.y - a.y, w.height(), torus);
  return dx * dx + dy * dy;
}

/// bandOf()'s bounds on the squared distance for [lo, hi], computed once for many cells.
struct BandLimits
{
  static constexpr double kMargin = 1e-9;
  BandLimits(double lo, double hi)
    : outside_above(hi * hi * (1.0 + kMargin) + kMargin),
      outside_below(lo * lo * (1.0 - kMargin) - kMargin),
      inside_below(hi * hi * (1.0 - kMargin) - kMargin),
      inside_above(lo * lo * (1.0 + kMargin) + kMargin)
  {
  }
  Band of(int64_t squared) const
  {
    const double d2 = static_cast<double>(squared);
    if (d2 > outside_above || d2 < outside_below)
      return Band::Outside;
    if (d2 < inside_below && d2 > inside_above)
      return Band::Inside;
    return Band::Near;
  }
  double outside_above, outside_below, inside_below, inside_above;
};

Band bandOf(const World& w, Cell a, Cell b, double lo, double hi)
{
  return BandLimits(lo, hi).of(squaredCells(w, a, b, w.topology() == Topology::Torus));
}

/// Whether a cell whose distance lies in `band` lies in [lo, hi], exactly as hypot decides it.
bool inBand(Band band, const World& w, Cell a, Cell b, double lo, double hi)
{
  if (band != Band::Near)
    return band == Band::Inside;
  const double d = distanceBetween(w, a, b);
  return d >= lo && d <= hi;
}

std::vector<Cell> latticeCells(const GeneratorParams& p)
{
  std::vector<Cell> cells;
  for (int y = p.spacing / 2; y < p.height; y += p.spacing)
  {
    for (int x = p.spacing / 2; x < p.width; x += p.spacing)
      cells.push_back(Cell{x, y});
  }
  return cells;
}

/// Whether block `b` covers cell `c` (wrapped on a torus, clipped on a bounded grid), by arithmetic:
/// this runs for every block on every shadowing line.
bool blockContains(const World& w, const ObstacleBlock& b, Cell c)
{
  int dx = c.x - b.x;
  int dy = c.y - b.y;
  if (w.topology() == Topology::Torus)
  {
    dx = floorMod(dx, w.width());
    dy = floorMod(dy, w.height());
  }
  return dx >= 0 && dy >= 0 && dx < b.w && dy < b.h;
}

/// The blocks one repair round moves (or drops), a flag by block index. Cells whose owners are
/// chosen already are stamped with the round: the many shadowing lines of a round that cross one
/// block look its owners up once, among the blocks over that cell's row.
class BlockChoice
{
public:
  /// Starts a round over the world's blocks; the buffers keep their memory from round to round.
  void start(const World& w)
  {
    chosen_.assign(w.obstacleBlocks().size(), 0);
    any_ = false;
    rows_built_ = false;
    if (stamp_.size() != w.cellCount())
      stamp_.assign(w.cellCount(), 0);
    if (++round_ == 0)
    {
      std::fill(stamp_.begin(), stamp_.end(), 0);
      round_ = 1;
    }
  }
  /// Chooses every block that holds cell `c`.
  void chooseOwners(const World& w, Cell c)
  {
    uint32_t& stamp = stamp_[w.cellIndex(c)];
    if (stamp == round_)
      return;
    stamp = round_;
    if (!rows_built_)
      buildRows(w);
    const std::vector<ObstacleBlock>& blocks = w.obstacleBlocks();
    auto consider = [&](size_t i)
    {
      if (blockContains(w, blocks[i], c))
      {
        chosen_[i] = 1;
        any_ = true;
      }
    };
    if (row_first_.empty())
    {
      for (size_t i = 0; i < blocks.size(); ++i)
        consider(i);
      return;
    }
    for (size_t k = row_first_[static_cast<size_t>(c.y)]; k < row_first_[static_cast<size_t>(c.y) + 1]; ++k)
      consider(row_blocks_[k]);
  }
  bool any() const
  {
    return any_;
  }
  const std::vector<uint8_t>& chosen() const
  {
    return chosen_;
  }

private:
  /// Calls fn(row) for each grid row block `b` covers, once each.
  template <typename Fn>
  static void forEachBlockRow(const World& w, const ObstacleBlock& b, Fn fn)
  {
    for (int j = 0; j < std::min(b.h, w.height()); ++j)
    {
      if (auto c = w.wrap(Cell{0, b.y + j}))
        fn(static_cast<size_t>(c->y));
    }
  }
  /// The blocks over each row (counted, then filled); none when that is more than a few entries
  /// a cell (tall blocks), then every block is looked at.
  void buildRows(const World& w)
  {
    rows_built_ = true;
    const std::vector<ObstacleBlock>& blocks = w.obstacleBlocks();
    size_t entries = 0;
    for (const ObstacleBlock& b : blocks)
      entries += static_cast<size_t>(std::max(0, std::min(b.h, w.height())));
    row_first_.clear();
    if (entries > 4 * w.cellCount())
      return;
    row_first_.assign(static_cast<size_t>(w.height()) + 1, 0);
    for (const ObstacleBlock& b : blocks)
      forEachBlockRow(w, b, [&](size_t y) { ++row_first_[y + 1]; });
    for (size_t y = 1; y < row_first_.size(); ++y)
      row_first_[y] += row_first_[y - 1];
    row_blocks_.resize(row_first_.back());
    next_.assign(row_first_.begin(), row_first_.end() - 1);
    for (size_t i = 0; i < blocks.size(); ++i)
      forEachBlockRow(w, blocks[i], [&](size_t y) { row_blocks_[next_[y]++] = static_cast<uint32_t>(i); });
  }

  std::vector<uint8_t> chosen_;  ///< by block index
  bool any_ = false;
  std::vector<uint32_t> stamp_;  ///< by cell index: the round its owners were chosen in
  uint32_t round_ = 0;
  bool rows_built_ = false;
  std::vector<size_t> row_first_;     ///< by row: where its blocks start in row_blocks_
  std::vector<uint32_t> row_blocks_;  ///< block indices, row by row
  std::vector<size_t> next_;          ///< buildRows()' fill position, by row
};

/// Chooses the blocks crossed by the line of sight between two cell centres; false when none is.
bool chooseBlocksOnSegment(const World& w, const CoverageGrid& grid, BlockChoice& choice, Cell a, Cell b)
{
  bool hit = false;
  grid.forEachBlockingCellBetween(w, a, b,
                                  [&](Cell c)
                                  {
                                    if (!w.isObstacle(c))
                                      return;
                                    hit = true;
                                    choice.chooseOwners(w, c);
                                  });
  return hit;
}

/// Chooses the blocks that hold one of the 8 neighbours of `c`; false when none does.
bool chooseBlocksNear(const World& w, BlockChoice& choice, Cell c)
{
  bool hit = false;
  for (int dy = -1; dy <= 1; ++dy)
  {
    for (int dx = -1; dx <= 1; ++dx)
    {
      auto n = w.wrap(Cell{c.x + dx, c.y + dy});
      if (n && w.isObstacle(*n))
      {
        hit = true;
        choice.chooseOwners(w, *n);
      }
    }
  }
  return hit;
}

/// Drops the blocks flagged in `drop` (by block index).
void dropBlocks(World& w, const std::vector<uint8_t>& drop)
{
  std::vector<ObstacleBlock> kept;
  const std::vector<ObstacleBlock>& blocks = w.obstacleBlocks();
  for (size_t i = 0; i < blocks.size(); ++i)
  {
    if (!drop[i])
      kept.push_back(blocks[i]);
  }
  w.setObstacleBlocks(kept);
}

bool nearHome(const World& w, const ObstacleBlock& b, int clearance)
{
  const Cell home = w.home().cell;
  bool near = false;
  w.forEachBlockCell(b,
                     [&](Cell c)
                     {
                       double dx, dy;
                       w.displacement(home.x, home.y, c.x, c.y, dx, dy);
                       near = near || (std::fabs(dx) <= clearance && std::fabs(dy) <= clearance);
                     });
  return near;
}

/// Moves the given blocks to random places clear of landmarks, the target and home; a block that
/// finds no place is dropped.
void relocateBlocks(World& w, const std::vector<uint8_t>& which, const GeneratorParams& p, Rng& rng)
{
  std::vector<ObstacleBlock> blocks = w.obstacleBlocks();
  std::vector<ObstacleBlock> kept;
  for (size_t i = 0; i < blocks.size(); ++i)
  {
    if (!which[i])
    {
      kept.push_back(blocks[i]);
      continue;
    }
    for (int t = 0; t < 50; ++t)
    {
      ObstacleBlock b = blocks[i];
      b.x = rng.uniformInt(0, p.width - 1);
      b.y = rng.uniformInt(0, p.height - 1);
      bool clear = !nearHome(w, b, p.home_clearance);
      w.forEachBlockCell(
          b, [&](Cell c) { clear = clear && w.landmarkAt(c) < 0 && !(w.target() && w.target()->cell == c); });
      if (clear)
      {
        kept.push_back(b);
        break;
      }
    }
  }
  w.setObstacleBlocks(kept);
}

void placeObstacles(World& w, const GeneratorParams& p, Rng& rng)
{
  const double goal = p.obstacle_density * p.width * p.height;
  std::vector<uint8_t> mask(w.cellCount(), 0);
  std::vector<ObstacleBlock> blocks;
  int cells = 0;
  // A bounded number of tries: high densities near the home clearance may never reach the goal.
  for (int attempt = 0; cells < goal && attempt < 100000; ++attempt)
  {
    ObstacleBlock b;
    b.w = rng.uniformInt(p.block_min, p.block_max);
    b.h = rng.uniformInt(p.block_min, p.block_max);
    b.x = rng.uniformInt(0, p.width - 1);
    b.y = rng.uniformInt(0, p.height - 1);
    if (nearHome(w, b, p.home_clearance))
      continue;
    blocks.push_back(b);
    w.forEachBlockCell(b,
                       [&](Cell c)
                       {
                         uint8_t& m = mask[w.cellIndex(c)];
                         cells += m == 0;
                         m = 1;
                       });
  }
  w.setObstacleBlocks(blocks);
}

void addLandmarkAt(World& w, Cell c)
{
  const int i = static_cast<int>(w.landmarks().size());
  w.addLandmark(Landmark{c, landmarkColourName(i), landmarkDisplayColour(i)});
}

bool canHoldLandmark(const World& w, Cell c)
{
  return w.isFree(c) && c != w.home().cell;
}

/// Home: given, or a random cell that is not a lattice point (that landmark would be missing).
void placeHome(World& w, const GeneratorParams& p, const std::vector<Cell>& lattice, Rng& rng)
{
  Home home;
  if (p.home)
  {
    home.cell = *p.home;
  }
  else
  {
    do
    {
      home.cell = Cell{rng.uniformInt(0, p.width - 1), rng.uniformInt(0, p.height - 1)};
    } while (p.layout == LandmarkLayout::Regular &&
             std::find(lattice.begin(), lattice.end(), home.cell) != lattice.end());
  }
  home.heading_deg = p.home_heading_deg;
  w.setHome(home);
}

/// The lattice stays regular: blocks on a lattice point give way, then every point but home gets
/// a landmark.
void placeLattice(World& w, const std::vector<Cell>& lattice)
{
  std::vector<uint8_t> drop(w.obstacleBlocks().size(), 0);
  for (Cell c : lattice)
  {
    for (size_t i = 0; i < w.obstacleBlocks().size(); ++i)
    {
      if (blockContains(w, w.obstacleBlocks()[i], c))
        drop[i] = 1;
    }
  }
  dropBlocks(w, drop);
  for (Cell c : lattice)
  {
    if (c != w.home().cell)
      addLandmarkAt(w, c);
  }
}

/// Random free cells: irregular_count of them, or as many as the lattice would have.
void placeIrregular(World& w, const GeneratorParams& p, size_t lattice_size, Rng& rng)
{
  const int count = p.irregular_count > 0 ? p.irregular_count : static_cast<int>(lattice_size);
  for (int placed = 0, tries = 0; placed < count && tries < 100 * count + 1000; ++tries)
  {
    const Cell c{rng.uniformInt(0, p.width - 1), rng.uniformInt(0, p.height - 1)};
    if (!canHoldLandmark(w, c))
      continue;
    addLandmarkAt(w, c);
    ++placed;
  }
}

std::invalid_argument noLandmarkInRange(const GeneratorParams& p, Cell u)
{
  const std::string what = "impossible coverage: cell (" + std::to_string(u.x) + ", " + std::to_string(u.y) +
                           ") has no landmark within view_range";
  if (p.layout == LandmarkLayout::Irregular)
    return std::invalid_argument(paramError("max_extra_landmarks", p.max_extra_landmarks, what));
  return std::invalid_argument(paramError("spacing", p.spacing, what));
}

/// The landmarks by square buckets as wide as the view range: a landmark within view_range of a
/// cell lies in the cell's bucket or one of its 8 neighbours. Every landmark is a candidate when
/// buckets would not tile the grid so (fewer than 3 a side, or a torus not a whole number of them).
class LandmarkBuckets
{
public:
  void reset(const World& w, double range)
  {
    side_ = std::max(1, static_cast<int>(std::ceil(range)));
    across_ = (w.width() + side_ - 1) / side_;
    down_ = (w.height() + side_ - 1) / side_;
    torus_ = w.topology() == Topology::Torus;
    on_ = across_ >= 3 && down_ >= 3 && (!torus_ || (w.width() % side_ == 0 && w.height() % side_ == 0));
    counted_ = std::numeric_limits<size_t>::max();
  }
  /// Calls fn(index) for every landmark that may lie within range of `u`, each once.
  template <typename Fn>
  void forEachCandidate(const World& w, Cell u, Fn fn)
  {
    if (!on_)
    {
      for (size_t i = 0; i < w.landmarks().size(); ++i)
        fn(i);
      return;
    }
    if (counted_ != w.landmarks().size())
      build(w);
    const int bx = u.x / side_, by = u.y / side_;
    for (int dy = -1; dy <= 1; ++dy)
    {
      int y = by + dy;
      if (torus_)
        y = (y + down_) % down_;
      else if (y < 0 || y >= down_)
        continue;
      for (int dx = -1; dx <= 1; ++dx)
      {
        int x = bx + dx;
        if (torus_)
          x = (x + across_) % across_;
        else if (x < 0 || x >= across_)
          continue;
        const size_t b = static_cast<size_t>(y) * across_ + x;
        for (size_t k = first_[b]; k < first_[b + 1]; ++k)
          fn(items_[k]);
      }
    }
  }

private:
  size_t bucketOf(Cell c) const
  {
    return static_cast<size_t>(c.y / side_) * across_ + static_cast<size_t>(c.x / side_);
  }
  void build(const World& w)
  {
    const std::vector<Landmark>& landmarks = w.landmarks();
    first_.assign(static_cast<size_t>(across_) * down_ + 1, 0);
    for (const Landmark& lm : landmarks)
      ++first_[bucketOf(lm.cell) + 1];
    for (size_t b = 1; b < first_.size(); ++b)
      first_[b] += first_[b - 1];
    items_.resize(landmarks.size());
    next_.assign(first_.begin(), first_.end() - 1);
    for (size_t i = 0; i < landmarks.size(); ++i)
      items_[next_[bucketOf(landmarks[i].cell)]++] = i;
    counted_ = landmarks.size();
  }

  int side_ = 1;
  int across_ = 0;
  int down_ = 0;
  bool torus_ = false;
  bool on_ = false;
  size_t counted_ = 0;         ///< landmarks in the buckets
  std::vector<size_t> first_;  ///< by bucket: where its landmarks start in items_
  std::vector<size_t> items_;  ///< landmark indices, bucket by bucket
  std::vector<size_t> next_;   ///< build()'s fill position, by bucket
};

/// One round of coverage repair, shared by its steps.
struct Repair
{
  World& w;
  const GeneratorParams& p;
  Rng& rng;
  CoverageGrid& grid;
  int& extra;                     ///< landmarks added for coverage so far
  std::vector<uint8_t>& handled;  ///< cells already seen by a landmark added this round
  BlockChoice& drop;              ///< blocks in the way
  std::vector<size_t>& nearest_;  ///< nearestLandmark()'s scratch
  LandmarkBuckets& buckets;

  /// Irregular: a new landmark in sight of `u`, if one fits nearby.
  bool addLandmarkNear(Cell u)
  {
    const int r = std::max(1, static_cast<int>(p.view_range / 2));
    for (int t = 0; t < 60; ++t)
    {
      auto c = w.wrap(Cell{u.x + rng.uniformInt(-r, r), u.y + rng.uniformInt(-r, r)});
      if (!c || *c == u || !canHoldLandmark(w, *c) || distanceBetween(w, u, *c) > p.view_range)
        continue;
      if (!grid.visible(w, u, *c))
        continue;
      add(*c);
      return true;
    }
    return false;
  }

  /// Irregular, when the random tries above missed and no block is near: a landmark on one of
  /// every cell in sight of `u`, drawn uniformly. Near an edge or a corner most tries fall off the
  /// grid, so they can all miss although such cells exist.
  bool addLandmarkInSight(Cell u)
  {
    const int reach = static_cast<int>(std::ceil(p.view_range));
    std::vector<Cell> fits;
    std::vector<uint8_t> listed(w.cellCount(), 0);  // a small torus wraps the square onto itself
    for (int dy = -reach; dy <= reach; ++dy)
    {
      for (int dx = -reach; dx <= reach; ++dx)
      {
        auto c = w.wrap(Cell{u.x + dx, u.y + dy});
        if (c && *c != u && canHoldLandmark(w, *c) && distanceBetween(w, u, *c) <= p.view_range &&
            !listed[w.cellIndex(*c)] && grid.visible(w, u, *c))
        {
          listed[w.cellIndex(*c)] = 1;
          fits.push_back(*c);
        }
      }
    }
    if (fits.empty())
      return false;
    add(fits[static_cast<size_t>(rng.uniformInt(0, static_cast<int>(fits.size()) - 1))]);
    return true;
  }

  void add(Cell c)
  {
    addLandmarkAt(w, c);
    grid.landmarkAdded(w);
    ++extra;
    grid.markSeenBy(w, w.landmarks().size() - 1, handled);
  }

  /// The landmark nearest to `u` within view_range (the last of equals), or null. Squared
  /// distances in whole cells come first: a landmark farther off in them than the nearest is
  /// farther off by far more than rounding, so only the nearest ones are measured exactly.
  const Landmark* nearestLandmark(Cell u)
  {
    const bool torus = w.topology() == Topology::Torus;
    const std::vector<Landmark>& landmarks = w.landmarks();
    int64_t nearest = std::numeric_limits<int64_t>::max();
    buckets.forEachCandidate(w, u,
                             [&](size_t i)
                             {
                               const Cell c = landmarks[i].cell;
                               const int64_t dx = torus ? seamOffset(c.x - u.x, w.width(), true) : c.x - u.x;
                               const int64_t dy = torus ? seamOffset(c.y - u.y, w.height(), true) : c.y - u.y;
                               const int64_t d2 = dx * dx + dy * dy;
                               if (d2 > nearest)
                                 return;
                               if (d2 < nearest)
                                 nearest_.clear();
                               nearest = d2;
                               nearest_.push_back(i);
                             });
    // The last of equals, as walking the landmarks in order finds it.
    std::sort(nearest_.begin(), nearest_.end());
    const Landmark* best = nullptr;
    double best_d = p.view_range;
    for (size_t i : nearest_)
    {
      const Landmark& lm = landmarks[i];
      if (bandOf(w, u, lm.cell, 0.0, best_d) == Band::Outside)
        continue;
      const double d = distanceBetween(w, u, lm.cell);
      if (d <= best_d)
      {
        best_d = d;
        best = &lm;
      }
    }
    nearest_.clear();
    return best;
  }

  /// Finds the blocks to move so that `u` sees its nearest landmark in range.
  void blocksInTheWay(Cell u)
  {
    const Landmark* best = nearestLandmark(u);
    if (!best && p.layout == LandmarkLayout::Irregular && extra < p.max_extra_landmarks)
    {
      // A pocket walled in by obstacles: no landmark can be placed in sight of it, so the blocks
      // around it give way.
      if (chooseBlocksNear(w, drop, u))
        return;
      if (addLandmarkInSight(u))
        return;
    }
    if (!best)
      throw noLandmarkInRange(p, u);
    if (chooseBlocksOnSegment(w, grid, drop, u, best->cell))
      return;
    // Shadowed by another landmark only: nothing to drop; an irregular world adds one (above, or
    // here when every random try missed), a lattice cannot change.
    if (p.layout == LandmarkLayout::Irregular && extra < p.max_extra_landmarks && addLandmarkInSight(u))
      return;
    throw std::invalid_argument(paramError("spacing", p.spacing,
                                           "impossible coverage: cell (" + std::to_string(u.x) + ", " +
                                               std::to_string(u.y) + ") is shadowed by landmarks"));
  }

  void fix(Cell u)
  {
    if (handled[w.cellIndex(u)])
      return;
    if (p.layout == LandmarkLayout::Irregular && extra < p.max_extra_landmarks && addLandmarkNear(u))
      return;
    blocksInTheWay(u);
  }
};

/// The free cells reachable from home (home excepted) within the target's distance band, row by
/// row; throws std::runtime_error when there is none.
std::vector<Cell> bandCandidates(const World& w, const GeneratorParams& p)
{
  const std::vector<uint8_t> reach = w.reachableFrom(w.home().cell);
  const Cell home = w.home().cell;
  const bool torus = w.topology() == Topology::Torus;
  const double lo = p.target_min_distance, hi = p.target_max_distance;
  const BandLimits band(lo, hi);
  std::vector<Cell> candidates;
  for (int y = 0; y < p.height; ++y)
  {
    // A row farther off than the largest distance holds no candidate (bandOf()'s margin kept).
    const int64_t dy = seamOffset(y - home.y, p.height, torus);
    if (static_cast<double>(dy * dy) > band.outside_above)
      continue;
    int x_begin = 0, x_end = p.width;
    if (!torus)
    {
      // Nor does a cell farther off in its row (the same test solved for x, with half a cell
      // squared to spare against rounding: the cells kept are still tested one by one).
      const double room = band.outside_above - static_cast<double>(dy * dy) + 0.5;
      int64_t dx = static_cast<int64_t>(std::sqrt(room));
      while (static_cast<double>((dx + 1) * (dx + 1)) <= room)
        ++dx;
      while (dx > 0 && static_cast<double>(dx * dx) > room)
        --dx;
      x_begin = static_cast<int>(std::max<int64_t>(0, home.x - dx));
      x_end = static_cast<int>(std::min<int64_t>(p.width, home.x + dx + 1));
    }
    for (int x = x_begin; x < x_end; ++x)
    {
      const Cell c{x, y};
      if (!reach[w.cellIndex(c)] || c == home)
        continue;
      const int64_t dx = seamOffset(x - home.x, p.width, torus);
      if (inBand(band.of(dx * dx + dy * dy), w, home, c, lo, hi))
        candidates.push_back(c);
    }
  }
  if (candidates.empty())
    throw std::runtime_error(
        "no free cell reachable from home lies between target_min_distance = " + std::to_string(p.target_min_distance) +
        " and target_max_distance = " + std::to_string(p.target_max_distance));
  return candidates;
}

/// `p.sources` food sources of `p.source_amount` units on distinct band cells, none next to
/// another (two side by side would wall off more than either).
void placeSources(World& w, const GeneratorParams& p, std::vector<Cell> candidates, Rng& rng)
{
  int placed = 0;
  while (placed < p.sources && !candidates.empty())
  {
    const size_t k = static_cast<size_t>(rng.uniformInt(0, candidates.size() - 1));
    const Cell c = candidates[k];
    candidates[k] = candidates.back();
    candidates.pop_back();
    bool apart = true;
    for (const FoodSource& f : w.sources())
    {
      const int dx = std::abs(seamOffset(c.x - f.cell.x, w.width(), w.topology() == Topology::Torus));
      const int dy = std::abs(seamOffset(c.y - f.cell.y, w.height(), w.topology() == Topology::Torus));
      apart = apart && std::max(dx, dy) > 1;
    }
    if (!apart)
      continue;
    w.addSource(FoodSource{p.target_colour, c, p.source_amount});
    ++placed;
  }
  if (placed < p.sources)
    throw std::runtime_error(
        "only " + std::to_string(placed) + " of sources = " + std::to_string(p.sources) +
        " food sources fit, apart, between target_min_distance = " + std::to_string(p.target_min_distance) +
        " and target_max_distance = " + std::to_string(p.target_max_distance));
}

/// The target (or the food sources) goes last, on free cells reachable from home, so home and the
/// goal stay connected. The sources are drawn after everything else: a world without them is the
/// same world it always was.
void placeTarget(World& w, const GeneratorParams& p, Rng& rng)
{
  std::vector<Cell> candidates = bandCandidates(w, p);
  if (p.sources > 0)
    placeSources(w, p, std::move(candidates), rng);
  else
    w.setTarget(Target{p.target_colour, candidates[static_cast<size_t>(rng.uniformInt(0, candidates.size() - 1))]});
}
}  // namespace

/// What generateWorld() keeps from one world to the next.
struct WorldGenerator::Scratch
{
  CoverageGrid grid;
  BlockChoice drop;
  std::vector<size_t> nearest;
  LandmarkBuckets buckets;
  std::vector<uint8_t> handled;  ///< kept for every round: freeing and taking back this much memory each round costs
                                 ///< more than the round's work
};

WorldGenerator::WorldGenerator() : scratch_(std::make_unique<Scratch>())
{
}

WorldGenerator::~WorldGenerator() = default;
WorldGenerator::WorldGenerator(WorldGenerator&&) noexcept = default;
WorldGenerator& WorldGenerator::operator=(WorldGenerator&&) noexcept = default;

/// Repairs until every free cell sees a landmark. Adding a landmark can shadow cells that were
/// covered, so coverage is taken in again after every round.
void WorldGenerator::repairCoverage(World& w, const GeneratorParams& p, Rng& rng)
{
  Scratch& s = *scratch_;
  s.grid.reset(w, p.view_range, p.occlusion);
  s.buckets.reset(w, p.view_range);
  int extra = 0;
  for (int round = 0;; ++round)
  {
    const std::vector<Cell> uncovered = s.grid.uncovered(w);
    if (uncovered.empty())
      break;
    if (round > 200)
      throw std::invalid_argument(
          paramError("view_range", p.view_range,
                     "impossible coverage: " + std::to_string(uncovered.size()) + " cells still see no landmark"));
    // Only irregular worlds add landmarks, and mark what they see.
    if (round == 0 || p.layout == LandmarkLayout::Irregular)
      s.handled.assign(w.cellCount(), 0);
    s.drop.start(w);
    Repair repair{w, p, rng, s.grid, extra, s.handled, s.drop, s.nearest, s.buckets};
    for (Cell u : uncovered)
      repair.fix(u);
    // Moving the shadowing blocks keeps the obstacle density; after a few rounds that did not
    // settle, dropping them guarantees an end.
    if (s.drop.any() && round < kMoveRounds)
      relocateBlocks(w, s.drop.chosen(), p, rng);
    else if (s.drop.any())
      dropBlocks(w, s.drop.chosen());
    s.grid.refresh(w);
  }
}

World WorldGenerator::generate(const GeneratorParams& p, Rng& rng)
{
  p.validate();
  World w(p.width, p.height, p.topology);
  const std::vector<Cell> lattice = latticeCells(p);
  placeHome(w, p, lattice, rng);
  if (p.obstacles && p.obstacle_density > 0.0)
    placeObstacles(w, p, rng);
  if (p.layout == LandmarkLayout::Regular)
    placeLattice(w, lattice);
  else
    placeIrregular(w, p, lattice.size(), rng);
  repairCoverage(w, p, rng);
  placeTarget(w, p, rng);
  return w;
}

const char* toString(LandmarkLayout l)
{
  return l == LandmarkLayout::Regular ? "regular" : "irregular";
}

std::optional<LandmarkLayout> parseLandmarkLayout(const std::string& s)
{
  if (s == "regular")
    return LandmarkLayout::Regular;
  if (s == "irregular")
    return LandmarkLayout::Irregular;
  return std::nullopt;
}

std::string landmarkColourName(int index)
{
  char buf[16];
  std::snprintf(buf, sizeof(buf), "lm_%02d", index);
  return buf;
}

Rgb landmarkDisplayColour(int index)
{
  // Golden-ratio hue steps keep neighbouring indices apart; full saturation, bright value.
  const double h = std::fmod(index * 0.618033988749895, 1.0) * 6.0;
  const double f = h - std::floor(h);
  const double v = 230.0;
  const double s = 0.85;
  const double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  double r, g, b;
  switch (static_cast<int>(h))
  {
    case 0:
      r = v, g = t, b = p;
      break;
    case 1:
      r = q, g = v, b = p;
      break;
    case 2:
      r = p, g = v, b = t;
      break;
    case 3:
      r = p, g = q, b = v;
      break;
    case 4:
      r = t, g = p, b = v;
      break;
    default:
      r = v, g = p, b = q;
      break;
  }
  return Rgb{static_cast<uint8_t>(r), static_cast<uint8_t>(g), static_cast<uint8_t>(b)};
}

namespace
{
using GeneratorTable = ParamTable<GeneratorParams>;

/// "x:y", each an integer.
void setHome(GeneratorParams& p, const ParamValue& value)
{
  const std::string& v = paramText("home", value);
  const size_t colon = v.find(':');
  if (colon == std::string::npos)
    throw std::invalid_argument(paramTextError("home", v, "expected x:y"));
  p.home = Cell{parseIntParam("home", v.substr(0, colon)), parseIntParam("home", v.substr(colon + 1))};
}

GeneratorTable buildGeneratorTable()
{
  GeneratorTable t("generator");
  t.addInt(
      "width", [](auto& p) -> auto& { return p.width; });
  t.addInt(
      "height", [](auto& p) -> auto& { return p.height; });
  t.addChoice(
      "topology", std::vector<Topology>{Topology::Bounded, Topology::Torus},
      [](auto& p) -> auto& { return p.topology; });
  t.addChoice(
      "landmarks", std::vector<LandmarkLayout>{LandmarkLayout::Regular, LandmarkLayout::Irregular},
      [](auto& p) -> auto& { return p.layout; });
  t.addInt(
      "spacing", [](auto& p) -> auto& { return p.spacing; });
  t.addInt(
      "irregular_count", [](auto& p) -> auto& { return p.irregular_count; });
  t.addInt(
      "max_extra_landmarks", [](auto& p) -> auto& { return p.max_extra_landmarks; });
  t.addYesNo(
      "obstacles", [](auto& p) -> auto& { return p.obstacles; });
  t.addDouble(
      "obstacle_density", [](auto& p) -> auto& { return p.obstacle_density; });
  t.addInt(
      "block_min", [](auto& p) -> auto& { return p.block_min; });
  t.addInt(
      "block_max", [](auto& p) -> auto& { return p.block_max; });
  t.addDouble(
      "view_range", [](auto& p) -> auto& { return p.view_range; });
  t.addYesNo(
      "occlusion", [](auto& p) -> auto& { return p.occlusion; });
  t.addDouble(
      "target_min_distance", [](auto& p) -> auto& { return p.target_min_distance; });
  t.addDouble(
      "target_max_distance", [](auto& p) -> auto& { return p.target_max_distance; });
  t.addInt(
      "sources", [](auto& p) -> auto& { return p.sources; });
  t.addInt(
      "source_amount", [](auto& p) -> auto& { return p.source_amount; });
  t.addDouble(
      "home_heading", [](auto& p) -> auto& { return p.home_heading_deg; });
  t.add("home", {ParamType::Text, {}, setHome, [](const GeneratorParams& p) {
                   return p.home ? std::to_string(p.home->x) + ":" + std::to_string(p.home->y) : std::string();
                 }});
  return t;
}

const GeneratorTable& generatorTable()
{
  static const GeneratorTable t = buildGeneratorTable();
  return t;
}
}  // namespace

void setGeneratorParam(GeneratorParams& p, const std::string& key, const std::string& v)
{
  generatorTable().setText(p, key, v);
}

void applyGeneratorSpec(GeneratorParams& p, const std::string& spec)
{
  generatorTable().applySpec(p, spec);
}

void GeneratorParams::validate() const
{
  if (width < 1)
    throw std::invalid_argument(paramError("width", width, "must be >= 1"));
  if (height < 1)
    throw std::invalid_argument(paramError("height", height, "must be >= 1"));
  if (width > kMaxWorldSide)
    throw std::invalid_argument(
        paramError("width", width, "must be <= " + std::to_string(kMaxWorldSide) + " (the limit)"));
  if (height > kMaxWorldSide)
    throw std::invalid_argument(
        paramError("height", height, "must be <= " + std::to_string(kMaxWorldSide) + " (the limit)"));
  if (static_cast<int64_t>(width) * height > kMaxWorldCells)
    throw std::invalid_argument("parameters 'width' x 'height' = " + std::to_string(width) + " x " +
                                std::to_string(height) + ": more than the limit of " + std::to_string(kMaxWorldCells) +
                                " cells");
  if (!(view_range > 0.0))
    throw std::invalid_argument(paramError("view_range", view_range, "must be > 0"));
  if (view_range > kMaxViewRange)
    throw std::invalid_argument(paramError("view_range", view_range, "must be <= 1000 (the limit)"));
  if (spacing < 1)
    throw std::invalid_argument(paramError("spacing", spacing, "must be >= 1"));
  if (layout == LandmarkLayout::Regular && spacing < 2)
    throw std::invalid_argument(paramError("spacing", spacing, "must be >= 2 for a regular lattice"));
  if (layout == LandmarkLayout::Regular && spacing * std::sqrt(2.0) / 2.0 > view_range)
    throw std::invalid_argument(paramError("spacing", spacing,
                                           "impossible coverage: cells between lattice points are farther than "
                                           "view_range from every landmark (need spacing <= view_range * 1.41)"));
  if (irregular_count < 0)
    throw std::invalid_argument(paramError("irregular_count", irregular_count, "must be >= 0"));
  if (irregular_count > kMaxLandmarks || irregular_count > static_cast<int64_t>(width) * height)
    throw std::invalid_argument(
        paramError("irregular_count", irregular_count,
                   "must be <= the cells of the grid and <= " + std::to_string(kMaxLandmarks) + " (the limit)"));
  if (max_extra_landmarks < 0)
    throw std::invalid_argument(paramError("max_extra_landmarks", max_extra_landmarks, "must be >= 0"));
  if (max_extra_landmarks > kMaxLandmarks)
    throw std::invalid_argument(paramError("max_extra_landmarks", max_extra_landmarks,
                                           "must be <= " + std::to_string(kMaxLandmarks) + " (the limit)"));
  if (!(obstacle_density >= 0.0 && obstacle_density <= 1.0))
    throw std::invalid_argument(paramError("obstacle_density", obstacle_density, "must be in [0, 1]"));
  if (block_min < 1)
    throw std::invalid_argument(paramError("block_min", block_min, "must be >= 1"));
  if (block_max < block_min)
    throw std::invalid_argument(paramError("block_max", block_max, "must be >= block_min"));
  if (block_max > kMaxBlockSide)
    throw std::invalid_argument(
        paramError("block_max", block_max, "must be <= " + std::to_string(kMaxBlockSide) + " (the limit)"));
  if (!(target_min_distance >= 0.0))
    throw std::invalid_argument(paramError("target_min_distance", target_min_distance, "must be >= 0"));
  if (!(target_max_distance >= target_min_distance))
    throw std::invalid_argument(
        paramError("target_max_distance", target_max_distance, "must be >= target_min_distance"));
  if (home_clearance < 0)
    throw std::invalid_argument(paramError("home_clearance", home_clearance, "must be >= 0"));
  if (home && (home->x < 0 || home->y < 0 || home->x >= width || home->y >= height))
    throw std::invalid_argument(paramName("home") + " = (" + std::to_string(home->x) + ", " + std::to_string(home->y) +
                                "): off the grid");
  if (target_colour.empty())
    throw std::invalid_argument(paramName("target_colour") + " is empty");
  if (sources < 0 || sources > kMaxFoodSources)
    throw std::invalid_argument(
        paramError("sources", sources, "must be in 0.." + std::to_string(kMaxFoodSources) + " (the limit)"));
  if (source_amount < 1 || source_amount > kMaxFoodAmount)
    throw std::invalid_argument(
        paramError("source_amount", source_amount, "must be in 1.." + std::to_string(kMaxFoodAmount) + " (the limit)"));
}

void useSensors(GeneratorParams& params, const SensorParams& sensors)
{
  params.view_range = sensors.view_range;
  params.occlusion = sensors.occlusion;
}

std::vector<Cell> uncoveredCells(const World& w, double view_range, bool occlusion)
{
  CoverageGrid grid;
  grid.reset(w, view_range, occlusion);
  return grid.uncovered(w);
}

World generateWorld(const GeneratorParams& p, Rng& rng)
{
  return WorldGenerator().generate(p, rng);
}

}  // namespace lab
}  // namespace lm_nav
