#include "lm_nav/lab/coverage.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>

namespace lm_nav
{
namespace lab
{
using namespace core;

namespace
{
/// Counts kept for at most this many (landmark, disk cell) pairs (2 bytes each); beyond, every
/// query recounts from scratch.
constexpr size_t kMaxCounts = size_t{16} << 20;
/// A landmark with more changed cells in its disk than this is recounted whole: cheaper than
/// walking that many shadows.
constexpr size_t kRecountAbove = 96;
constexpr uint32_t kNoEdgeIndex = ~uint32_t{0};
/// edge_first_ of a landmark whose table is not built yet: it is once its shadows walked cell by
/// cell reached a quarter of the disk's cells (measured: the table costs about that much), so
/// worlds whose shadows hardly change build none.
constexpr uint32_t kEdgeIndexLater = kNoEdgeIndex - 1;

/// The grid row of disk row `dy` around landmark row `ly`: wrapped on a torus (a disk row is
/// less than a lap away), -1 when it falls off a bounded grid.
int diskRowY(int ly, int dy, int height, bool torus)
{
  const int y = ly + dy;
  if (torus)
    return y + (y < 0 ? height : (y >= height ? -height : 0));
  return y < 0 || y >= height ? -1 : y;
}

int wrapIndex(int v, int n)
{
  const int r = v % n;
  return r < 0 ? r + n : r;
}

}  // namespace

void CoverageGrid::reset(const World& w, double range, bool occlusion)
{
  range_ = range;
  occlusion_ = occlusion;
  const int reach = static_cast<int>(std::ceil(range));
  tabulated_ = occlusion && reach <= kMaxTabulatedReach;
  if (tabulated_ && range != tables_range_)
    buildTables(range);
  if (!tabulated_)
    reach_ = reach;
  // Within half a lap on a torus (always on a bounded grid) the line from a disk cell to the
  // landmark is the plain offset back.
  inner_ = tabulated_ && 2 * reach_ < w.width() && 2 * reach_ < w.height();
  counted_ = 0;
  counting_ = inner_;
  if (tabulated_)
  {
    pad_ = reach_ + 1;
    stride_ = w.width() + 2 * pad_;
    copyPadded(w);
  }
  if (!counting_)
    return;
  if (disk_offset_width_ != w.width())
  {
    disk_offset_.resize(disk_.size());
    for (size_t j = 0; j < disk_.size(); ++j)
      disk_offset_[j] = disk_[j].dy * w.width() + disk_[j].dx;
    disk_offset_width_ = w.width();
  }
  sight_ = w.sightMask();
  seen_.assign(sight_.begin(), sight_.end());
  seen_.push_back(1);  // the spare count clipped disk cells reach: never uncovered
  edge_first_.clear();
  edge_walked_.clear();
  edge_index_.clear();
  countNewLandmarks(w);
}

void CoverageGrid::buildTables(double range)
{
  reach_ = static_cast<int>(std::ceil(range));
  span_.clear();
  offsets_.clear();
  disk_.clear();
  rows_.clear();
  const int side = 2 * reach_ + 1;
  tabulateLines(range, side);
  tabulateDisk(range, side);
  tables_range_ = range;
  disk_offset_width_ = -1;
}

void CoverageGrid::refresh(const World& w)
{
  if (!tabulated_)
    return;
  if (!counting_)
  {
    copyPadded(w);
    return;
  }
  findChanges(w);
  for (size_t i = 0; i < counted_ && !changed_.empty(); ++i)
  {
    const size_t n = diskChanges(w, w.landmarks()[i].cell);
    if (n > kRecountAbove)
    {
      uncountLandmark(w, i);
      countLandmark(w, i);
      continue;
    }
    for (size_t k = 0; k < n; ++k)
      shadowChanged(w, i, std::abs(disk_changes_[k]) - 1, disk_changes_[k] > 0);
  }
  countNewLandmarks(w);
}

/// The cells whose sight changed since last taken in, row by row, taken into sight_, seen_ and
/// the padded mask.
void CoverageGrid::findChanges(const World& w)
{
  const std::vector<uint8_t>& now = w.sightMask();
  changed_.clear();
  const uint8_t* a = now.data();
  const uint8_t* b = sight_.data();
  const size_t n = now.size(), width = static_cast<size_t>(w.width());
  auto compare = [&](size_t from, size_t to)
  {
    for (size_t i = from; i < to; ++i)
    {
      if (a[i] != b[i])
        changed_.push_back(Cell{static_cast<int>(i % width), static_cast<int>(i / width)});
    }
  };
  // The rows lie one after the other: eight cells at a time over the whole grid while they are
  // all the same, in cell index order (row by row).
  size_t at = 0;
  for (; at + sizeof(uint64_t) <= n; at += sizeof(uint64_t))
  {
    uint64_t ea, eb;
    std::memcpy(&ea, a + at, sizeof(ea));
    std::memcpy(&eb, b + at, sizeof(eb));
    if (ea != eb)
      compare(at, at + sizeof(uint64_t));
  }
  compare(at, n);
  row_first_.assign(static_cast<size_t>(w.height()) + 1, 0);
  changed_sign_.resize(changed_.size());
  changed_key_.resize(changed_.size());
  const int side = 2 * reach_ + 1;
  for (size_t k = 0; k < changed_.size(); ++k)
  {
    const Cell c = changed_[k];
    const size_t i = w.cellIndex(c);
    sight_[i] = now[i];
    seen_[i] += now[i] ? 1 : -1;
    setPadded(w, c, now[i]);
    ++row_first_[static_cast<size_t>(c.y) + 1];
    changed_sign_[k] = 2 * now[i] - 1;  // sight is 0 or 1
    changed_key_[k] = c.y * side + c.x;
  }
  for (size_t y = 1; y < row_first_.size(); ++y)
    row_first_[y] += row_first_[y - 1];
}

/// The changed cells in the disk of landmark cell `l`, into the first disk_changes_ entries (how
/// many is returned): disk cell + 1, negated when the cell stopped blocking. Only the changed cells
/// of the grid rows the disk spans are looked at (one run of changed_, two across the seam of a
/// torus): a round changes a few cells.
size_t CoverageGrid::diskChanges(const World& w, Cell l)
{
  if (disk_changes_.size() < changed_.size())
    disk_changes_.resize(changed_.size());
  int* out = disk_changes_.data();
  size_t n = 0;
  const bool torus = w.topology() == Topology::Torus;
  const int width = w.width(), height = w.height(), side = 2 * reach_ + 1;
  const int* disk_index = disk_index_.data();
  // The disk cell of each changed cell in rows [y_lo, y_hi], as diskCellOf() finds it, without a
  // branch on whether it is one: a cell out of reach reads the corner of the square around the
  // disk (offset -reach, -reach), which is never in it, and every entry is written, kept or not.
  const int* sign = changed_sign_.data();
  auto scan = [&](int y_lo, int y_hi)
  {
    const size_t end = row_first_[static_cast<size_t>(y_hi) + 1];
    for (size_t k = row_first_[static_cast<size_t>(y_lo)]; k < end; ++k)
    {
      const Cell c = changed_[k];
      const int dx = seamOffset(c.x - l.x, width, torus);
      const int dy = seamOffset(c.y - l.y, height, torus);
      const int near = static_cast<unsigned>(dx + reach_) <= static_cast<unsigned>(2 * reach_);
      const int j = disk_index[near * ((dy + reach_) * side + (dx + reach_))];
      out[n] = sign[k] * (j + 1);
      n += static_cast<size_t>(j >= 0);
    }
  };
  const int lo = l.y - reach_, hi = l.y + reach_;
  if (!torus)
  {
    // No seam: the offset into disk_index_ is the changed cell's key less the landmark's.
    const size_t end = row_first_[static_cast<size_t>(std::min(hi, height - 1)) + 1];
    const int base = reach_ * (side + 1) - (l.y * side + l.x);
    const int* key = changed_key_.data();
    for (size_t k = row_first_[static_cast<size_t>(std::max(lo, 0))]; k < end; ++k)
    {
      const int near =
          -static_cast<int>(static_cast<unsigned>(changed_[k].x - l.x + reach_) <= static_cast<unsigned>(2 * reach_));
      const int j = disk_index[(key[k] + base) & near];
      out[n] = sign[k] * (j + 1);
      n += static_cast<size_t>(j >= 0);
    }
    return n;
  }
  // A disk spans less than a lap (counting needs it): at most one seam in the rows.
  if (lo < 0)
  {
    scan(0, hi);
    scan(lo + height, height - 1);
  }
  else if (hi >= height)
  {
    scan(0, hi - height);
    scan(lo, height - 1);
  }
  else
  {
    scan(lo, hi);
  }
  return n;
}

void CoverageGrid::landmarkAdded(const World& w)
{
  if (!tabulated_)
    return;
  const Cell c = w.landmarks().back().cell;
  if (!counting_)
  {
    setPadded(w, c, 1);
    return;
  }
  const size_t k = w.cellIndex(c);
  sight_[k] = 1;
  ++seen_[k];
  setPadded(w, c, 1);
  for (size_t i = 0; i < counted_; ++i)
  {
    const int j = diskCellOf(w, w.landmarks()[i].cell, c);
    if (j >= 0)
      shadowChanged(w, i, j, true);
  }
  countNewLandmarks(w);
}

std::vector<Cell> CoverageGrid::uncovered(const World& w)
{
  std::vector<Cell> out;
  const size_t width = static_cast<size_t>(w.width());
  auto consider = [&](size_t k)
  {
    const Cell c{static_cast<int>(k % width), static_cast<int>(k / width)};
    if (w.isFree(c))
      out.push_back(c);
  };
  if (counting_)
  {
    // Most cells are seen or block sight (which counts as seen): runs of counts without a zero
    // are skipped, each found in one pass the compiler does several counts at a time.
    constexpr size_t kRun = 32;
    const uint16_t* seen = seen_.data();
    const size_t n = w.cellCount();
    size_t k = 0;
    for (; k + kRun <= n; k += kRun)
    {
      unsigned zero = 0;
      for (size_t i = 0; i < kRun; ++i)
        zero |= seen[k + i] == 0;
      if (!zero)
        continue;
      for (size_t i = k; i < k + kRun; ++i)
      {
        if (!seen[i])
          consider(i);
      }
    }
    for (; k < n; ++k)
    {
      if (!seen[k])
        consider(k);
    }
    return out;
  }
  if (!inner_)
  {
    // A disk that wraps or is clipped: marking landmark after landmark would walk a line of sight
    // per cell and landmark (minutes on 1000 x 1000 at a range of 1000); each free cell looks for
    // its nearest landmarks first instead, and most see one within a few cells.
    bucketLandmarks(w);
    for (size_t k = 0; k < w.cellCount(); ++k)
    {
      const Cell c{static_cast<int>(k % width), static_cast<int>(k / width)};
      if (w.isFree(c) && !seesALandmark(w, c))
        out.push_back(c);
    }
    return out;
  }
  covered_.assign(w.cellCount(), 0);
  for (const Landmark& lm : w.landmarks())
    markAll(w, lm, covered_);
  for (size_t k = 0; k < covered_.size(); ++k)
  {
    if (!covered_[k])
      consider(k);
  }
  return out;
}

void CoverageGrid::bucketLandmarks(const World& w)
{
  buckets_x_ = (w.width() + kBucket - 1) / kBucket;
  buckets_y_ = (w.height() + kBucket - 1) / kBucket;
  buckets_.assign(static_cast<size_t>(buckets_x_) * buckets_y_, {});
  for (const Landmark& lm : w.landmarks())
    buckets_[static_cast<size_t>(lm.cell.y / kBucket) * buckets_x_ + lm.cell.x / kBucket].push_back(lm.cell);
}

bool CoverageGrid::seesALandmark(const World& w, Cell c) const
{
  const bool torus = w.topology() == Topology::Torus;
  // The offset markAll() would reach `c` by: on a torus the shortest of the laps, each axis alone.
  auto offset = [&](int d, int side) { return std::abs(seamOffset(d, side, torus)); };
  auto sees = [&](Cell l)
  {
    const int dx = offset(c.x - l.x, w.width()), dy = offset(c.y - l.y, w.height());
    return dx <= reach_ && dy <= reach_ && dx * dx + dy * dy <= range_ * range_ && visible(w, c, l);
  };
  const int bx = c.x / kBucket, by = c.y / kBucket;
  const int rings = std::max(buckets_x_, buckets_y_);
  for (int r = 0; r <= rings; ++r)
  {
    // Every cell of ring r is at least (r - 1) buckets away.
    if (r > 1 && static_cast<double>(r - 1) * kBucket > range_)
      return false;
    for (int j = -r; j <= r; ++j)
    {
      for (int i = -r; i <= r; ++i)
      {
        if (std::max(std::abs(i), std::abs(j)) != r)
          continue;
        int x = bx + i, y = by + j;
        if (torus)
        {
          x = floorMod(x, buckets_x_);
          y = floorMod(y, buckets_y_);
        }
        else if (x < 0 || y < 0 || x >= buckets_x_ || y >= buckets_y_)
        {
          continue;
        }
        for (Cell l : buckets_[static_cast<size_t>(y) * buckets_x_ + x])
        {
          if (sees(l))
            return true;
        }
      }
    }
  }
  return false;
}

void CoverageGrid::markSeenBy(const World& w, size_t index, std::vector<uint8_t>& mask)
{
  const Cell l = w.landmarks()[index].cell;
  if (!counting_)
  {
    markAll(w, w.landmarks()[index], mask);
    return;
  }
  const uint16_t* hidden = &hidden_[index * disk_.size()];
  uint8_t* out = mask.data();
  forEachDiskRun(w, l,
                 [&](size_t o, size_t d, int n)
                 {
                   for (int k = 0; k < n; ++k)
                     out[o + k] |= hidden[d + k] == 0;
                 });
}

const CoverageGrid::Span* CoverageGrid::spanBetween(const World& w, Cell from, Cell to) const
{
  if (!tabulated_)
    return nullptr;
  double ddx, ddy;
  w.displacement(from.x + 0.5, from.y + 0.5, to.x + 0.5, to.y + 0.5, ddx, ddy);
  const int dx = static_cast<int>(ddx), dy = static_cast<int>(ddy);
  if (std::abs(dx) > reach_ || std::abs(dy) > reach_)
    return nullptr;
  const Span& sp = span_[static_cast<size_t>(dy + reach_) * (2 * reach_ + 1) + (dx + reach_)];
  return sp.tabulated ? &sp : nullptr;
}

bool CoverageGrid::visible(const World& w, Cell from, Cell to) const
{
  if (!occlusion_)
    return true;
  const Span* sp = spanBetween(w, from, to);
  if (!sp)
    return lineOfSight(w, from.x + 0.5, from.y + 0.5, to.x + 0.5, to.y + 0.5);
  const uint8_t* start = &padded_[static_cast<size_t>(from.y + pad_) * stride_ + (from.x + pad_)];
  for (uint32_t k = sp->begin; k < sp->end; ++k)
  {
    if (start[offsets_[k].y * stride_ + offsets_[k].x])
      return false;
  }
  return true;
}

/// The cells between the centre of a cell and the centre of each cell in range of it.
void CoverageGrid::tabulateLines(double range, int side)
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
void CoverageGrid::tabulateDisk(double range, int side)
{
  disk_index_.assign(static_cast<size_t>(side) * side, -1);
  for (int dy = -reach_; dy <= reach_; ++dy)
  {
    for (int dx = -reach_; dx <= reach_; ++dx)
    {
      if (dx * dx + dy * dy > range * range)
        continue;
      if (rows_.empty() || rows_.back().dy != dy)
        rows_.push_back(DiskRow{dy, -dx, static_cast<uint32_t>(disk_.size())});
      disk_index_[static_cast<size_t>(dy + reach_) * side + (dx + reach_)] = static_cast<int>(disk_.size());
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
        fn(static_cast<size_t>(disk_index_[static_cast<size_t>(o.y + reach_) * side + (o.x + reach_)]), j);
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

void CoverageGrid::copyPadded(const World& w)
{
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

void CoverageGrid::setPadded(const World& w, Cell c, uint8_t v)
{
  if (w.topology() == Topology::Bounded)
  {
    padded_[static_cast<size_t>(c.y + pad_) * stride_ + (c.x + pad_)] = v;
    return;
  }
  const int padded_height = w.height() + 2 * pad_;
  if (inner_)
  {
    // The padding is less than a lap: a cell's copies are one lap off at most.
    for (int py = c.y + pad_ - w.height(); py < padded_height; py += w.height())
    {
      if (py < 0)
        continue;
      for (int px = c.x + pad_ - w.width(); px < stride_; px += w.width())
      {
        if (px >= 0)
          padded_[static_cast<size_t>(py) * stride_ + px] = v;
      }
    }
    return;
  }
  // A small torus: every padded position that wraps to the cell.
  for (int py = 0; py < padded_height; ++py)
  {
    if (wrapIndex(py - pad_, w.height()) != c.y)
      continue;
    for (int px = 0; px < stride_; ++px)
    {
      if (wrapIndex(px - pad_, w.width()) == c.x)
        padded_[static_cast<size_t>(py) * stride_ + px] = v;
    }
  }
}

/// What landmark cell `l` sees of its tabulated disk, into in_sight (by disk cell): every
/// blocking cell in the disk hides its shadow.
void CoverageGrid::inSight(Cell l, uint8_t* in_sight) const
{
  std::fill(in_sight, in_sight + disk_.size(), 1);
  // Plain pointers: byte stores may alias anything, so vector members would be reloaded.
  const uint32_t* first = shadow_first_.data();
  const uint16_t* shadow = shadow_.data();
  forEachBlocker(l,
                 [&](uint32_t a)
                 {
                   for (const uint16_t *k = shadow + first[a], *end = shadow + first[a + 1]; k != end; ++k)
                     in_sight[*k] = 0;
                 });
}

/// Calls fn(disk cell) for each cell of the tabulated disk around landmark cell `l` that blocks
/// sight.
template <typename Fn>
void CoverageGrid::forEachBlocker(Cell l, Fn fn) const
{
  const uint8_t* centre = &padded_[static_cast<size_t>(l.y + pad_) * stride_ + (l.x + pad_)];
  for (const DiskRow& r : rows_)
  {
    const uint8_t* row = centre + static_cast<ptrdiff_t>(r.dy) * stride_ - r.half;
    const int len = 2 * r.half + 1;
    int i = 0;
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
    if (len <= 64)
    {
      // The row as one word of bits (each byte is 0 or 1: a multiplication gathers eight of them),
      // whose set bits are then visited: one unpredictable branch a row, not one a cell.
      constexpr uint64_t kGather = 0x0102040810204080ULL;
      uint64_t bits = 0;
      for (; i + 8 <= len; i += 8)
      {
        uint64_t eight;
        std::memcpy(&eight, row + i, sizeof(eight));
        bits |= ((eight * kGather) >> 56) << i;
      }
      for (; i < len; ++i)
        bits |= static_cast<uint64_t>(row[i]) << i;
      for (; bits; bits &= bits - 1)
        fn(r.first + static_cast<uint32_t>(__builtin_ctzll(bits)));
      continue;
    }
#endif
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
          fn(r.first + static_cast<uint32_t>(b));
      }
    }
    for (; i < len; ++i)
    {
      if (row[i])
        fn(r.first + static_cast<uint32_t>(i));
    }
  }
}

/// Calls fn(out, seen, n) for each run of the disk around `l` that lies in one grid row: n cells
/// from cell index `out` on, disk cells from `seen` on; wrapped (torus) or clipped (bounded).
template <typename Fn>
void CoverageGrid::forEachDiskRun(const World& w, Cell l, Fn fn) const
{
  const bool torus = w.topology() == Topology::Torus;
  const int width = w.width(), height = w.height();
  for (const DiskRow& r : rows_)
  {
    const int y = diskRowY(l.y, r.dy, height, torus);
    if (y < 0)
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

/// Marks every cell that sees landmark `lm` into `covered`, from scratch.
void CoverageGrid::markAll(const World& w, const Landmark& lm, std::vector<uint8_t>& covered)
{
  if (inner_)
  {
    inSight(lm.cell, in_sight_.data());
    uint8_t* out = covered.data();
    const uint8_t* seen = in_sight_.data();
    forEachDiskRun(w, lm.cell,
                   [&](size_t o, size_t d, int n)
                   {
                     for (int k = 0; k < n; ++k)
                       out[o + k] |= seen[d + k];
                   });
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

/// Counts landmark `index`'s hidden cells from the padded mask and adds what it sees to seen_.
void CoverageGrid::countLandmark(const World& w, size_t index)
{
  const Cell l = w.landmarks()[index].cell;
  uint16_t* hidden = &hidden_[index * disk_.size()];
  std::fill(hidden, hidden + disk_.size(), 0);
  const uint32_t* first = shadow_first_.data();
  const uint16_t* shadow = shadow_.data();
  forEachBlocker(l,
                 [&](uint32_t a)
                 {
                   for (const uint16_t *k = shadow + first[a], *end = shadow + first[a + 1]; k != end; ++k)
                     ++hidden[*k];
                 });
  uint16_t* seen = seen_.data();
  forEachDiskRun(w, l,
                 [&](size_t o, size_t d, int n)
                 {
                   for (int k = 0; k < n; ++k)
                     seen[o + k] += hidden[d + k] == 0;
                 });
}

/// Takes landmark `index`'s sight out of seen_.
void CoverageGrid::uncountLandmark(const World& w, size_t index)
{
  const uint16_t* hidden = &hidden_[index * disk_.size()];
  uint16_t* seen = seen_.data();
  forEachDiskRun(w, w.landmarks()[index].cell,
                 [&](size_t o, size_t d, int n)
                 {
                   for (int k = 0; k < n; ++k)
                     seen[o + k] -= hidden[d + k] == 0;
                 });
}

/// Counts the shadow [k, end) of a cell that started (now_blocking) or stopped blocking into
/// `hidden`, calling seen_by(disk cell, by) for every cell of it: by is -1 or +1 where a disk cell
/// goes out of or comes into sight, else 0 (no branch on it: which it is follows no pattern).
template <typename Fn>
void CoverageGrid::walkShadow(uint16_t* hidden, const uint16_t* k, const uint16_t* end, bool now_blocking, Fn seen_by)
{
  if (now_blocking)
  {
    for (; k != end; ++k)
    {
      const uint16_t h = hidden[*k];
      hidden[*k] = static_cast<uint16_t>(h + 1);
      seen_by(*k, -static_cast<int>(h == 0));
    }
    return;
  }
  for (; k != end; ++k)
  {
    const uint16_t h = static_cast<uint16_t>(hidden[*k] - 1);
    hidden[*k] = h;
    seen_by(*k, static_cast<int>(h == 0));
  }
}

/// Disk cell `disk_cell` of landmark `index` started or stopped blocking: its shadow's counts, and
/// the cells that come into or go out of the landmark's sight.
void CoverageGrid::shadowChanged(const World& w, size_t index, int disk_cell, bool now_blocking)
{
  const Cell l = w.landmarks()[index].cell;
  uint16_t* hidden = &hidden_[index * disk_.size()];
  const uint16_t* k = shadow_.data() + shadow_first_[static_cast<size_t>(disk_cell)];
  const uint16_t* const end = shadow_.data() + shadow_first_[static_cast<size_t>(disk_cell) + 1];
  // A disk inside the grid reaches its cells by fixed index offsets; others wrap or clip each one.
  if (l.x >= reach_ && l.y >= reach_ && l.x + reach_ < w.width() && l.y + reach_ < w.height())
  {
    uint16_t* centre = seen_.data() + w.cellIndex(l);
    const int* offset = disk_offset_.data();
    walkShadow(hidden, k, end, now_blocking,
               [&](uint16_t j, int by) { centre[offset[j]] = static_cast<uint16_t>(centre[offset[j]] + by); });
    return;
  }
  if (edge_first_[index] == kEdgeIndexLater)
  {
    edge_walked_[index] += static_cast<size_t>(end - k);
    if (edge_walked_[index] > disk_.size() / 4)
      edge_first_[index] = tabulateEdgeDisk(w, l);
  }
  if (edge_first_[index] < kEdgeIndexLater)
  {
    uint16_t* seen = seen_.data();
    const uint32_t* at = edge_index_.data() + edge_first_[index];
    walkShadow(hidden, k, end, now_blocking,
               [&](uint16_t j, int by) { seen[at[j]] = static_cast<uint16_t>(seen[at[j]] + by); });
    return;
  }
  if (w.topology() == Topology::Bounded)
  {
    // Clipped: a cell off the grid wraps to a large unsigned coordinate.
    const unsigned width = static_cast<unsigned>(w.width()), height = static_cast<unsigned>(w.height());
    uint16_t* seen = seen_.data();
    const DiskCell* disk = disk_.data();
    walkShadow(hidden, k, end, now_blocking,
               [&](uint16_t j, int by)
               {
                 const unsigned x = static_cast<unsigned>(l.x + disk[j].dx),
                                y = static_cast<unsigned>(l.y + disk[j].dy);
                 if (x < width && y < height)
                   seen[y * width + x] = static_cast<uint16_t>(seen[y * width + x] + by);
               });
    return;
  }
  walkShadow(hidden, k, end, now_blocking,
             [&](uint16_t j, int by)
             {
               if (by)
                 seenChanged(w, l, j, by);
             });
}

/// Landmark cell `l` started (+1) or stopped (-1) seeing its disk cell `disk_cell`.
void CoverageGrid::seenChanged(const World& w, Cell l, int disk_cell, int by)
{
  int x = l.x + disk_[static_cast<size_t>(disk_cell)].dx, y = l.y + disk_[static_cast<size_t>(disk_cell)].dy;
  if (w.topology() == Topology::Torus)
  {
    x += x < 0 ? w.width() : (x >= w.width() ? -w.width() : 0);
    y += y < 0 ? w.height() : (y >= w.height() ? -w.height() : 0);
  }
  else if (x < 0 || y < 0 || x >= w.width() || y >= w.height())
  {
    return;
  }
  seen_[w.cellIndex(Cell{x, y})] += by;
}

/// The disk cell of landmark cell `l` that cell `c` is, or -1 outside the disk.
int CoverageGrid::diskCellOf(const World& w, Cell l, Cell c) const
{
  const bool torus = w.topology() == Topology::Torus;
  const int dx = seamOffset(c.x - l.x, w.width(), torus);
  if (dx < -reach_ || dx > reach_)
    return -1;
  const int dy = seamOffset(c.y - l.y, w.height(), torus);
  if (dy < -reach_ || dy > reach_)
    return -1;
  return disk_index_[static_cast<size_t>(dy + reach_) * (2 * reach_ + 1) + (dx + reach_)];
}

void CoverageGrid::countNewLandmarks(const World& w)
{
  const size_t n = w.landmarks().size();
  if (n * disk_.size() > kMaxCounts)
  {
    stopCounting();
    return;
  }
  if (hidden_.size() < n * disk_.size())
    hidden_.resize(n * disk_.size());
  for (; counted_ < n; ++counted_)
  {
    edge_first_.push_back(kEdgeIndexLater);
    edge_walked_.push_back(0);
    countLandmark(w, counted_);
  }
}

/// The entry in edge_first_ of a landmark at cell `l`: its table of cell indices, built when its
/// disk crosses the edge of the grid and the budget allows.
uint32_t CoverageGrid::tabulateEdgeDisk(const World& w, Cell l)
{
  const int width = w.width(), height = w.height();
  const bool inside = l.x >= reach_ && l.y >= reach_ && l.x + reach_ < width && l.y + reach_ < height;
  if (inside || edge_index_.size() + disk_.size() > max_edge_indices_)
    return kNoEdgeIndex;
  const size_t first = edge_index_.size();
  // Clipped disk cells keep the index of the spare count.
  edge_index_.resize(first + disk_.size(), static_cast<uint32_t>(w.cellCount()));
  uint32_t* out = edge_index_.data() + first;
  forEachDiskRun(w, l,
                 [&](size_t o, size_t d, int n)
                 {
                   for (int k = 0; k < n; ++k)
                     out[d + k] = static_cast<uint32_t>(o + k);
                 });
  return static_cast<uint32_t>(first);
}

/// Too many landmarks to keep counts for: every query recounts from the padded mask.
void CoverageGrid::stopCounting()
{
  counting_ = false;
  counted_ = 0;
  hidden_.clear();
  hidden_.shrink_to_fit();
  seen_.clear();
  seen_.shrink_to_fit();
  edge_first_.clear();
  edge_walked_.clear();
  edge_index_.clear();
  edge_index_.shrink_to_fit();
}

}  // namespace lab
}  // namespace lm_nav
