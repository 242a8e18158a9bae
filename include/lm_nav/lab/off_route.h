// How far the followers strayed from the scout's path and how long they were out of sight of its
// landmarks: judge's measurements, like success and the search split, that do not depend on which
// behaviour drove a tick (the follower never sees them).
#ifndef LM_NAV_LAB_OFF_ROUTE_H
#define LM_NAV_LAB_OFF_ROUTE_H

#include <cstddef>
#include <vector>

#include "lm_nav/core/route.h"
#include "lm_nav/core/sensors.h"
#include "lm_nav/core/world.h"

namespace lm_nav
{
namespace lab
{
/// A tick is off the route when the robot's cell is more than this many cells (Chebyshev, across
/// the seam on a torus) from every cell of the scout's outbound path: a bypass passes its landmark
/// 3 cells off, MoveTo stops 2 cells from it.
constexpr int kOffRouteCells = 5;

/// The cells within `radius` of some cell of a route: built once for a scout's path, then asked of
/// every follower that ran on it.
class RouteCorridor
{
public:
  /// Throws std::invalid_argument when `radius` is negative.
  RouteCorridor(const core::World& world, const std::vector<core::Pose>& route, int radius = kOffRouteCells);
  /// How many of the poses `poses[0 .. ticks-1]` (as runMission records them: the pose at which
  /// each tick was observed, so the pose after the last action is not counted, as `ticks` counts
  /// actions) lie outside the corridor. Throws std::invalid_argument when `poses` has fewer than
  /// `ticks` poses.
  int offTicks(const std::vector<core::Pose>& poses, size_t ticks) const;

private:
  const core::World& world_;
  std::vector<char> near_;  ///< per cell, row by row: within the corridor
};

/// The landmarks a route's records name, to count the ticks in which a robot had none of them in
/// view (range, field of view and line of sight as the sensors see, without their noise). Replay
/// without slip and with the full budget is as blind as the scout was: what the world and the
/// scout's walk leave for the lost share of a follower that searches whenever no record's landmark
/// is in view, as the method's does.
class RouteLandmarks
{
public:
  /// Throws std::invalid_argument when a record's colour is no landmark of `world`.
  RouteLandmarks(const core::World& world, const core::SensorParams& sensors, const core::PackedRoute& route);
  /// How many of the poses `poses[0 .. ticks-1]` (as RouteCorridor::offTicks counts them) had no
  /// landmark of the route in view; every one of them for an empty route. Throws
  /// std::invalid_argument when `poses` has fewer than `ticks` poses.
  int blindTicks(const std::vector<core::Pose>& poses, size_t ticks) const;

private:
  const core::World& world_;
  core::SensorParams sensors_;
  std::vector<core::Cell> cells_;  ///< one per colour the records name
};

/// RouteCorridor(world, route, radius).offTicks(poses, ticks), for a single follower.
int offRouteTicks(const core::World& world, const std::vector<core::Pose>& route, const std::vector<core::Pose>& poses,
                  size_t ticks, int radius = kOffRouteCells);

}  // namespace lab
}  // namespace lm_nav

#endif  // LM_NAV_LAB_OFF_ROUTE_H
