#include "lm_nav/lab/generator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>
#include <stdexcept>

#include "lm_nav/core/param_text.h"
#include "lm_nav/core/sensors.h"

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

/// Marks every cell that sees landmark `lm` into `covered`.
void markCoverage(const World& w, const Landmark& lm, double range, bool occlusion, std::vector<uint8_t>& covered)
{
  const int r = static_cast<int>(std::ceil(range));
  for (int dy = -r; dy <= r; ++dy)
  {
    for (int dx = -r; dx <= r; ++dx)
    {
      if (dx * dx + dy * dy > range * range)
        continue;
      auto c = w.wrap(Cell{lm.cell.x + dx, lm.cell.y + dy});
      if (!c)
        continue;
      const size_t i = static_cast<size_t>(c->y) * w.width() + c->x;
      if (covered[i])
        continue;
      if (!occlusion || lineOfSight(w, c->x + 0.5, c->y + 0.5, lm.cell.x + 0.5, lm.cell.y + 0.5))
        covered[i] = 1;
    }
  }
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
    dx = ((dx % w.width()) + w.width()) % w.width();
    dy = ((dy % w.height()) + w.height()) % w.height();
  }
  return dx >= 0 && dy >= 0 && dx < b.w && dy < b.h;
}

/// Indices of the blocks crossed by the line of sight between two cell centres.
std::set<size_t> blocksOnSegment(const World& w, Cell a, Cell b)
{
  std::set<size_t> hit;
  const std::vector<ObstacleBlock>& blocks = w.obstacleBlocks();
  for (Cell c : cellsBetween(w, a.x + 0.5, a.y + 0.5, b.x + 0.5, b.y + 0.5))
  {
    if (!w.isObstacle(c))
      continue;
    for (size_t i = 0; i < blocks.size(); ++i)
    {
      if (blockContains(w, blocks[i], c))
        hit.insert(i);
    }
  }
  return hit;
}

/// Indices of the blocks that hold one of the 8 neighbours of `c`.
std::set<size_t> blocksNear(const World& w, Cell c)
{
  std::set<size_t> hit;
  const std::vector<ObstacleBlock>& blocks = w.obstacleBlocks();
  for (int dy = -1; dy <= 1; ++dy)
  {
    for (int dx = -1; dx <= 1; ++dx)
    {
      auto n = w.wrap(Cell{c.x + dx, c.y + dy});
      if (!n || !w.isObstacle(*n))
        continue;
      for (size_t i = 0; i < blocks.size(); ++i)
      {
        if (blockContains(w, blocks[i], *n))
          hit.insert(i);
      }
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
  for (Cell c : w.blockCells(b))
  {
    double dx, dy;
    w.displacement(home.x, home.y, c.x, c.y, dx, dy);
    if (std::fabs(dx) <= clearance && std::fabs(dy) <= clearance)
      return true;
  }
  return false;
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
      for (Cell c : w.blockCells(b))
        clear = clear && w.landmarkAt(c) < 0 && !(w.target() && w.target()->cell == c);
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
  std::vector<uint8_t> mask(static_cast<size_t>(p.width) * p.height, 0);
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
    const std::vector<Cell> bc = w.blockCells(b);
    if (bc.empty() || nearHome(w, b, p.home_clearance))
      continue;
    blocks.push_back(b);
    for (Cell c : bc)
    {
      uint8_t& m = mask[static_cast<size_t>(c.y) * p.width + c.x];
      cells += m == 0;
      m = 1;
    }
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
  if (!(view_range > 0.0))
    throw std::invalid_argument(paramError("view_range", view_range, "must be > 0"));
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
  if (max_extra_landmarks < 0)
    throw std::invalid_argument(paramError("max_extra_landmarks", max_extra_landmarks, "must be >= 0"));
  if (!(obstacle_density >= 0.0 && obstacle_density <= 1.0))
    throw std::invalid_argument(paramError("obstacle_density", obstacle_density, "must be in [0, 1]"));
  if (block_min < 1)
    throw std::invalid_argument(paramError("block_min", block_min, "must be >= 1"));
  if (block_max < block_min)
    throw std::invalid_argument(paramError("block_max", block_max, "must be >= block_min"));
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
  std::vector<uint8_t> covered(static_cast<size_t>(w.width()) * w.height(), 0);
  for (const Landmark& lm : w.landmarks())
    markCoverage(w, lm, view_range, occlusion, covered);
  std::vector<Cell> out;
  for (int y = 0; y < w.height(); ++y)
  {
    for (int x = 0; x < w.width(); ++x)
    {
      const Cell c{x, y};
      if (!covered[static_cast<size_t>(y) * w.width() + x] && w.isFree(c))
        out.push_back(c);
    }
  }
  return out;
}

World generateWorld(const GeneratorParams& p, Rng& rng)
{
  p.validate();
  World w(p.width, p.height, p.topology);
  Home home;
  const std::vector<Cell> lattice = latticeCells(p);
  if (p.home)
  {
    home.cell = *p.home;
  }
  else
  {
    // A random home, never on a lattice point (that landmark would be missing).
    do
    {
      home.cell = Cell{rng.uniformInt(0, p.width - 1), rng.uniformInt(0, p.height - 1)};
    } while (p.layout == LandmarkLayout::Regular &&
             std::find(lattice.begin(), lattice.end(), home.cell) != lattice.end());
  }
  home.heading_deg = p.home_heading_deg;
  w.setHome(home);
  if (p.obstacles && p.obstacle_density > 0.0)
    placeObstacles(w, p, rng);

  if (p.layout == LandmarkLayout::Regular)
  {
    // The lattice stays regular: blocks on a lattice point give way.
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
  else
  {
    const int count = p.irregular_count > 0 ? p.irregular_count : static_cast<int>(lattice.size());
    for (int placed = 0, tries = 0; placed < count && tries < 100 * count + 1000; ++tries)
    {
      const Cell c{rng.uniformInt(0, p.width - 1), rng.uniformInt(0, p.height - 1)};
      if (!canHoldLandmark(w, c))
        continue;
      addLandmarkAt(w, c);
      ++placed;
    }
  }

  // Repair until every free cell sees a landmark. Adding a landmark can shadow cells that were
  // covered, so coverage is recomputed after every round.
  int extra = 0;
  for (int round = 0;; ++round)
  {
    const std::vector<Cell> uncovered = uncoveredCells(w, p.view_range, p.occlusion);
    if (uncovered.empty())
      break;
    if (round > 200)
      throw std::invalid_argument(
          paramError("view_range", p.view_range,
                     "impossible coverage: " + std::to_string(uncovered.size()) + " cells still see no landmark"));
    std::vector<uint8_t> handled(static_cast<size_t>(p.width) * p.height, 0);
    std::set<size_t> drop;
    for (Cell u : uncovered)
    {
      if (handled[static_cast<size_t>(u.y) * p.width + u.x])
        continue;
      bool fixed = false;
      if (p.layout == LandmarkLayout::Irregular && extra < p.max_extra_landmarks)
      {
        const int r = std::max(1, static_cast<int>(p.view_range / 2));
        for (int t = 0; t < 60 && !fixed; ++t)
        {
          auto c = w.wrap(Cell{u.x + rng.uniformInt(-r, r), u.y + rng.uniformInt(-r, r)});
          if (!c || *c == u || !canHoldLandmark(w, *c) || distanceBetween(w, u, *c) > p.view_range)
            continue;
          if (p.occlusion && !lineOfSight(w, u.x + 0.5, u.y + 0.5, c->x + 0.5, c->y + 0.5))
            continue;
          addLandmarkAt(w, *c);
          ++extra;
          std::vector<uint8_t> now(handled.size(), 0);
          markCoverage(w, w.landmarks().back(), p.view_range, p.occlusion, now);
          for (size_t i = 0; i < now.size(); ++i)
            handled[i] |= now[i];
          fixed = true;
        }
      }
      if (fixed)
        continue;
      // Drop the blocks that shadow u from its nearest landmark in range.
      const Landmark* best = nullptr;
      double best_d = p.view_range;
      for (const Landmark& lm : w.landmarks())
      {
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
        const std::set<size_t> around = blocksNear(w, u);
        if (!around.empty())
        {
          drop.insert(around.begin(), around.end());
          continue;
        }
      }
      if (!best)
      {
        if (p.layout == LandmarkLayout::Irregular)
          throw std::invalid_argument(paramError("max_extra_landmarks", p.max_extra_landmarks,
                                                 "impossible coverage: cell (" + std::to_string(u.x) + ", " +
                                                     std::to_string(u.y) + ") has no landmark within view_range"));
        throw std::invalid_argument(paramError("spacing", p.spacing,
                                               "impossible coverage: cell (" + std::to_string(u.x) + ", " +
                                                   std::to_string(u.y) + ") has no landmark within view_range"));
      }
      const std::set<size_t> hit = blocksOnSegment(w, u, best->cell);
      if (hit.empty())
      {
        // Shadowed by another landmark only: nothing to drop; an irregular world adds one above,
        // a lattice cannot change.
        throw std::invalid_argument(paramError("spacing", p.spacing,
                                               "impossible coverage: cell (" + std::to_string(u.x) + ", " +
                                                   std::to_string(u.y) + ") is shadowed by landmarks"));
      }
      drop.insert(hit.begin(), hit.end());
    }
    // Moving the shadowing blocks keeps the obstacle density; after a few rounds that did not
    // settle, dropping them guarantees an end.
    if (!drop.empty() && round < kMoveRounds)
      relocateBlocks(w, drop, p, rng);
    else if (!drop.empty())
      dropBlocks(w, drop);
  }

  // The target goes last, on a free cell reachable from home, so home and target stay connected.
  const std::vector<uint8_t> reach = w.reachableFrom(w.home().cell);
  std::vector<Cell> candidates;
  for (int y = 0; y < p.height; ++y)
  {
    for (int x = 0; x < p.width; ++x)
    {
      const Cell c{x, y};
      if (!reach[static_cast<size_t>(y) * p.width + x] || c == w.home().cell)
        continue;
      const double d = distanceBetween(w, w.home().cell, c);
      if (d >= p.target_min_distance && d <= p.target_max_distance)
        candidates.push_back(c);
    }
  }
  if (candidates.empty())
    throw std::runtime_error(
        "no free cell reachable from home lies between target_min_distance = " + std::to_string(p.target_min_distance) +
        " and target_max_distance = " + std::to_string(p.target_max_distance));
  w.setTarget(Target{p.target_colour, candidates[static_cast<size_t>(rng.uniformInt(0, candidates.size() - 1))]});
  return w;
}

}  // namespace core
}  // namespace lm_nav
