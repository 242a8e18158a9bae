#include "lm_nav/lab/generator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <set>
#include <sstream>
#include <stdexcept>

#include "lm_nav/core/param_text.h"
#include "lm_nav/core/sensors.h"
#include "lm_nav/lab/limits.h"

namespace lm_nav
{
namespace core
{
namespace
{
constexpr int kMoveRounds = 12;

template <typename T>
std::string paramError(const std::string& name, T value, const std::string& rule)
{
  std::ostringstream os;
  os << "parameter '" << name << "' = " << value << ": " << rule;
  return os.str();
}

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
/// The offset from the centre of `a` to that of `b` (cells inside the grid) as displacement()
/// gives it, in whole numbers: across the seam of a torus once it is half a lap or more.
int seamOffset(int d, int n, bool torus)
{
  if (torus && !(2 * std::abs(d) < n))
    d -= d > 0 ? n : -n;
  return d;
}

Band bandOf(const World& w, Cell a, Cell b, double lo, double hi)
{
  const bool torus = w.topology() == Topology::Torus;
  const int dx = seamOffset(b.x - a.x, w.width(), torus), dy = seamOffset(b.y - a.y, w.height(), torus);
  const double d2 = static_cast<double>(static_cast<int64_t>(dx) * dx + static_cast<int64_t>(dy) * dy);
  constexpr double kMargin = 1e-9;
  if (d2 > hi * hi * (1.0 + kMargin) + kMargin || d2 < lo * lo * (1.0 - kMargin) - kMargin)
    return Band::Outside;
  if (d2 < hi * hi * (1.0 - kMargin) - kMargin && d2 > lo * lo * (1.0 + kMargin) + kMargin)
    return Band::Inside;
  return Band::Near;
}

/// distanceBetween(a, b) in [lo, hi], exactly as hypot decides it.
bool liesBetween(const World& w, Cell a, Cell b, double lo, double hi)
{
  switch (bandOf(w, a, b, lo, hi))
  {
    case Band::Outside:
      return false;
    case Band::Inside:
      return true;
    case Band::Near:
      break;
  }
  const double d = distanceBetween(w, a, b);
  return d >= lo && d <= hi;
}

/// Coverage by cell-centre lines of sight, as lineOfSight() decides them, without walking: between
/// two cell centres the crossed cells depend only on the offset, so they are tabulated once per
/// range (as small offsets read in a copy of the sight mask padded by the range: no wrapping or
/// clipping on the way). A landmark's coverage is its disk minus the shadow of every blocking cell
/// in it, each shadow tabulated too. Ranges too large for a table fall back to lineOfSight().
class CoverageGrid
{
public:
  CoverageGrid(const World& w, double range, bool occlusion)
    : range_(range), occlusion_(occlusion), reach_(static_cast<int>(std::ceil(range)))
  {
    if (!occlusion_ || reach_ > kMaxTabulatedReach)
      return;
    pad_ = reach_ + 1;
    stride_ = w.width() + 2 * pad_;
    const int side = 2 * reach_ + 1;
    tabulateLines(range, side);
    tabulateDisk(range, side);
    // Within half a lap on a torus (always on a bounded grid) the line from a disk cell to the
    // landmark is the plain offset back.
    inner_ = 2 * reach_ < w.width() && 2 * reach_ < w.height();
    refresh(w);
  }

  /// Takes in the world's obstacles and landmarks after they changed.
  void refresh(const World& w)
  {
    if (span_.empty())
      return;
    const int padded_height = w.height() + 2 * pad_;
    padded_.assign(static_cast<size_t>(stride_) * padded_height, 0);
    const std::vector<uint8_t>& sight = w.sightMask();
    const bool torus = w.topology() == Topology::Torus;
    for (int py = 0; py < padded_height; ++py)
    {
      const int y = py - pad_;
      if (!torus && (y < 0 || y >= w.height()))
        continue;
      const uint8_t* row = &sight[w.cellIndex(Cell{0, torus ? wrapIndex(y, w.height()) : y})];
      uint8_t* out = &padded_[static_cast<size_t>(py) * stride_];
      std::copy(row, row + w.width(), out + pad_);
      if (!torus)
        continue;
      for (int px = 0; px < pad_; ++px)
      {
        out[px] = row[wrapIndex(px - pad_, w.width())];
        out[pad_ + w.width() + px] = row[wrapIndex(w.width() + px, w.width())];
      }
    }
  }

  /// Marks a landmark added since the last refresh().
  void addBlocker(const World& w, Cell c)
  {
    if (span_.empty())
      return;
    if (w.topology() == Topology::Bounded)
    {
      padded_[static_cast<size_t>(c.y + pad_) * stride_ + (c.x + pad_)] = 1;
      return;
    }
    // On a torus the cell has copies in the padding: every padded position that wraps to it.
    for (int py = 0; py < w.height() + 2 * pad_; ++py)
    {
      if (wrapIndex(py - pad_, w.height()) != c.y)
        continue;
      for (int px = 0; px < stride_; ++px)
      {
        if (wrapIndex(px - pad_, w.width()) == c.x)
          padded_[static_cast<size_t>(py) * stride_ + px] = 1;
      }
    }
  }

  /// lineOfSight() between the centres of two cells inside the grid.
  bool visible(const World& w, Cell from, Cell to) const
  {
    if (!occlusion_)
      return true;
    double ddx, ddy;
    w.displacement(from.x + 0.5, from.y + 0.5, to.x + 0.5, to.y + 0.5, ddx, ddy);
    const int dx = static_cast<int>(ddx), dy = static_cast<int>(ddy);
    if (span_.empty() || std::abs(dx) > reach_ || std::abs(dy) > reach_)
      return lineOfSight(w, from.x + 0.5, from.y + 0.5, to.x + 0.5, to.y + 0.5);
    const Span& sp = span_[static_cast<size_t>(dy + reach_) * (2 * reach_ + 1) + (dx + reach_)];
    if (!sp.tabulated)
      return lineOfSight(w, from.x + 0.5, from.y + 0.5, to.x + 0.5, to.y + 0.5);
    const uint8_t* start = &padded_[static_cast<size_t>(from.y + pad_) * stride_ + (from.x + pad_)];
    for (uint32_t k = sp.begin; k < sp.end; ++k)
    {
      if (start[offsets_[k].y * stride_ + offsets_[k].x])
        return false;
    }
    return true;
  }

  /// Calls fn(cell) for each of cellsBetween() the centres of two cells inside the grid.
  template <typename Fn>
  void forEachCellBetween(const World& w, Cell from, Cell to, Fn fn) const
  {
    double ddx, ddy;
    w.displacement(from.x + 0.5, from.y + 0.5, to.x + 0.5, to.y + 0.5, ddx, ddy);
    const int dx = static_cast<int>(ddx), dy = static_cast<int>(ddy);
    const Span* sp = nullptr;
    if (!span_.empty() && std::abs(dx) <= reach_ && std::abs(dy) <= reach_)
      sp = &span_[static_cast<size_t>(dy + reach_) * (2 * reach_ + 1) + (dx + reach_)];
    if (!sp || !sp->tabulated)
    {
      for (Cell c : cellsBetween(w, from.x + 0.5, from.y + 0.5, to.x + 0.5, to.y + 0.5))
        fn(c);
      return;
    }
    for (uint32_t k = sp->begin; k < sp->end; ++k)
    {
      if (auto c = w.wrap(Cell{from.x + offsets_[k].x, from.y + offsets_[k].y}))
        fn(*c);
    }
  }

  /// Marks every cell that sees landmark `lm` into `covered` (cells already marked are skipped).
  void mark(const World& w, const Landmark& lm, std::vector<uint8_t>& covered)
  {
    if (inner_)
    {
      markTabulated(w, lm.cell, covered);
      return;
    }
    for (int dy = -reach_; dy <= reach_; ++dy)
    {
      for (int dx = -reach_; dx <= reach_; ++dx)
      {
        if (dx * dx + dy * dy > range_ * range_)
          continue;
        auto c = w.wrap(Cell{lm.cell.x + dx, lm.cell.y + dy});
        if (!c)
          continue;
        uint8_t& m = covered[w.cellIndex(*c)];
        if (!m && visible(w, *c, lm.cell))
          m = 1;
      }
    }
  }

  /// Free cells that see no landmark, row by row.
  std::vector<Cell> uncovered(const World& w)
  {
    std::vector<uint8_t>& covered = covered_;
    covered.assign(w.cellCount(), 0);
    for (const Landmark& lm : w.landmarks())
      mark(w, lm, covered);
    std::vector<Cell> out;
    for (int y = 0; y < w.height(); ++y)
    {
      for (int x = 0; x < w.width(); ++x)
      {
        const Cell c{x, y};
        if (!covered[w.cellIndex(c)] && w.isFree(c))
          out.push_back(c);
      }
    }
    return out;
  }

private:
  static constexpr int kMaxTabulatedReach = 64;  ///< about 2 MB of tables at most
  struct Span
  {
    uint32_t begin = 0;
    uint32_t end = 0;
    bool tabulated = false;
  };
  struct DiskCell
  {
    int dx;  ///< offset from the landmark
    int dy;
  };
  /// The disk row by row: cells dx = -half..half, one after the other in disk_.
  struct DiskRow
  {
    int dy;
    int half;
    uint32_t first;
  };

  /// The cells between the centre of a cell and the centre of each cell in range of it.
  void tabulateLines(double range, int side)
  {
    span_.assign(static_cast<size_t>(side) * side, Span{});
    // A line from a cell centre and its mirror images in x and y cross mirrored cells (the walk
    // compares the same distances), so only one quadrant is walked.
    std::vector<Cell> quadrant_cells;
    std::vector<uint32_t> quadrant_first(static_cast<size_t>(reach_ + 1) * (reach_ + 1) + 1, 0);
    for (int dy = 0; dy <= reach_; ++dy)
    {
      for (int dx = 0; dx <= reach_; ++dx)
      {
        if (dx * dx + dy * dy <= range * range)
          appendSegmentCells(0.5, 0.5, 0.5 + dx, 0.5 + dy, quadrant_cells);
        quadrant_first[static_cast<size_t>(dy) * (reach_ + 1) + dx + 1] = static_cast<uint32_t>(quadrant_cells.size());
      }
    }
    offsets_.reserve(4 * quadrant_cells.size());
    for (int dy = -reach_; dy <= reach_; ++dy)
    {
      for (int dx = -reach_; dx <= reach_; ++dx)
      {
        if (dx * dx + dy * dy > range * range)
          continue;
        const size_t q = static_cast<size_t>(std::abs(dy)) * (reach_ + 1) + std::abs(dx);
        const int sx = dx < 0 ? -1 : 1, sy = dy < 0 ? -1 : 1;
        Span& sp = span_[static_cast<size_t>(dy + reach_) * side + (dx + reach_)];
        sp.begin = static_cast<uint32_t>(offsets_.size());
        for (uint32_t k = quadrant_first[q]; k < quadrant_first[q + 1]; ++k)
        {
          const Cell c{sx * quadrant_cells[k].x, sy * quadrant_cells[k].y};
          offsets_.push_back(Offset{static_cast<int8_t>(c.x), static_cast<int8_t>(c.y)});
        }
        sp.end = static_cast<uint32_t>(offsets_.size());
        sp.tabulated = true;
      }
    }
  }

  /// The disk around a landmark and, for each of its cells, the disk cells whose line towards the
  /// landmark crosses it (its shadow). Every cell of such a line is at most as far off in x and in
  /// y as the line's start, so shadows stay inside the disk.
  void tabulateDisk(double range, int side)
  {
    std::vector<int> disk_index(static_cast<size_t>(side) * side, -1);
    for (int dy = -reach_; dy <= reach_; ++dy)
    {
      for (int dx = -reach_; dx <= reach_; ++dx)
      {
        if (dx * dx + dy * dy > range * range)
          continue;
        if (rows_.empty() || rows_.back().dy != dy)
          rows_.push_back(DiskRow{dy, -dx, static_cast<uint32_t>(disk_.size())});
        disk_index[static_cast<size_t>(dy + reach_) * side + (dx + reach_)] = static_cast<int>(disk_.size());
        disk_.push_back(DiskCell{dx, dy});
      }
    }
    // Shadows as one array, cell by cell (counted, then filled).
    shadow_first_.assign(disk_.size() + 1, 0);
    auto forEachBlocker = [&](auto fn)
    {
      for (size_t j = 0; j < disk_.size(); ++j)
      {
        const DiskCell& d = disk_[j];
        const Span& sp = span_[static_cast<size_t>(reach_ - d.dy) * side + (reach_ - d.dx)];
        for (uint32_t k = sp.begin; k < sp.end; ++k)
        {
          const Cell o{d.dx + offsets_[k].x, d.dy + offsets_[k].y};
          fn(static_cast<size_t>(disk_index[static_cast<size_t>(o.y + reach_) * side + (o.x + reach_)]), j);
        }
      }
    };
    forEachBlocker([&](size_t blocker, size_t) { ++shadow_first_[blocker + 1]; });
    for (size_t k = 1; k < shadow_first_.size(); ++k)
      shadow_first_[k] += shadow_first_[k - 1];
    shadow_.resize(shadow_first_.back());
    std::vector<uint32_t> next(shadow_first_.begin(), shadow_first_.end() - 1);
    forEachBlocker([&](size_t blocker, size_t j) { shadow_[next[blocker]++] = static_cast<uint16_t>(j); });
    in_sight_.resize(disk_.size());
  }

  /// What landmark cell `l` sees of its tabulated disk, into in_sight (by disk cell): every
  /// blocking cell in the disk hides its shadow.
  void inSight(Cell l, uint8_t* in_sight) const
  {
    const uint8_t* centre = &padded_[static_cast<size_t>(l.y + pad_) * stride_ + (l.x + pad_)];
    std::fill(in_sight, in_sight + disk_.size(), 1);
    // Plain pointers: byte stores may alias anything, so vector members would be reloaded.
    const uint32_t* first = shadow_first_.data();
    const uint16_t* shadow = shadow_.data();
    auto hide = [&](uint32_t a)
    {
      for (const uint16_t *k = shadow + first[a], *end = shadow + first[a + 1]; k != end; ++k)
        in_sight[*k] = 0;
    };
    for (const DiskRow& r : rows_)
    {
      const uint8_t* row = centre + static_cast<ptrdiff_t>(r.dy) * stride_ - r.half;
      const int len = 2 * r.half + 1;
      int i = 0;
      // Most cells block nothing: eight at a time are skipped while they are all clear.
      for (; i + 8 <= len; i += 8)
      {
        uint64_t eight;
        std::memcpy(&eight, row + i, sizeof(eight));
        if (!eight)
          continue;
        for (int b = i; b < i + 8; ++b)
        {
          if (row[b])
            hide(r.first + static_cast<uint32_t>(b));
        }
      }
      for (; i < len; ++i)
      {
        if (row[i])
          hide(r.first + static_cast<uint32_t>(i));
      }
    }
  }

  /// Calls fn(out, seen, n) for each run of the disk around `l` that lies in one grid row: n cells
  /// from cell index `out` on, disk cells from `seen` on; wrapped (torus) or clipped (bounded).
  template <typename Fn>
  void forEachDiskRun(const World& w, Cell l, Fn fn) const
  {
    const bool torus = w.topology() == Topology::Torus;
    const int width = w.width(), height = w.height();
    for (const DiskRow& r : rows_)
    {
      int y = l.y + r.dy;
      if (torus)
        y += y < 0 ? height : (y >= height ? -height : 0);
      else if (y < 0 || y >= height)
        continue;
      const size_t row = w.cellIndex(Cell{0, y});
      const int len = 2 * r.half + 1;
      int x = l.x - r.half;
      int i = 0;
      if (!torus && x < 0)
      {
        i = -x;
        x = 0;
      }
      while (i < len)
      {
        if (torus)
          x += x < 0 ? width : (x >= width ? -width : 0);
        else if (x >= width)
          break;
        const int n = std::min(len - i, width - x);
        fn(row + x, r.first + i, n);
        i += n;
        x += n;
      }
    }
  }

  /// mark() over the tabulated disk.
  void markTabulated(const World& w, Cell l, std::vector<uint8_t>& covered)
  {
    inSight(l, in_sight_.data());
    uint8_t* out = covered.data();
    const uint8_t* seen = in_sight_.data();
    forEachDiskRun(w, l,
                   [&](size_t o, size_t d, int n)
                   {
                     for (int k = 0; k < n; ++k)
                       out[o + k] |= seen[d + k];
                   });
  }

  static int wrapIndex(int v, int n)
  {
    const int r = v % n;
    return r < 0 ? r + n : r;
  }

  double range_;
  bool occlusion_;
  int reach_;
  int pad_ = 0;
  int stride_ = 0;
  std::vector<Span> span_;  ///< by offset (dy, dx) from the start cell to the end cell
  /// An offset of at most kMaxTabulatedReach cells: small entries keep the tables small.
  struct Offset
  {
    int8_t x;
    int8_t y;
  };
  std::vector<Offset> offsets_;  ///< from the start cell, span by span
  std::vector<uint8_t> padded_;
  std::vector<DiskCell> disk_;
  std::vector<DiskRow> rows_;
  std::vector<uint32_t> shadow_first_;  ///< by disk cell: where its shadow starts in shadow_
  std::vector<uint16_t> shadow_;        ///< disk cells, shadow by shadow (fewer than 2^16)
  std::vector<uint8_t> in_sight_;       ///< markTabulated()'s scratch, by disk cell
  std::vector<uint8_t> covered_;        ///< uncovered()'s scratch, by cell index
  bool inner_ = false;
};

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
    dx = ((dx % w.width()) + w.width()) % w.width();
    dy = ((dy % w.height()) + w.height()) % w.height();
  }
  return dx >= 0 && dy >= 0 && dx < b.w && dy < b.h;
}

/// Which blocks cover each cell, for the many lookups of one repair round.
class BlockOwners
{
public:
  /// Takes in the world's blocks; the tables keep their memory from one round to the next.
  void rebuild(const World& w)
  {
    first_.assign(w.cellCount() + 1, 0);
    const std::vector<ObstacleBlock>& blocks = w.obstacleBlocks();
    for (const ObstacleBlock& b : blocks)
      w.forEachBlockCell(b, [&](Cell c) { ++first_[w.cellIndex(c) + 1]; });
    for (size_t k = 1; k < first_.size(); ++k)
      first_[k] += first_[k - 1];
    owners_.resize(first_.back());
    next_.assign(first_.begin(), first_.end() - 1);
    for (size_t i = 0; i < blocks.size(); ++i)
      w.forEachBlockCell(blocks[i], [&](Cell c) { owners_[next_[w.cellIndex(c)]++] = static_cast<uint32_t>(i); });
  }
  void addOwners(const World& w, Cell c, std::set<size_t>& out) const
  {
    const size_t k = w.cellIndex(c);
    out.insert(owners_.begin() + first_[k], owners_.begin() + first_[k + 1]);
  }

private:
  std::vector<uint32_t> first_;  ///< by cell index: where its owners start in owners_
  std::vector<uint32_t> owners_;
  std::vector<uint32_t> next_;  ///< rebuild()'s fill position, by cell index
};

/// Indices of the blocks crossed by the line of sight between two cell centres.
std::set<size_t> blocksOnSegment(const World& w, const CoverageGrid& grid, const BlockOwners& owners, Cell a, Cell b)
{
  std::set<size_t> hit;
  grid.forEachCellBetween(w, a, b,
                          [&](Cell c)
                          {
                            if (w.isObstacle(c))
                              owners.addOwners(w, c, hit);
                          });
  return hit;
}

/// Indices of the blocks that hold one of the 8 neighbours of `c`.
std::set<size_t> blocksNear(const World& w, const BlockOwners& owners, Cell c)
{
  std::set<size_t> hit;
  for (int dy = -1; dy <= 1; ++dy)
  {
    for (int dx = -1; dx <= 1; ++dx)
    {
      auto n = w.wrap(Cell{c.x + dx, c.y + dy});
      if (n && w.isObstacle(*n))
        owners.addOwners(w, *n, hit);
    }
  }
  return hit;
}

void dropBlocks(World& w, const std::set<size_t>& drop)
{
  std::vector<ObstacleBlock> kept;
  const std::vector<ObstacleBlock>& blocks = w.obstacleBlocks();
  for (size_t i = 0; i < blocks.size(); ++i)
  {
    if (!drop.count(i))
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
void relocateBlocks(World& w, const std::set<size_t>& which, const GeneratorParams& p, Rng& rng)
{
  std::vector<ObstacleBlock> blocks = w.obstacleBlocks();
  std::vector<ObstacleBlock> kept;
  for (size_t i = 0; i < blocks.size(); ++i)
  {
    if (!which.count(i))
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
  std::set<size_t> drop;
  for (Cell c : lattice)
  {
    for (size_t i = 0; i < w.obstacleBlocks().size(); ++i)
    {
      if (blockContains(w, w.obstacleBlocks()[i], c))
        drop.insert(i);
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

/// One round of coverage repair, shared by its steps.
struct Repair
{
  World& w;
  const GeneratorParams& p;
  Rng& rng;
  CoverageGrid& grid;
  int& extra;                     ///< landmarks added for coverage so far
  std::vector<uint8_t>& handled;  ///< cells already seen by a landmark added this round
  BlockOwners& owners_;           ///< of the blocks as the round started, when first needed
  std::set<size_t> drop;          ///< blocks in the way
  bool owners_built = false;

  const BlockOwners& owners()
  {
    if (!owners_built)
      owners_.rebuild(w);
    owners_built = true;
    return owners_;
  }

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
    grid.addBlocker(w, c);
    ++extra;
    grid.mark(w, w.landmarks().back(), handled);
  }

  /// Finds the blocks to move so that `u` sees its nearest landmark in range.
  void blocksInTheWay(Cell u)
  {
    const Landmark* best = nullptr;
    double best_d = p.view_range;
    for (const Landmark& lm : w.landmarks())
    {
      if (bandOf(w, u, lm.cell, 0.0, best_d) == Band::Outside)
        continue;
      const double d = distanceBetween(w, u, lm.cell);
      if (d <= best_d)
      {
        best_d = d;
        best = &lm;
      }
    }
    if (!best && p.layout == LandmarkLayout::Irregular && extra < p.max_extra_landmarks)
    {
      // A pocket walled in by obstacles: no landmark can be placed in sight of it, so the blocks
      // around it give way.
      const std::set<size_t> around = blocksNear(w, owners(), u);
      if (!around.empty())
      {
        drop.insert(around.begin(), around.end());
        return;
      }
      if (addLandmarkInSight(u))
        return;
    }
    if (!best)
      throw noLandmarkInRange(p, u);
    const std::set<size_t> hit = blocksOnSegment(w, grid, owners(), u, best->cell);
    if (hit.empty())
    {
      // Shadowed by another landmark only: nothing to drop; an irregular world adds one (above,
      // or here when every random try missed), a lattice cannot change.
      if (p.layout == LandmarkLayout::Irregular && extra < p.max_extra_landmarks && addLandmarkInSight(u))
        return;
      throw std::invalid_argument(paramError("spacing", p.spacing,
                                             "impossible coverage: cell (" + std::to_string(u.x) + ", " +
                                                 std::to_string(u.y) + ") is shadowed by landmarks"));
    }
    drop.insert(hit.begin(), hit.end());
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

/// Repairs until every free cell sees a landmark. Adding a landmark can shadow cells that were
/// covered, so coverage is recomputed after every round.
void repairCoverage(World& w, const GeneratorParams& p, Rng& rng)
{
  CoverageGrid grid(w, p.view_range, p.occlusion);
  int extra = 0;
  // Kept for every round: freeing and taking back this much memory each round costs more than
  // the round's work.
  std::vector<uint8_t> handled;
  BlockOwners owners;
  for (int round = 0;; ++round)
  {
    const std::vector<Cell> uncovered = grid.uncovered(w);
    if (uncovered.empty())
      break;
    if (round > 200)
      throw std::invalid_argument(
          paramError("view_range", p.view_range,
                     "impossible coverage: " + std::to_string(uncovered.size()) + " cells still see no landmark"));
    handled.assign(w.cellCount(), 0);
    Repair repair{w, p, rng, grid, extra, handled, owners, {}};
    for (Cell u : uncovered)
      repair.fix(u);
    // Moving the shadowing blocks keeps the obstacle density; after a few rounds that did not
    // settle, dropping them guarantees an end.
    if (!repair.drop.empty() && round < kMoveRounds)
      relocateBlocks(w, repair.drop, p, rng);
    else if (!repair.drop.empty())
      dropBlocks(w, repair.drop);
    grid.refresh(w);
  }
}

/// The target goes last, on a free cell reachable from home, so home and target stay connected.
void placeTarget(World& w, const GeneratorParams& p, Rng& rng)
{
  const std::vector<uint8_t> reach = w.reachableFrom(w.home().cell);
  std::vector<Cell> candidates;
  for (int y = 0; y < p.height; ++y)
  {
    for (int x = 0; x < p.width; ++x)
    {
      const Cell c{x, y};
      if (reach[w.cellIndex(c)] && c != w.home().cell &&
          liesBetween(w, w.home().cell, c, p.target_min_distance, p.target_max_distance))
        candidates.push_back(c);
    }
  }
  if (candidates.empty())
    throw std::runtime_error(
        "no free cell reachable from home lies between target_min_distance = " + std::to_string(p.target_min_distance) +
        " and target_max_distance = " + std::to_string(p.target_max_distance));
  w.setTarget(Target{p.target_colour, candidates[static_cast<size_t>(rng.uniformInt(0, candidates.size() - 1))]});
}
}  // namespace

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

void setGeneratorParam(GeneratorParams& p, const std::string& key, const std::string& v)
{
  if (key == "width")
    p.width = parseIntParam(key, v);
  else if (key == "height")
    p.height = parseIntParam(key, v);
  else if (key == "topology")
  {
    const auto t = parseTopology(v);
    if (!t)
      throw std::invalid_argument("parameter 'topology' = '" + v + "': expected bounded or torus");
    p.topology = *t;
  }
  else if (key == "landmarks")
  {
    const auto l = parseLandmarkLayout(v);
    if (!l)
      throw std::invalid_argument("parameter 'landmarks' = '" + v + "': expected regular or irregular");
    p.layout = *l;
  }
  else if (key == "spacing")
    p.spacing = parseIntParam(key, v);
  else if (key == "irregular_count")
    p.irregular_count = parseIntParam(key, v);
  else if (key == "max_extra_landmarks")
    p.max_extra_landmarks = parseIntParam(key, v);
  else if (key == "obstacles")
    p.obstacles = parseYesNoParam(key, v);
  else if (key == "obstacle_density")
    p.obstacle_density = parseDoubleParam(key, v);
  else if (key == "block_min")
    p.block_min = parseIntParam(key, v);
  else if (key == "block_max")
    p.block_max = parseIntParam(key, v);
  else if (key == "view_range")
    p.view_range = parseDoubleParam(key, v);
  else if (key == "occlusion")
    p.occlusion = parseYesNoParam(key, v);
  else if (key == "target_min_distance")
    p.target_min_distance = parseDoubleParam(key, v);
  else if (key == "target_max_distance")
    p.target_max_distance = parseDoubleParam(key, v);
  else if (key == "home_heading")
    p.home_heading_deg = parseDoubleParam(key, v);
  else if (key == "home")
  {
    const size_t colon = v.find(':');
    if (colon == std::string::npos)
      throw std::invalid_argument("parameter 'home' = '" + v + "': expected x:y");
    p.home = Cell{parseIntParam(key, v.substr(0, colon)), parseIntParam(key, v.substr(colon + 1))};
  }
  else
    throw std::invalid_argument("unknown generator parameter '" + key + "'");
}

void applyGeneratorSpec(GeneratorParams& p, const std::string& spec)
{
  forEachKeyValue(spec, [&p](const std::string& k, const std::string& v) { setGeneratorParam(p, k, v); });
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
    throw std::invalid_argument("parameter 'home' = (" + std::to_string(home->x) + ", " + std::to_string(home->y) +
                                "): off the grid");
  if (target_colour.empty())
    throw std::invalid_argument("parameter 'target_colour' is empty");
}

std::vector<Cell> uncoveredCells(const World& w, double view_range, bool occlusion)
{
  return CoverageGrid(w, view_range, occlusion).uncovered(w);
}

World generateWorld(const GeneratorParams& p, Rng& rng)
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

}  // namespace core
}  // namespace lm_nav
