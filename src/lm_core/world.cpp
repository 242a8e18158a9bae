#include "lm_nav/core/world.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "lm_nav/core/param_text.h"
#include "lm_nav/core/route_codec.h"

namespace lm_nav
{
namespace core
{
namespace
{
std::string cellText(Cell c)
{
  return "(" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")";
}
}  // namespace

const char* toString(Topology t)
{
  return t == Topology::Torus ? "torus" : "bounded";
}

std::optional<Topology> parseTopology(const std::string& s)
{
  if (s == "bounded")
    return Topology::Bounded;
  if (s == "torus")
    return Topology::Torus;
  return std::nullopt;
}

World::World(int width, int height, Topology topology) : width_(width), height_(height), topology_(topology)
{
  if (width < 1)
    throw std::invalid_argument(paramError("width", width, "must be >= 1"));
  if (height < 1)
    throw std::invalid_argument(paramError("height", height, "must be >= 1"));
  const size_t n = static_cast<size_t>(width) * static_cast<size_t>(height);
  obstacle_.assign(n, 0);
  landmark_index_.assign(n, -1);
  sight_.assign(n, 0);
  home_.cell = Cell{width / 2, height / 2};
}

void World::checkInside(Cell c, const std::string& what) const
{
  if (!inside(c))
    throw std::invalid_argument(what + " " + cellText(c) + " is off the " + std::to_string(width_) + " x " +
                                std::to_string(height_) + " grid");
}

std::vector<Cell> World::blockCells(const ObstacleBlock& b) const
{
  std::vector<Cell> cells;
  cells.reserve(
      std::min(obstacle_.size(), static_cast<size_t>(std::max(b.w, 0)) * static_cast<size_t>(std::max(b.h, 0))));
  forEachBlockCell(b, [&cells](Cell c) { cells.push_back(c); });
  return cells;
}

void World::setObstacleBlocks(const std::vector<ObstacleBlock>& blocks)
{
  std::vector<uint8_t> grid(obstacle_.size(), 0);
  if (!rasterBlocks(blocks, grid))
  {
    // Something is refused: the cell-by-cell walk names the first block and cell at fault.
    std::fill(grid.begin(), grid.end(), 0);
    checkedRasterBlocks(blocks, grid);
  }
  // Obstacles never cover a landmark (refused above), so sight is obstacle | landmark.
  sight_ = grid;
  for (const Landmark& lm : landmarks_)
    sight_[cellIndex(lm.cell)] = 1;
  obstacle_.swap(grid);
  blocks_ = blocks;
}

bool World::rasterBlocks(const std::vector<ObstacleBlock>& blocks, std::vector<uint8_t>& grid) const
{
  // Row runs set at once; whether a landmark, the target or home is covered is asked once each
  // afterwards, not at every cell.
  const bool torus = topology_ == Topology::Torus;
  for (const ObstacleBlock& b : blocks)
  {
    if (b.w < 1 || b.h < 1)
      return false;
    if (!torus)
    {
      const int64_t x0 = std::max<int64_t>(b.x, 0), x1 = std::min<int64_t>(static_cast<int64_t>(b.x) + b.w, width_);
      const int64_t y0 = std::max<int64_t>(b.y, 0), y1 = std::min<int64_t>(static_cast<int64_t>(b.y) + b.h, height_);
      for (int64_t y = y0; x0 < x1 && y < y1; ++y)
        std::fill(&grid[static_cast<size_t>(y * width_ + x0)], &grid[static_cast<size_t>(y * width_ + x1 - 1)] + 1,
                  uint8_t{1});
      continue;
    }
    // Rows and columns past a whole lap repeat ones already set.
    const int x0 = wrapCoordinate(b.x, width_);
    const int first = std::min(b.w, width_ - x0), rest = std::min(b.w, width_) - first;
    for (int j = 0; j < std::min(b.h, height_); ++j)
    {
      uint8_t* row =
          &grid[static_cast<size_t>(wrapCoordinate(b.y % height_ + j, height_)) * static_cast<size_t>(width_)];
      std::fill(row + x0, row + x0 + first, uint8_t{1});
      std::fill(row, row + rest, uint8_t{1});
    }
  }
  for (const Landmark& lm : landmarks_)
  {
    if (grid[cellIndex(lm.cell)])
      return false;
  }
  for (const FoodSource& f : sources_)
  {
    if (grid[cellIndex(f.cell)])
      return false;
  }
  return !(target_ && grid[cellIndex(target_->cell)]) && !grid[cellIndex(home_.cell)];
}

void World::checkedRasterBlocks(const std::vector<ObstacleBlock>& blocks, std::vector<uint8_t>& grid) const
{
  for (size_t k = 0; k < blocks.size(); ++k)
  {
    const ObstacleBlock& b = blocks[k];
    if (b.w < 1 || b.h < 1)
      throw std::invalid_argument("obstacle block " + std::to_string(k) + " has a non-positive size " +
                                  std::to_string(b.w) + " x " + std::to_string(b.h));
    forEachBlockCell(
        b,
        [&](Cell c)
        {
          const int lm = landmark_index_[cellIndex(c)];
          if (lm >= 0)
            throw std::invalid_argument("obstacle block " + std::to_string(k) + " covers landmark '" +
                                        landmarks_[lm].colour + "' at " + cellText(c));
          if (target_ && target_->cell == c)
            throw std::invalid_argument("obstacle block " + std::to_string(k) + " covers the target at " + cellText(c));
          if (home_.cell == c)
            throw std::invalid_argument("obstacle block " + std::to_string(k) + " covers home at " + cellText(c));
          for (const FoodSource& f : sources_)
          {
            if (f.cell == c)
              throw std::invalid_argument("obstacle block " + std::to_string(k) + " covers food source '" + f.colour +
                                          "' at " + cellText(c));
          }
          grid[cellIndex(c)] = 1;
        });
  }
}

int World::obstacleCellCount() const
{
  int n = 0;
  for (uint8_t o : obstacle_)
    n += o;
  return n;
}

void World::addLandmark(const Landmark& lm)
{
  // The route format's colour grammar: a colour no route can carry is refused here, not mid-run.
  const std::string bad = colourError(lm.colour);
  if (!bad.empty())
    throw std::invalid_argument("landmark at " + cellText(lm.cell) + ": " + bad);
  checkInside(lm.cell, "landmark '" + lm.colour + "' at");
  if (colours_.count(lm.colour))
    throw std::invalid_argument("duplicate landmark colour '" + lm.colour + "'");
  if (blocksMovement(lm.cell))
    throw std::invalid_argument("landmark '" + lm.colour + "' at " + cellText(lm.cell) + " is on an occupied cell");
  if (home_.cell == lm.cell)
    throw std::invalid_argument("landmark '" + lm.colour + "' at " + cellText(lm.cell) + " is on home");
  if (target_ && lm.colour == target_->colour)
    throw std::invalid_argument("landmark colour '" + lm.colour + "' is the target's colour");
  for (const FoodSource& f : sources_)
  {
    if (lm.colour == f.colour)
      throw std::invalid_argument("landmark colour '" + lm.colour + "' is a food source's colour");
  }
  if (lm.colour == home_.nest_colour)
    throw std::invalid_argument("landmark colour '" + lm.colour + "' is the nest's colour");
  landmark_index_[cellIndex(lm.cell)] = static_cast<int>(landmarks_.size());
  sight_[cellIndex(lm.cell)] = 1;
  landmarks_.push_back(lm);
  colours_.insert(lm.colour);
}

void World::setTarget(const Target& t)
{
  checkInside(t.cell, "target at");
  const std::string bad = colourError(t.colour);
  if (!bad.empty())
    throw std::invalid_argument("the target's " + bad);
  if (blocksSight(t.cell))
    throw std::invalid_argument("target at " + cellText(t.cell) + " is on an obstacle or a landmark");
  if (home_.cell == t.cell)
    throw std::invalid_argument("target at " + cellText(t.cell) + " is on home");
  if (colours_.count(t.colour))
    throw std::invalid_argument("target colour '" + t.colour + "' is also a landmark's colour");
  for (const FoodSource& f : sources_)
  {
    // A robot making for food would take the target for it.
    if (f.cell == t.cell || f.colour == t.colour)
      throw std::invalid_argument("target at " + cellText(t.cell) + ": a food source has its " +
                                  (f.cell == t.cell ? "cell" : "colour '" + t.colour + "'"));
  }
  target_ = t;
}

void World::addSource(const FoodSource& s)
{
  const std::string what = "food source '" + s.colour + "' at " + cellText(s.cell);
  if (sources_.size() >= static_cast<size_t>(kMaxFoodSources))
    throw std::invalid_argument(what + ": a world holds at most " + std::to_string(kMaxFoodSources) + " food sources");
  const std::string bad = colourError(s.colour);
  if (!bad.empty())
    throw std::invalid_argument(what + ": " + bad);
  checkInside(s.cell, "food source '" + s.colour + "' at");
  if (s.amount < 1 || s.amount > kMaxFoodAmount)
    throw std::invalid_argument(what + ": amount " + std::to_string(s.amount) + " is outside 1.." +
                                std::to_string(kMaxFoodAmount));
  if (blocksMovement(s.cell))
    throw std::invalid_argument(what + " is on an occupied cell");
  if (home_.cell == s.cell)
    throw std::invalid_argument(what + " is on home");
  if (colours_.count(s.colour))
    throw std::invalid_argument(what + ": the colour is also a landmark's");
  if (s.colour == home_.nest_colour)
    throw std::invalid_argument(what + ": the colour is the nest's");
  // Robots make for one colour of food: every source is of the first one's.
  if (!sources_.empty() && s.colour != sources_.front().colour)
    throw std::invalid_argument(what + ": the colour differs from the first source's ('" + sources_.front().colour +
                                "'); a colony's food is of one colour");
  if (target_ && target_->colour == s.colour)
    throw std::invalid_argument(what + ": the colour is the target's");
  sources_.push_back(s);
  ++live_sources_;
}

bool World::takeUnit(size_t index)
{
  FoodSource& f = sources_.at(index);
  if (f.amount < 1)
    return false;
  if (--f.amount == 0)
    --live_sources_;
  return true;
}

void World::setHome(const Home& h)
{
  checkInside(h.cell, "home at");
  if (blocksMovement(h.cell))
    throw std::invalid_argument("home at " + cellText(h.cell) + " is on an occupied cell");
  const std::string bad = colourError(h.nest_colour);
  if (!bad.empty())
    throw std::invalid_argument("the nest's " + bad);
  if (!std::isfinite(h.heading_deg))
    throw std::invalid_argument("home heading is not a finite number");
  if (std::abs(h.heading_deg) > 360.0)
    throw std::invalid_argument("home heading " + std::to_string(h.heading_deg) + " is outside -360..360");
  home_ = h;
}

std::vector<uint8_t> World::reachableFrom(Cell from) const
{
  std::vector<uint8_t> seen(obstacle_.size(), 0);
  if (!inside(from) || blocksMovement(from))
    return seen;
  // A scanline fill: each seed's run of open cells in its row is filled at once, and the open
  // runs next to it in the rows above and below become seeds. The target and the food sources are
  // the cells that block movement without blocking sight: they are closed up front so that they are
  // never entered.
  std::vector<uint8_t> closed(sight_);
  if (target_)
    closed[cellIndex(target_->cell)] = 1;
  for (const FoodSource& f : sources_)
  {
    if (f.amount > 0)
      closed[cellIndex(f.cell)] = 1;
  }
  const bool torus = topology_ == Topology::Torus;
  const int w = width_;
  std::vector<uint32_t> seeds{static_cast<uint32_t>(cellIndex(from))};
  // Fills cells [a, b) of row y and seeds each open run next to them.
  auto fill = [&](int y, int a, int b)
  {
    if (a >= b)
      return;
    const size_t first = static_cast<size_t>(y) * w;
    std::fill(&closed[first + a], &closed[first + b - 1] + 1, uint8_t{1});
    std::fill(&seen[first + a], &seen[first + b - 1] + 1, uint8_t{1});
    for (int ny : {y - 1, y + 1})
    {
      if (torus)
        ny = wrapCoordinate(ny, height_);
      else if (ny < 0 || ny >= height_)
        continue;
      const uint8_t* next = &closed[static_cast<size_t>(ny) * w];
      bool open_before = false;
      for (int x = a; x < b; ++x)
      {
        const bool open = !next[x];
        if (open && !open_before)
          seeds.push_back(static_cast<uint32_t>(static_cast<size_t>(ny) * w + x));
        open_before = open;
      }
    }
  };
  while (!seeds.empty())
  {
    const uint32_t k = seeds.back();
    seeds.pop_back();
    if (closed[k])
      continue;
    const int y = static_cast<int>(k / static_cast<uint32_t>(w)), x = static_cast<int>(k) - y * w;
    uint8_t* row = &closed[static_cast<size_t>(y) * w];
    // The run [x0, x0 + len), wrapping on a torus (a lap at most).
    int x0 = x, len = 1;
    if (!torus)
    {
      while (x0 > 0 && !row[x0 - 1])
        --x0;
      while (x0 + len < w && !row[x0 + len])
        ++len;
    }
    else
    {
      while (len < w && !row[wrapCoordinate(x0 - 1, w)])
      {
        x0 = wrapCoordinate(x0 - 1, w);
        ++len;
      }
      while (len < w && !row[wrapCoordinate(x0 + len, w)])
        ++len;
    }
    // As one or two plain runs of the row: [x0, end) and, across the seam, [0, rest).
    const int end = std::min(x0 + len, w), rest = x0 + len - end;
    fill(y, x0, end);
    fill(y, 0, rest);
  }
  return seen;
}

}  // namespace core
}  // namespace lm_nav
