// The locator, the obstacle probes and the moves as they were first written, plainly: every
// landmark looked at, hypot and atan2 for each one in range, lines of sight walked cell by cell with
// std::floor, probe and move directions computed afresh. The shortcuts of the core must give
// exactly what this gives, bit for bit and draw for draw.
#ifndef LM_NAV_TEST_CORE_SENSOR_ORACLE_H
#define LM_NAV_TEST_CORE_SENSOR_ORACLE_H

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "lm_nav/core/sensors.h"

namespace lm_nav
{
namespace oracle
{
/// Calls fn(cell) for every cell the segment enters after its start cell, up to the end cell
/// (unwrapped); stops when fn returns false, and then returns false.
template <typename Fn>
bool walk(double ax, double ay, double bx, double by, Fn fn)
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
    if (!fn(core::Cell{cx, cy}))
      return false;
  }
  return true;
}

inline bool lineOfSight(const core::World& w, double ax, double ay, double bx, double by)
{
  double dx, dy;
  w.displacement(ax, ay, bx, by, dx, dy);
  const core::Cell end{static_cast<int>(std::floor(ax + dx)), static_cast<int>(std::floor(ay + dy))};
  return oracle::walk(ax, ay, ax + dx, ay + dy,
                      [&](core::Cell c)
                      {
                        if (c == end)
                          return true;
                        const auto in = w.wrap(c);
                        return !in || !w.blocksSight(*in);
                      });
}

inline core::Sighting sight(const core::World& w, const core::Pose& pose, core::Cell object,
                            const core::SensorParams& p)
{
  core::Sighting s;
  const double ox = object.x + 0.5, oy = object.y + 0.5;
  double dx, dy;
  w.displacement(pose.x, pose.y, ox, oy, dx, dy);
  s.distance = std::hypot(dx, dy);
  if (s.distance > p.view_range)
    return s;
  if (s.distance < 1e-9)
  {
    s.bearing_deg = 90.0;
    s.visible = true;
    return s;
  }
  s.bearing_deg = core::bearingTo(dx, dy, pose.heading_deg);
  if (!core::inFieldOfView(s.bearing_deg))
    return s;
  s.visible = p.occlusion ? oracle::lineOfSight(w, pose.x, pose.y, ox, oy) : true;
  return s;
}

inline core::Cell cellOf(double x, double y)
{
  return core::Cell{static_cast<int>(std::floor(x)), static_cast<int>(std::floor(y))};
}

inline std::pair<bool, bool> obstacleProbes(const core::World& w, const core::Pose& pose, const core::SensorParams& p)
{
  auto blocked = [&](double offset)
  {
    const double a = (pose.heading_deg + offset) * (M_PI / 180.0);
    const auto c = w.wrap(cellOf(pose.x + p.probe_distance * std::cos(a), pose.y + p.probe_distance * std::sin(a)));
    return !c || w.blocksMovement(*c);
  };
  const bool left = blocked(p.probe_near_deg) || blocked(p.probe_far_deg);
  const bool right = blocked(-p.probe_near_deg) || blocked(-p.probe_far_deg);
  return {left, right};
}

inline core::Observation observe(const core::World& w, const core::Pose& pose, bool bump, int tick,
                                 const core::SensorParams& p, core::Rng& rng)
{
  core::Observation obs;
  obs.tick = tick;
  auto report = [&](const std::string& colour, const core::Sighting& s)
  {
    core::SeenObject o;
    o.colour = colour;
    o.bearing_deg = s.bearing_deg;
    double dist = s.distance;
    if (p.bearing_noise_deg > 0.0)
      o.bearing_deg = std::clamp(s.bearing_deg + rng.normal(0.0, p.bearing_noise_deg), 0.0, core::kFieldOfViewDeg);
    if (p.distance_noise_pct > 0.0)
      dist = std::max(0.0, dist * (1.0 + rng.normal(0.0, p.distance_noise_pct / 100.0)));
    o.direction = core::directionFromBearing(o.bearing_deg);
    o.distance = std::round(dist);
    return o;
  };
  const std::vector<core::Landmark>& lms = w.landmarks();
  for (size_t i = 0; i < lms.size(); ++i)
  {
    const core::Sighting s = oracle::sight(w, pose, lms[i].cell, p);
    if (!s.visible)
      continue;
    core::SeenObject o = report(lms[i].colour, s);
    if (p.colour_confusion_prob > 0.0 && lms.size() > 1 && rng.bernoulli(p.colour_confusion_prob))
    {
      const int k = rng.uniformInt(0, static_cast<int>(lms.size()) - 2);
      o.colour = lms[static_cast<size_t>(k) >= i ? k + 1 : k].colour;
    }
    obs.landmarks.push_back(o);
  }
  if (w.target())
  {
    const core::Sighting s = oracle::sight(w, pose, w.target()->cell, p);
    if (s.visible)
      obs.objects.push_back(report(w.target()->colour, s));
  }
  const core::Sighting nest = oracle::sight(w, pose, w.home().cell, p);
  if (nest.visible)
    obs.objects.push_back(report(w.home().nest_colour, nest));
  const auto probes = oracle::obstacleProbes(w, pose, p);
  obs.obstacle_left = probes.first || bump;
  obs.obstacle_right = probes.second || bump;
  obs.bump = bump;
  return obs;
}

/// applyAction() as it was: cos and sin of the heading computed for each move.
inline bool applyAction(const core::World& w, core::Pose& pose, core::Action a, const core::KinematicsParams& k)
{
  if (a == core::Action::Stop)
    return false;
  if (a == core::Action::GoLeft || a == core::Action::GoRight)
  {
    const double turn = a == core::Action::GoLeft ? k.turn_step_deg : -k.turn_step_deg;
    pose.heading_deg = std::fmod(pose.heading_deg + turn + 360.0, 360.0);
    return false;
  }
  const double sign = a == core::Action::GoFwd ? 1.0 : -1.0;
  const double h = pose.heading_deg * (M_PI / 180.0);
  const double nx = pose.x + sign * k.step_length * std::cos(h);
  const double ny = pose.y + sign * k.step_length * std::sin(h);
  const bool clear = oracle::walk(pose.x, pose.y, nx, ny,
                                  [&](core::Cell c)
                                  {
                                    const auto in = w.wrap(c);
                                    return in && !w.blocksMovement(*in);
                                  });
  if (!clear)
    return true;
  pose.x = nx;
  pose.y = ny;
  if (w.topology() == core::Topology::Torus)
  {
    pose.x -= w.width() * std::floor(pose.x / w.width());
    pose.y -= w.height() * std::floor(pose.y / w.height());
  }
  return false;
}

}  // namespace oracle
}  // namespace lm_nav

#endif  // LM_NAV_TEST_CORE_SENSOR_ORACLE_H
