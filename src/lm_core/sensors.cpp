#include "lm_nav/core/sensors.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace lm_nav
{
namespace core
{
namespace
{
constexpr double kDegToRad = M_PI / 180.0;

/// A squared distance clearly beyond the range, with a margin for rounding: such objects are out
/// of range whatever hypot says, so they need no further test.
bool clearlyOutOfRange(double d2, double range)
{
  return d2 > range * range * (1.0 + 1e-9) + 1e-9;
}

/// clearlyOutOfRange() for the centre of `object` seen from `pose`.
bool clearlyOutOfRange(const World& world, const Pose& pose, Cell object, double range)
{
  double dx, dy;
  world.displacement(pose.x, pose.y, object.x + 0.5, object.y + 0.5, dx, dy);
  return clearlyOutOfRange(dx * dx + dy * dy, range);
}

std::string paramError(const std::string& name, double value, const std::string& rule)
{
  std::ostringstream os;
  os << "parameter '" << name << "' = " << value << ": " << rule;
  return os.str();
}

/// Calls fn(cell) for every cell the segment enters after its start cell, up to and including the
/// end cell (cells unwrapped); stops early when fn returns false. Returns false if stopped.
template <typename Fn>
bool walkSegment(double ax, double ay, double bx, double by, Fn fn)
{
  int cx = static_cast<int>(std::floor(ax));
  int cy = static_cast<int>(std::floor(ay));
  const int ex = static_cast<int>(std::floor(bx));
  const int ey = static_cast<int>(std::floor(by));
  const double dx = bx - ax;
  const double dy = by - ay;
  const int step_x = dx > 0 ? 1 : -1;
  const int step_y = dy > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  const double delta_x = dx != 0.0 ? 1.0 / std::fabs(dx) : inf;
  const double delta_y = dy != 0.0 ? 1.0 / std::fabs(dy) : inf;
  double t_x = dx != 0.0 ? (step_x > 0 ? (cx + 1 - ax) : (ax - cx)) * delta_x : inf;
  double t_y = dy != 0.0 ? (step_y > 0 ? (cy + 1 - ay) : (ay - cy)) * delta_y : inf;
  // Bounded by the Manhattan distance in cells: guards against rounding at the far end.
  int remaining = std::abs(ex - cx) + std::abs(ey - cy);
  while (remaining-- > 0 && (cx != ex || cy != ey))
  {
    if (t_x < t_y)
    {
      cx += step_x;
      t_x += delta_x;
    }
    else
    {
      cy += step_y;
      t_y += delta_y;
    }
    if (!fn(Cell{cx, cy}))
      return false;
  }
  return true;
}
}  // namespace

Pose poseAt(Cell c, double heading_deg)
{
  return Pose{c.x + 0.5, c.y + 0.5, heading_deg};
}

void KinematicsParams::validate() const
{
  if (!(turn_step_deg > 0.0 && turn_step_deg <= 180.0))
    throw std::invalid_argument(paramError("turn_step", turn_step_deg, "must be in (0, 180]"));
  if (!(step_length > 0.0 && step_length <= 1.0))
    throw std::invalid_argument(paramError("step_length", step_length, "must be in (0, 1]"));
}

bool applyAction(const World& world, Pose& pose, Action action, const KinematicsParams& params)
{
  switch (action)
  {
    case Action::Stop:
      return false;
    case Action::GoLeft:
      pose.heading_deg = std::fmod(pose.heading_deg + params.turn_step_deg + 360.0, 360.0);
      return false;
    case Action::GoRight:
      pose.heading_deg = std::fmod(pose.heading_deg - params.turn_step_deg + 360.0, 360.0);
      return false;
    case Action::GoFwd:
    case Action::GoBack:
      break;
  }
  const double sign = action == Action::GoFwd ? 1.0 : -1.0;
  const double h = pose.heading_deg * kDegToRad;
  const double nx = pose.x + sign * params.step_length * std::cos(h);
  const double ny = pose.y + sign * params.step_length * std::sin(h);
  const bool clear = walkSegment(pose.x, pose.y, nx, ny,
                                 [&](Cell c)
                                 {
                                   auto w = world.wrap(c);
                                   return w && !world.blocksMovement(*w);
                                 });
  if (!clear)
    return true;
  pose.x = nx;
  pose.y = ny;
  if (world.topology() == Topology::Torus)
  {
    pose.x -= world.width() * std::floor(pose.x / world.width());
    pose.y -= world.height() * std::floor(pose.y / world.height());
  }
  return false;
}

void SensorParams::validate() const
{
  if (!(view_range > 0.0))
    throw std::invalid_argument(paramError("view_range", view_range, "must be > 0"));
  if (!(probe_near_deg >= 0.0 && probe_near_deg <= 90.0))
    throw std::invalid_argument(paramError("probe_near", probe_near_deg, "must be in [0, 90]"));
  if (!(probe_far_deg >= 0.0 && probe_far_deg <= 90.0))
    throw std::invalid_argument(paramError("probe_far", probe_far_deg, "must be in [0, 90]"));
  if (!(probe_distance > 0.0))
    throw std::invalid_argument(paramError("probe_distance", probe_distance, "must be > 0"));
  if (!(bearing_noise_deg >= 0.0))
    throw std::invalid_argument(paramError("bearing_noise", bearing_noise_deg, "must be >= 0"));
  if (!(distance_noise_pct >= 0.0))
    throw std::invalid_argument(paramError("distance_noise", distance_noise_pct, "must be >= 0"));
  if (!(colour_confusion_prob >= 0.0 && colour_confusion_prob <= 1.0))
    throw std::invalid_argument(paramError("colour_confusion", colour_confusion_prob, "must be in [0, 1]"));
}

bool lineOfSight(const World& world, double ax, double ay, double bx, double by)
{
  double dx, dy;
  world.displacement(ax, ay, bx, by, dx, dy);
  const double ex = ax + dx;
  const double ey = ay + dy;
  const Cell end = World::cellOf(ex, ey);
  const std::vector<uint8_t>& sight = world.sightMask();
  const int width = world.width(), height = world.height();
  const bool torus = world.topology() == Topology::Torus;
  // The walk's cells are unwrapped; they stay within a lap of the grid, so one add or subtract
  // wraps them (wrap() does the rare rest).
  return walkSegment(ax, ay, ex, ey,
                     [&](Cell c)
                     {
                       if (c == end)
                         return true;
                       int x = c.x, y = c.y;
                       if (torus)
                       {
                         x += x < 0 ? width : (x >= width ? -width : 0);
                         y += y < 0 ? height : (y >= height ? -height : 0);
                         if (x < 0 || y < 0 || x >= width || y >= height)
                           return !world.blocksSight(*world.wrap(c));
                       }
                       else if (x < 0 || y < 0 || x >= width || y >= height)
                       {
                         return true;
                       }
                       return sight[world.cellIndex(Cell{x, y})] == 0;
                     });
}

void appendSegmentCells(double ax, double ay, double bx, double by, std::vector<Cell>& out)
{
  const Cell end = World::cellOf(bx, by);
  walkSegment(ax, ay, bx, by,
              [&](Cell c)
              {
                if (c != end)
                  out.push_back(c);
                return true;
              });
}

std::vector<Cell> segmentCells(double ax, double ay, double bx, double by)
{
  std::vector<Cell> cells;
  appendSegmentCells(ax, ay, bx, by, cells);
  return cells;
}

std::vector<Cell> cellsBetween(const World& world, double ax, double ay, double bx, double by)
{
  double dx, dy;
  world.displacement(ax, ay, bx, by, dx, dy);
  std::vector<Cell> cells;
  for (Cell c : segmentCells(ax, ay, ax + dx, ay + dy))
  {
    if (auto w = world.wrap(c))
      cells.push_back(*w);
  }
  return cells;
}

Sighting sight(const World& world, const Pose& pose, Cell object, const SensorParams& params)
{
  Sighting s;
  const double ox = object.x + 0.5;
  const double oy = object.y + 0.5;
  double dx, dy;
  world.displacement(pose.x, pose.y, ox, oy, dx, dy);
  // Most objects are far off: they are rejected without hypot; the rest get the exact test below.
  const double d2 = dx * dx + dy * dy;
  if (clearlyOutOfRange(d2, params.view_range))
  {
    s.distance = std::sqrt(d2);
    return s;
  }
  s.distance = std::hypot(dx, dy);
  if (s.distance > params.view_range)
    return s;
  if (s.distance < 1e-9)
  {
    // Standing on the object (the nest): it is simply here.
    s.bearing_deg = 90.0;
    s.visible = true;
    return s;
  }
  s.bearing_deg = bearingTo(dx, dy, pose.heading_deg);
  if (!inFieldOfView(s.bearing_deg))
    return s;
  if (params.occlusion && !lineOfSight(world, pose.x, pose.y, ox, oy))
    return s;
  s.visible = true;
  return s;
}

void ProbeDirections::aim(double heading, const SensorParams& params)
{
  if (heading == heading_deg)
    return;
  heading_deg = heading;
  const double offsets[4] = {params.probe_near_deg, params.probe_far_deg, -params.probe_near_deg,
                             -params.probe_far_deg};
  for (int k = 0; k < 4; ++k)
  {
    const double a = (heading + offsets[k]) * kDegToRad;
    cos_[k] = std::cos(a);
    sin_[k] = std::sin(a);
  }
}

std::pair<bool, bool> obstacleProbes(const World& world, const Pose& pose, const SensorParams& params,
                                     ProbeDirections& directions)
{
  directions.aim(pose.heading_deg, params);
  auto blocked = [&](int k)
  {
    auto w = world.wrap(directions.probeCell(pose, params.probe_distance, k));
    return !w || world.blocksMovement(*w);
  };
  const bool left = blocked(0) || blocked(1);
  const bool right = blocked(2) || blocked(3);
  return {left, right};
}

std::pair<bool, bool> obstacleProbes(const World& world, const Pose& pose, const SensorParams& params)
{
  ProbeDirections directions;
  return obstacleProbes(world, pose, params, directions);
}

std::vector<uint32_t> landmarksNear(const World& world, double x, double y, double radius, double range)
{
  const double reach = range + radius + 0.05;  // the rest is a margin for rounding
  std::vector<uint32_t> near;
  const std::vector<Landmark>& lms = world.landmarks();
  for (size_t i = 0; i < lms.size(); ++i)
  {
    double dx, dy;
    world.displacement(x, y, lms[i].cell.x + 0.5, lms[i].cell.y + 0.5, dx, dy);
    if (dx * dx + dy * dy <= reach * reach)
      near.push_back(static_cast<uint32_t>(i));
  }
  return near;
}

namespace
{
/// observe() over `count` landmarks, the n-th being landmark index_of(n).
template <typename IndexOf>
Observation observeWith(const World& world, const Pose& pose, bool bump, int tick, const SensorParams& params, Rng& rng,
                        ProbeDirections& directions, size_t count, IndexOf index_of)
{
  Observation obs;
  obs.tick = tick;
  const bool noisy = params.bearing_noise_deg > 0.0 || params.distance_noise_pct > 0.0;
  auto report = [&](const std::string& colour, const Sighting& s)
  {
    SeenObject o;
    o.colour = colour;
    o.bearing_deg = s.bearing_deg;
    double dist = s.distance;
    if (noisy)
    {
      if (params.bearing_noise_deg > 0.0)
        o.bearing_deg = std::clamp(s.bearing_deg + rng.normal(0.0, params.bearing_noise_deg), 0.0, kFieldOfViewDeg);
      if (params.distance_noise_pct > 0.0)
        dist = std::max(0.0, dist * (1.0 + rng.normal(0.0, params.distance_noise_pct / 100.0)));
    }
    o.direction = directionFromBearing(o.bearing_deg);
    o.distance = std::round(dist);  // the locator only gives a rough distance
    return o;
  };

  const std::vector<Landmark>& lms = world.landmarks();
  obs.landmarks.reserve(8);
  for (size_t n = 0; n < count; ++n)
  {
    const size_t i = index_of(n);
    if (clearlyOutOfRange(world, pose, lms[i].cell, params.view_range))
      continue;
    const Sighting s = sight(world, pose, lms[i].cell, params);
    if (!s.visible)
      continue;
    SeenObject o = report(lms[i].colour, s);
    if (params.colour_confusion_prob > 0.0 && lms.size() > 1 && rng.bernoulli(params.colour_confusion_prob))
    {
      // Mistaken for another landmark, never for itself.
      const int k = rng.uniformInt(0, static_cast<int>(lms.size()) - 2);
      o.colour = lms[static_cast<size_t>(k) >= i ? k + 1 : k].colour;
    }
    obs.landmarks.push_back(o);
  }
  if (world.target())
  {
    const Sighting s = sight(world, pose, world.target()->cell, params);
    if (s.visible)
      obs.objects.push_back(report(world.target()->colour, s));
  }
  const Sighting nest = sight(world, pose, world.home().cell, params);
  if (nest.visible)
    obs.objects.push_back(report(world.home().nest_colour, nest));

  const auto probes = obstacleProbes(world, pose, params, directions);
  obs.obstacle_left = probes.first || bump;
  obs.obstacle_right = probes.second || bump;
  obs.bump = bump;
  return obs;
}
}  // namespace

Observation observe(const World& world, const Pose& pose, bool bump, int tick, const SensorParams& params, Rng& rng)
{
  ProbeDirections directions;
  return observeWith(world, pose, bump, tick, params, rng, directions, world.landmarks().size(),
                     [](size_t n) { return n; });
}

Observation observeAmong(const World& world, const Pose& pose, bool bump, int tick, const SensorParams& params,
                         Rng& rng, ProbeDirections& directions, const uint32_t* near, size_t count)
{
  return observeWith(world, pose, bump, tick, params, rng, directions, count,
                     [near](size_t n) { return size_t{near[n]}; });
}

}  // namespace core
}  // namespace lm_nav
