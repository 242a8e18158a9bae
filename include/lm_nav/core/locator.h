// The locator's report as something a robot can be given in place of the simulator's truth: the
// seam where a camera (lm_nav_vision: an image rendered from the pose, landmarks detected in it)
// replaces exact geometry. The core knows only the interface and the camera's plain settings; it
// stays free of OpenCV.
#ifndef LM_NAV_CORE_LOCATOR_H
#define LM_NAV_CORE_LOCATOR_H

#include <functional>
#include <memory>

#include "lm_nav/core/observation.h"
#include "lm_nav/core/rng.h"
#include "lm_nav/core/world.h"

namespace lm_nav
{
namespace core
{
struct Pose;

/// How a robot sees its landmarks (method section 2: colour, bearing, rough distance).
enum class Sensing
{
  Truth,  ///< the simulator's geometry: exact colour, bearing and distance (with optional noise)
  Camera  ///< a panoramic image of the forward field and a landmark detector on it
};
const char* toString(Sensing s);

/// A forward camera over the locator's 180-degree field: a cylindrical projection, image column
/// linear in bearing (column 0 at bearing 180, the left edge). Sizes in cells.
struct CameraParams
{
  /// 360 columns: half a degree each, so Table 1's band edges (whole degrees) fall between columns.
  int width = 360;
  /// 64 rows over a 30-degree vertical field: a landmark at the 20-cell range is 12 rows tall, so
  /// its distance from its height is within a few per cent.
  int height = 64;
  double vfov_deg = 30.0;
  double mount_height = 0.5;      ///< the camera above the floor
  double landmark_radius = 0.35;  ///< landmarks are upright cylinders at their cells' centres
  double landmark_height = 2.0;
  double object_radius = 0.35;  ///< the target and the nest, shorter cylinders of their own colours
  double object_height = 1.0;
  /// Obstacle blocks, taller than landmarks: a landmark the truth's line of sight hides is hidden
  /// in the image too.
  double obstacle_height = 2.5;
  double pixel_noise = 0.0;  ///< standard deviation of per-pixel noise, grey levels
  double blur = 0.0;         ///< Gaussian blur sigma, pixels (0: none)
  double gain = 1.0;         ///< lighting: every channel times this
  double hue_shift_deg = 0.0;
  /// Throws std::invalid_argument naming the parameter and its value.
  void validate() const;
};

/// Replaces the truth a simulator computed for one robot (landmarks and objects) with what it
/// reports. One per simulator: it may keep buffers between ticks.
class Locator
{
public:
  virtual ~Locator() = default;
  /// `obs` holds the truth (with the sensor noise of SensorParams applied); the locator replaces
  /// obs.landmarks and obs.objects and leaves the obstacle sensors and the bump alone.
  virtual void locate(const World& world, const Pose& pose, Observation& obs) = 0;
};

/// Makes a simulator's locator for its world, with a random stream of its own (image noise).
using LocatorFactory = std::function<std::unique_ptr<Locator>(const World& world, Rng rng)>;

}  // namespace core
}  // namespace lm_nav

#endif  // LM_NAV_CORE_LOCATOR_H
