#include "lm_nav/lab/off_route.h"

#include <algorithm>
#include <set>
#include <stdexcept>
#include <string>

namespace lm_nav
{
namespace lab
{
using namespace core;

namespace
{
/// Both judges count ticks on the poses runMission recorded: one for each tick at least.
void requirePoses(const char* judge, const std::vector<Pose>& poses, size_t ticks)
{
  if (poses.size() < ticks)
    throw std::invalid_argument(std::string(judge) + ": " + std::to_string(poses.size()) + " poses for " +
                                std::to_string(ticks) + " ticks");
}
}  // namespace

RouteCorridor::RouteCorridor(const World& world, const std::vector<Pose>& route, int radius)
  : world_(world), near_(static_cast<size_t>(world.width()) * static_cast<size_t>(world.height()), 0)
{
  if (radius < 0)
    throw std::invalid_argument("offRouteTicks: radius " + std::to_string(radius) + " is negative");
  // The route's cells grown by `radius`: one pass over the (at most max_ticks + 1) route poses,
  // then one lookup a tick.
  const size_t w = static_cast<size_t>(world.width());
  Cell last{-1, -1};
  for (const Pose& p : route)
  {
    const Cell c = World::cellOf(p.x, p.y);
    if (c == last)
      continue;  // a turn on the spot: the same square again
    last = c;
    for (int dy = -radius; dy <= radius; ++dy)
    {
      for (int dx = -radius; dx <= radius; ++dx)
      {
        if (const auto n = world.wrap(Cell{c.x + dx, c.y + dy}))
          near_[static_cast<size_t>(n->y) * w + static_cast<size_t>(n->x)] = 1;
      }
    }
  }
}

int RouteCorridor::offTicks(const std::vector<Pose>& poses, size_t ticks) const
{
  requirePoses("offRouteTicks", poses, ticks);
  const size_t w = static_cast<size_t>(world_.width());
  int off = 0;
  for (size_t i = 0; i < ticks; ++i)
  {
    const auto c = world_.wrap(World::cellOf(poses[i].x, poses[i].y));
    if (!c || !near_[static_cast<size_t>(c->y) * w + static_cast<size_t>(c->x)])
      ++off;
  }
  return off;
}

RouteLandmarks::RouteLandmarks(const World& world, const SensorParams& sensors, const PackedRoute& route)
  : world_(world), sensors_(sensors)
{
  std::set<std::string> colours;
  for (const RouteRecord& r : route.records())
    colours.insert(r.colour);
  for (const std::string& colour : colours)
  {
    const auto& all = world.landmarks();  // colours are unique in a world
    const auto it = std::find_if(all.begin(), all.end(), [&colour](const Landmark& l) { return l.colour == colour; });
    if (it == all.end())
      throw std::invalid_argument("blindTicks: record colour '" + colour + "' is no landmark of the world");
    cells_.push_back(it->cell);
  }
}

int RouteLandmarks::blindTicks(const std::vector<Pose>& poses, size_t ticks) const
{
  requirePoses("blindTicks", poses, ticks);
  int blind = 0;
  for (size_t i = 0; i < ticks; ++i)
  {
    bool seen = false;
    for (size_t j = 0; j < cells_.size() && !seen; ++j)
      seen = sight(world_, poses[i], cells_[j], sensors_).visible;
    blind += seen ? 0 : 1;
  }
  return blind;
}

int offRouteTicks(const World& world, const std::vector<Pose>& route, const std::vector<Pose>& poses, size_t ticks,
                  int radius)
{
  return RouteCorridor(world, route, radius).offTicks(poses, ticks);
}

}  // namespace lab
}  // namespace lm_nav
