// Which free cells see a landmark (the generator's coverage guarantee), kept up to date while the
// generator moves obstacle blocks and adds landmarks.
#ifndef LM_NAV_LAB_COVERAGE_H
#define LM_NAV_LAB_COVERAGE_H

#include <cstdint>
#include <vector>

#include "lm_nav/core/sensors.h"
#include "lm_nav/core/world.h"

namespace lm_nav
{
namespace lab
{
/// Coverage by cell-centre lines of sight, as lineOfSight() decides them, without walking: between
/// two cell centres the crossed cells depend only on the offset, so they are tabulated once per
/// range (as small offsets read in a copy of the sight mask padded by the range: no wrapping or
/// clipping on the way). A landmark's coverage is its disk minus the shadow of every blocking cell
/// in it, each shadow tabulated too. Each landmark counts, for every cell of its disk, the blocking
/// cells whose shadow holds it, and each cell counts the landmarks it sees: a changed cell only
/// updates the counts in its shadows. Ranges too large for a table fall back to lineOfSight(), grids
/// a disk wraps onto (a small torus) to recounting everything.
class CoverageGrid
{
public:
  /// Starts over on `w`; the tables are kept when the range is that of the last reset.
  void reset(const core::World& w, double range, bool occlusion);
  /// Takes in the world's obstacles and landmarks after they changed (landmarks are only added).
  void refresh(const core::World& w);
  /// Takes in the world's last landmark, added since the last refresh (nothing else changed).
  void landmarkAdded(const core::World& w);
  /// Free cells that see no landmark, row by row.
  std::vector<core::Cell> uncovered(const core::World& w);
  /// Sets mask[cellIndex(c)] = 1 for every cell c that sees landmark `index` (taken in already).
  void markSeenBy(const core::World& w, size_t index, std::vector<uint8_t>& mask);

  /// Tabulates at most `n` cell indices (4 bytes each) for the disks that reach past the edge of
  /// the grid (kept from the next reset on; 2^20 unless set): beyond, their shadows wrap or clip
  /// cell by cell, which is slower.
  void limitEdgeIndices(size_t n)
  {
    max_edge_indices_ = n;
  }

  /// lineOfSight() between the centres of two cells inside the grid.
  bool visible(const core::World& w, core::Cell from, core::Cell to) const;

  /// Calls fn(cell) for each of cellsBetween() the centres of two cells inside the grid.
  template <typename Fn>
  void forEachCellBetween(const core::World& w, core::Cell from, core::Cell to, Fn fn) const
  {
    const Span* sp = spanBetween(w, from, to);
    if (!sp)
    {
      for (core::Cell c : cellsBetween(w, from.x + 0.5, from.y + 0.5, to.x + 0.5, to.y + 0.5))
        fn(c);
      return;
    }
    for (uint32_t k = sp->begin; k < sp->end; ++k)
    {
      if (auto c = w.wrap(core::Cell{from.x + offsets_[k].x, from.y + offsets_[k].y}))
        fn(*c);
    }
  }

  /// As forEachCellBetween(), only for the cells that block sight as the world was last taken in
  /// (reset, refresh, landmarkAdded): the clear cells are skipped in the padded mask.
  template <typename Fn>
  void forEachBlockingCellBetween(const core::World& w, core::Cell from, core::Cell to, Fn fn) const
  {
    const Span* sp = spanBetween(w, from, to);
    if (!sp)
    {
      forEachCellBetween(w, from, to,
                         [&](core::Cell c)
                         {
                           if (w.blocksSight(c))
                             fn(c);
                         });
      return;
    }
    const uint8_t* start = &padded_[static_cast<size_t>(from.y + pad_) * stride_ + (from.x + pad_)];
    for (uint32_t k = sp->begin; k < sp->end; ++k)
    {
      if (!start[offsets_[k].y * stride_ + offsets_[k].x])
        continue;
      if (auto c = w.wrap(core::Cell{from.x + offsets_[k].x, from.y + offsets_[k].y}))
        fn(*c);
    }
  }

private:
  struct Span
  {
    uint32_t begin = 0;
    uint32_t end = 0;
    bool tabulated = false;
  };
  /// An offset of at most kMaxTabulatedReach cells: small entries keep the tables small.
  struct Offset
  {
    int8_t x;
    int8_t y;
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

  const Span* spanBetween(const core::World& w, core::Cell from, core::Cell to) const;
  void buildTables(double range);
  void tabulateLines(double range, int side);
  void tabulateDisk(double range, int side);
  void copyPadded(const core::World& w);
  void setPadded(const core::World& w, core::Cell c, uint8_t v);
  void inSight(core::Cell l, uint8_t* in_sight) const;
  template <typename Fn>
  void forEachBlocker(core::Cell l, Fn fn) const;
  template <typename Fn>
  void forEachDiskRun(const core::World& w, core::Cell l, Fn fn) const;
  void markAll(const core::World& w, const core::Landmark& lm, std::vector<uint8_t>& covered);
  /// Whether the cell `c` sees a landmark (within the disk markAll() uses), looked for nearest
  /// first in the buckets of bucketLandmarks().
  bool seesALandmark(const core::World& w, core::Cell c) const;
  void bucketLandmarks(const core::World& w);
  // Counting (incremental) mode.
  void countLandmark(const core::World& w, size_t index);
  void uncountLandmark(const core::World& w, size_t index);
  void shadowChanged(const core::World& w, size_t index, int disk_cell, bool now_blocking);
  template <typename Fn>
  static void walkShadow(uint16_t* hidden, const uint16_t* k, const uint16_t* end, bool now_blocking, Fn seen_by);
  void seenChanged(const core::World& w, core::Cell l, int disk_cell, int by);
  int diskCellOf(const core::World& w, core::Cell l, core::Cell c) const;
  void findChanges(const core::World& w);
  size_t diskChanges(const core::World& w, core::Cell l);
  void countNewLandmarks(const core::World& w);
  uint32_t tabulateEdgeDisk(const core::World& w, core::Cell l);
  void stopCounting();

  static constexpr int kMaxTabulatedReach = 64;  ///< about 2 MB of tables at most
  // Tables: they depend only on the range.
  double tables_range_ = -1.0;
  int reach_ = 0;
  /// Landmark cells by square buckets of kBucket cells a side, for seesALandmark().
  static constexpr int kBucket = 16;
  int buckets_x_ = 0, buckets_y_ = 0;
  std::vector<std::vector<core::Cell>> buckets_;
  std::vector<Span> span_;       ///< by offset (dy, dx) from the start cell to the end cell
  std::vector<Offset> offsets_;  ///< from the start cell, span by span
  std::vector<DiskCell> disk_;
  std::vector<DiskRow> rows_;
  std::vector<int> disk_index_;         ///< by offset (dy, dx) from the landmark: its disk cell, or -1
  std::vector<uint32_t> shadow_first_;  ///< by disk cell: where its shadow starts in shadow_
  std::vector<uint16_t> shadow_;        ///< disk cells, shadow by shadow (fewer than 2^16)
  std::vector<int> disk_offset_;        ///< by disk cell: its cell index less the landmark's, for disk_offset_width_
  int disk_offset_width_ = -1;          ///< the grid width disk_offset_ is for (-1: none yet)
  // The world as last taken in.
  double range_ = 0.0;
  bool occlusion_ = true;
  bool tabulated_ = false;  ///< lines of sight read from the tables
  bool inner_ = false;      ///< a disk never wraps onto itself: the line to the landmark is the plain offset
  bool counting_ = false;   ///< counts kept (tabulated, inner, memory within bounds)
  int pad_ = 0;
  int stride_ = 0;
  std::vector<uint8_t> padded_;
  std::vector<uint8_t> sight_;    ///< the sight mask last taken in, by cell index (counting)
  size_t counted_ = 0;            ///< landmarks taken in (counting)
  std::vector<uint16_t> hidden_;  ///< by landmark, then disk cell: blocking cells whose shadow holds it
  /// By cell index: the landmarks that cell sees, plus 1 where it blocks sight (counting): a free
  /// uncovered cell is a 0.
  std::vector<uint16_t> seen_;
  /// By landmark: where its disk's cell indices start in edge_index_, kNoEdgeIndex (a disk inside
  /// the grid, or over the budget) or kEdgeIndexLater (not built yet). A disk that a bounded grid clips or a torus
  /// wraps reaches its cells through them: an index per disk cell, a clipped one that of a spare count after the grid.
  std::vector<uint32_t> edge_first_;
  size_t max_edge_indices_ = size_t{1} << 20;
  std::vector<size_t> edge_walked_;  ///< by landmark: its shadow cells walked before its table
  std::vector<uint32_t> edge_index_;
  std::vector<core::Cell> changed_;  ///< refresh()'s scratch: cells whose sight changed, row by row
  std::vector<size_t> row_first_;    ///< refresh()'s scratch: by row, where its cells start in changed_
  /// refresh()'s scratch, by changed cell: +1 blocking or -1 clear, and y * (2 * reach + 1) + x
  /// (the offset from a landmark into disk_index_ is then one subtraction).
  std::vector<int> changed_sign_;
  std::vector<int> changed_key_;
  std::vector<int>
      disk_changes_;  ///< refresh()'s scratch: one landmark's changed disk cells (+1 blocking, -1 clear), first ones
  std::vector<uint8_t> in_sight_;  ///< scratch, by disk cell
  std::vector<uint8_t> covered_;   ///< uncovered()'s scratch, by cell index (not counting)
};

}  // namespace lab
}  // namespace lm_nav

#endif  // LM_NAV_LAB_COVERAGE_H
