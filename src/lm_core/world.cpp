#include "lm_nav/core/world.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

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
    throw std::invalid_argument("parameter 'width' = " + std::to_string(width) + ": must be >= 1");
  if (height < 1)
    throw std::invalid_argument("parameter 'height' = " + std::to_string(height) + ": must be >= 1");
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
          grid[cellIndex(c)] = 1;
        });
  }
  // Obstacles never cover a landmark (refused above), so sight is obstacle | landmark.
  sight_ = grid;
  for (const Landmark& lm : landmarks_)
    sight_[cellIndex(lm.cell)] = 1;
  obstacle_.swap(grid);
  blocks_ = blocks;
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
  checkInside(lm.cell, "landmark '" + lm.colour + "' at");
  if (lm.colour.empty())
    throw std::invalid_argument("landmark at " + cellText(lm.cell) + " has an empty colour");
  for (const Landmark& other : landmarks_)
  {
    if (other.colour == lm.colour)
      throw std::invalid_argument("duplicate landmark colour '" + lm.colour + "'");
  }
  if (blocksMovement(lm.cell))
    throw std::invalid_argument("landmark '" + lm.colour + "' at " + cellText(lm.cell) + " is on an occupied cell");
  if (home_.cell == lm.cell)
    throw std::invalid_argument("landmark '" + lm.colour + "' at " + cellText(lm.cell) + " is on home");
  if (target_ && lm.colour == target_->colour)
    throw std::invalid_argument("landmark colour '" + lm.colour + "' is the target's colour");
  if (lm.colour == home_.nest_colour)
    throw std::invalid_argument("landmark colour '" + lm.colour + "' is the nest's colour");
  landmark_index_[cellIndex(lm.cell)] = static_cast<int>(landmarks_.size());
  sight_[cellIndex(lm.cell)] = 1;
  landmarks_.push_back(lm);
}

void World::setTarget(const Target& t)
{
  checkInside(t.cell, "target at");
  if (t.colour.empty())
    throw std::invalid_argument("the target has an empty colour");
  if (blocksSight(t.cell))
    throw std::invalid_argument("target at " + cellText(t.cell) + " is on an obstacle or a landmark");
  if (home_.cell == t.cell)
    throw std::invalid_argument("target at " + cellText(t.cell) + " is on home");
  for (const Landmark& lm : landmarks_)
  {
    if (lm.colour == t.colour)
      throw std::invalid_argument("target colour '" + t.colour + "' is also a landmark's colour");
  }
  target_ = t;
}

void World::setHome(const Home& h)
{
  checkInside(h.cell, "home at");
  if (blocksMovement(h.cell))
    throw std::invalid_argument("home at " + cellText(h.cell) + " is on an occupied cell");
  if (!std::isfinite(h.heading_deg))
    throw std::invalid_argument("home heading is not a finite number");
  home_ = h;
}

std::vector<uint8_t> World::reachableFrom(Cell from) const
{
  std::vector<uint8_t> seen(obstacle_.size(), 0);
  if (!inside(from) || blocksMovement(from))
    return seen;
  // Breadth first over cell indices; the queue is the visit order itself. The target is the one
  // cell that blocks movement without blocking sight: it is marked seen up front so that it is
  // never entered.
  std::vector<uint32_t> queue;
  queue.reserve(obstacle_.size());
  const size_t start = cellIndex(from);
  std::vector<uint8_t> closed(sight_);
  if (target_)
    closed[cellIndex(target_->cell)] = 1;
  const bool torus = topology_ == Topology::Torus;
  const uint32_t w = static_cast<uint32_t>(width_), h = static_cast<uint32_t>(height_);
  auto visit = [&](uint32_t k)
  {
    if (!closed[k])
    {
      closed[k] = 1;
      seen[k] = 1;
      queue.push_back(k);
    }
  };
  visit(static_cast<uint32_t>(start));
  for (size_t head = 0; head < queue.size(); ++head)
  {
    const uint32_t k = queue[head];
    const uint32_t x = k % w, row = k - x;
    if (x + 1 < w)
      visit(k + 1);
    else if (torus)
      visit(row);
    if (x > 0)
      visit(k - 1);
    else if (torus)
      visit(row + w - 1);
    if (k + w < w * h)
      visit(k + w);
    else if (torus)
      visit(x);
    if (k >= w)
      visit(k - w);
    else if (torus)
      visit((h - 1) * w + x);
  }
  return seen;
}

}  // namespace core
}  // namespace lm_nav
