// The grid world: cells, obstacles, landmarks, the target and home.
#ifndef LM_NAV_CORE_WORLD_H
#define LM_NAV_CORE_WORLD_H

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_set>
#include <vector>

namespace lm_nav
{
namespace core
{
struct Cell
{
  int x = 0;
  int y = 0;
  bool operator==(const Cell& o) const
  {
    return x == o.x && y == o.y;
  }
  bool operator!=(const Cell& o) const
  {
    return !(*this == o);
  }
};

enum class Topology
{
  Bounded,
  Torus
};
const char* toString(Topology t);
std::optional<Topology> parseTopology(const std::string& s);

struct Rgb
{
  uint8_t r = 0;
  uint8_t g = 0;
  uint8_t b = 0;
};

/// v modulo n (n > 0) in [0, n) for any v, as a coordinate wraps on a torus; the common cases
/// (inside, or one lap off) without a division.
inline int floorMod(int v, int n)
{
  if (v >= 0 && v < n)
    return v;
  if (v < 0 && v >= -n)
    return v + n;
  if (v >= n && v < 2 * n)
    return v - n;
  const int r = v % n;
  return r < 0 ? r + n : r;
}

/// The whole-cell offset `d` between two cells inside a grid of `n` cells along an axis (so |d| <
/// n) as World::displacement() gives it between their centres: across the seam of a torus once it
/// is half a lap or more. The one copy of that arithmetic for the lab's cell-by-cell loops.
inline int seamOffset(int d, int n, bool torus)
{
  if (torus && !(2 * (d < 0 ? -d : d) < n))
    d -= d > 0 ? n : -n;
  return d;
}

/// A static landmark. Its colour string is its identifier (unique in a world); `display` is only
/// how it is drawn.
struct Landmark
{
  Cell cell;
  std::string colour;
  Rgb display;
};

/// An axis-aligned block of obstacle cells; on a torus it wraps, on a bounded grid it is clipped.
struct ObstacleBlock
{
  int x = 0;
  int y = 0;
  int w = 1;
  int h = 1;
};

/// The object the scout looks for ("food").
struct Target
{
  std::string colour;
  Cell cell;
};

/// A food source of a colony's world: an object seen and blocking as the target does, holding
/// `amount` units a forager takes one at a time. An empty source is gone: it is neither seen nor in
/// the way.
struct FoodSource
{
  std::string colour = "food";
  Cell cell;
  int amount = 1;
};

/// The most food sources a world holds (each robot looks at every one, every tick).
constexpr int kMaxFoodSources = 64;
/// The most units one source holds.
constexpr int kMaxFoodAmount = 1000000;

/// Where every route starts, with the common start heading, and the colour of the nest object that
/// marks it for homing.
struct Home
{
  Cell cell;
  double heading_deg = 90.0;
  std::string nest_colour = "nest";
};

/// Grid of width x height cells; x grows east, y grows north, headings are degrees counter-clockwise
/// from +x. Cell (i, j) spans [i, i+1) x [j, j+1). Landmarks, obstacles, the target and food
/// sources with food left block movement; obstacles and landmarks block sight. The nest at home blocks nothing.
class World
{
public:
  /// Throws std::invalid_argument naming the parameter for a non-positive size.
  World(int width, int height, Topology topology);

  int width() const
  {
    return width_;
  }
  int height() const
  {
    return height_;
  }
  Topology topology() const
  {
    return topology_;
  }

  bool inside(Cell c) const
  {
    return c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_;
  }
  /// The canonical cell for `c`: wrapped on a torus, empty when off the bounded grid.
  std::optional<Cell> wrap(Cell c) const
  {
    if (topology_ == Topology::Torus)
      return Cell{wrapCoordinate(c.x, width_), wrapCoordinate(c.y, height_)};
    if (!inside(c))
      return std::nullopt;
    return c;
  }
  /// static_cast<int>(std::floor(v)) wherever that is defined, in a few instructions (a truncation
  /// and a correction below zero) where std::floor is a longer sequence.
  static int floorToInt(double v)
  {
    const int i = static_cast<int>(v);
    return i - (v < i ? 1 : 0);
  }
  /// Cell containing a continuous point (not wrapped).
  static Cell cellOf(double x, double y)
  {
    return Cell{floorToInt(x), floorToInt(y)};
  }
  /// Shortest displacement from (ax, ay) to (bx, by): straight on a bounded grid, across the seam
  /// when shorter on a torus.
  void displacement(double ax, double ay, double bx, double by, double& dx, double& dy) const
  {
    dx = bx - ax;
    dy = by - ay;
    if (topology_ == Topology::Torus)
    {
      // Within half a lap the rounded lap count is 0: skip the division (same result).
      if (!(std::fabs(dx) < 0.5 * width_))
        dx -= width_ * std::round(dx / width_);
      if (!(std::fabs(dy) < 0.5 * height_))
        dy -= height_ * std::round(dy / height_);
    }
  }

  /// The one row-major index of a cell inside the grid: y * width + x. Grids over the cells
  /// (masks, counts) are laid out by it and hold cellCount() entries.
  size_t cellIndex(Cell c) const
  {
    return static_cast<size_t>(c.y) * static_cast<size_t>(width_) + static_cast<size_t>(c.x);
  }
  size_t cellCount() const
  {
    return obstacle_.size();
  }

  /// Cell queries take a cell inside the grid (use wrap() first).
  bool isObstacle(Cell c) const
  {
    return obstacle_[cellIndex(c)] != 0;
  }
  bool blocksMovement(Cell c) const
  {
    return blocksSight(c) || (target_ && target_->cell == c) || (live_sources_ > 0 && sourceAt(c) >= 0);
  }
  bool blocksSight(Cell c) const
  {
    return sight_[cellIndex(c)] != 0;
  }
  /// Index of the landmark on `c`, or -1.
  int landmarkAt(Cell c) const
  {
    return landmark_index_[cellIndex(c)];
  }
  bool isFree(Cell c) const
  {
    return !blocksMovement(c);
  }
  /// Per cell (by cellIndex()), 1 where an obstacle or a landmark blocks sight, else 0.
  const std::vector<uint8_t>& sightMask() const
  {
    return sight_;
  }

  /// Replace the obstacle blocks (rasterised at once). Blocks over a landmark, the target or home
  /// are refused with std::invalid_argument.
  void setObstacleBlocks(const std::vector<ObstacleBlock>& blocks);
  const std::vector<ObstacleBlock>& obstacleBlocks() const
  {
    return blocks_;
  }
  /// Cells of one block, wrapped or clipped.
  std::vector<Cell> blockCells(const ObstacleBlock& b) const;
  /// Calls fn(cell) for each of blockCells(b), in the same order, without building the list.
  template <typename Fn>
  void forEachBlockCell(const ObstacleBlock& b, Fn fn) const
  {
    for (int j = 0; j < b.h; ++j)
    {
      for (int i = 0; i < b.w; ++i)
      {
        if (auto c = wrap(Cell{b.x + i, b.y + j}))
          fn(*c);
      }
    }
  }
  int obstacleCellCount() const;

  /// Throws std::invalid_argument when off the grid, on an occupied cell, or a duplicate colour.
  void addLandmark(const Landmark& lm);
  const std::vector<Landmark>& landmarks() const
  {
    return landmarks_;
  }

  /// Adds a food source. Throws std::invalid_argument when off the grid, on an occupied cell or
  /// home, with a landmark's, the nest's or the target's colour or another than the first
  /// source's (a colony's food is of one colour), an amount outside 1..kMaxFoodAmount, or past
  /// kMaxFoodSources.
  void addSource(const FoodSource& s);
  /// Every source added, in order, with the units each has left (0: gone).
  const std::vector<FoodSource>& sources() const
  {
    return sources_;
  }
  /// Index of the source on `c` that still holds food, or -1.
  int sourceAt(Cell c) const
  {
    for (size_t i = 0; i < sources_.size(); ++i)
    {
      if (sources_[i].amount > 0 && sources_[i].cell == c)
        return static_cast<int>(i);
    }
    return -1;
  }
  /// Takes one unit from source `index`: false when it has none left. The last unit taken removes
  /// the source from sight and from the way.
  bool takeUnit(size_t index);

  void setTarget(const Target& t);
  const std::optional<Target>& target() const
  {
    return target_;
  }
  void setHome(const Home& h);
  const Home& home() const
  {
    return home_;
  }

  /// Free cells reachable from `from` by 4-connected moves (a mask, width*height, row-major by y).
  std::vector<uint8_t> reachableFrom(Cell from) const;

private:
  static int wrapCoordinate(int v, int n)
  {
    return floorMod(v, n);
  }
  void checkInside(Cell c, const std::string& what) const;
  /// Sets the cells of `blocks` in `grid` (zeroed, cellCount() entries); false when a block has a
  /// non-positive size or covers a landmark, the target or home (grid then partly set).
  bool rasterBlocks(const std::vector<ObstacleBlock>& blocks, std::vector<uint8_t>& grid) const;
  /// As rasterBlocks(), cell by cell, throwing std::invalid_argument at the first block and cell
  /// refused.
  void checkedRasterBlocks(const std::vector<ObstacleBlock>& blocks, std::vector<uint8_t>& grid) const;

  int width_;
  int height_;
  Topology topology_;
  std::vector<uint8_t> obstacle_;
  std::vector<int> landmark_index_;
  std::vector<uint8_t> sight_;  ///< obstacle or landmark, kept in step with both
  std::vector<ObstacleBlock> blocks_;
  std::vector<Landmark> landmarks_;
  /// The landmarks' colours, for the duplicate check: a scan of landmarks_ made 10^5 landmarks
  /// take minutes to load.
  std::unordered_set<std::string> colours_;
  std::optional<Target> target_;
  std::vector<FoodSource> sources_;
  int live_sources_ = 0;  ///< sources with food left: none, and movement asks nothing more
  Home home_;
};

}  // namespace core
}  // namespace lm_nav

#endif  // LM_NAV_CORE_WORLD_H
