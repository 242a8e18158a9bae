// Robot kinematics and sensors: the locator, the obstacle sensors IsLF/IsRF, object detection.
#ifndef LM_NAV_CORE_SENSORS_H
#define LM_NAV_CORE_SENSORS_H

#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "lm_nav/core/observation.h"
#include "lm_nav/core/rng.h"
#include "lm_nav/core/world.h"

namespace lm_nav
{
namespace core
{
/// Continuous pose in cell units; the heading is degrees counter-clockwise from +x.
struct Pose
{
  double x = 0.5;
  double y = 0.5;
  double heading_deg = 90.0;
};

/// Pose at the centre of a cell.
Pose poseAt(Cell c, double heading_deg);

struct KinematicsParams
{
  double turn_step_deg = 45.0;  ///< goleft/goright turn by this much
  double step_length = 1.0;     ///< gofwd/goback move this far (cells)
  /// Throws std::invalid_argument naming the parameter and value.
  void validate() const;
};

class ProbeDirections;

/// Applies one action. A move whose path enters a blocked cell (or leaves a bounded grid) leaves
/// the pose unchanged and returns true (bump). On a torus the pose is wrapped into the grid.
bool applyAction(const World& world, Pose& pose, Action action, const KinematicsParams& params);
/// The same with the heading's direction kept by the caller in `directions`.
bool applyAction(const World& world, Pose& pose, Action action, const KinematicsParams& params,
                 ProbeDirections& directions);

struct SensorParams
{
  double view_range = 20.0;      ///< locator range, cells
  bool occlusion = true;         ///< obstacles and landmarks block line of sight
  double probe_near_deg = 15.0;  ///< IsLF probes at +near and +far, IsRF at -near and -far
  double probe_far_deg = 45.0;
  double probe_distance = 1.0;         ///< probes look this far ahead (cells)
  double bearing_noise_deg = 0.0;      ///< standard deviation of the bearing noise
  double distance_noise_pct = 0.0;     ///< standard deviation of the distance noise, % of the distance
  double colour_confusion_prob = 0.0;  ///< chance a landmark is reported with another landmark's colour
  /// Throws std::invalid_argument naming the parameter and value.
  void validate() const;
};

/// True when nothing that blocks sight lies strictly between the two points (the cells holding the
/// end points themselves do not count). Walks every cell the segment crosses.
bool lineOfSight(const World& world, double ax, double ay, double bx, double by);

/// The cells (wrapped) that the segment crosses strictly between its end cells, in order: the cells
/// lineOfSight() examines.
std::vector<Cell> cellsBetween(const World& world, double ax, double ay, double bx, double by);

/// The cells (not wrapped) that the segment crosses strictly between its end cells, in order. For
/// end points at cell centres they depend only on the offset between the two cells.
std::vector<Cell> segmentCells(double ax, double ay, double bx, double by);
/// As segmentCells(), appending to `out`.
void appendSegmentCells(double ax, double ay, double bx, double by, std::vector<Cell>& out);

/// Where an object lies from a pose: visibility by range, field of view and (optional) occlusion.
struct Sighting
{
  bool visible = false;
  double bearing_deg = 0.0;
  double distance = 0.0;
};
Sighting sight(const World& world, const Pose& pose, Cell object, const SensorParams& params);

/// One tick of sensing: locator (landmarks, target, nest), IsLF/IsRF (a bump sets both).
/// `rng` is used only when noise is switched on.
Observation observe(const World& world, const Pose& pose, bool bump, int tick, const SensorParams& params, Rng& rng);

/// The directions of the obstacle probes and of the heading itself for the last few headings (a
/// robot turning by 45 degrees has eight), each computed once.
class ProbeDirections
{
public:
  void aim(double heading_deg, const SensorParams& params);
  /// The cell that probe `k` (0 +near, 1 +far, 2 -near, 3 -far) of a robot at `pose` looks at, once
  /// aimed at its heading.
  Cell probeCell(const Pose& pose, double distance, int k) const
  {
    const Entry& e = entries_[current_];
    return World::cellOf(pose.x + distance * e.cos[k], pose.y + distance * e.sin[k]);
  }
  /// cos and sin of `heading_deg` (in degrees), as std::cos and std::sin give them.
  void ahead(double heading_deg, double& c, double& s)
  {
    const Entry& e = entries_[find(heading_deg)];
    c = e.cos[kAhead];
    s = e.sin[kAhead];
  }

private:
  static constexpr int kEntries = 8;
  static constexpr int kAhead = 4;
  struct Entry
  {
    double heading_deg = std::numeric_limits<double>::quiet_NaN();  ///< NaN: none yet
    bool probes = false;                                            ///< cos and sin 0..3 are set
    double cos[5] = {};                                             ///< +near, +far, -near, -far, ahead
    double sin[5] = {};
  };
  /// The entry for a heading, made (with the direction ahead only) when there is none.
  int find(double heading_deg);
  Entry entries_[kEntries];
  int current_ = 0;  ///< the entry last aimed at or found
  int next_ = 0;     ///< the entry a new heading replaces
};

/// observe() looking only at the `count` landmarks with the indices at `near` (increasing), the
/// obstacle probes from `directions` (kept by the caller for the same sensor parameters). The
/// observation is the same as observe()'s when every landmark that can be within `view_range` of
/// the pose is among them, as landmarksNear() gives them.
Observation observeAmong(const World& world, const Pose& pose, bool bump, int tick, const SensorParams& params,
                         Rng& rng, ProbeDirections& directions, const uint32_t* near, size_t count);

/// Indices (increasing) of the landmarks whose centres can be within `range` of some point within
/// `radius` of (x, y).
std::vector<uint32_t> landmarksNear(const World& world, double x, double y, double radius, double range);
/// As landmarksNear(), appending to `out`.
void appendLandmarksNear(const World& world, double x, double y, double radius, double range,
                         std::vector<uint32_t>& out);

/// The obstacle probes alone: {IsLF, IsRF}.
std::pair<bool, bool> obstacleProbes(const World& world, const Pose& pose, const SensorParams& params);
/// The same with directions kept by the caller (for the same sensor parameters).
std::pair<bool, bool> obstacleProbes(const World& world, const Pose& pose, const SensorParams& params,
                                     ProbeDirections& directions);

}  // namespace core
}  // namespace lm_nav

#endif  // LM_NAV_CORE_SENSORS_H
