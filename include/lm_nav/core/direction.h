// Table 1 of the method: the linguistic direction scale over the 180-degree field of view.
#ifndef LM_NAV_CORE_DIRECTION_H
#define LM_NAV_CORE_DIRECTION_H

#include <optional>
#include <string>

namespace lm_nav
{
namespace core
{
/// Bearing scale: 0 = straight right, 90 = straight ahead, 180 = straight left.
constexpr double kFieldOfViewDeg = 180.0;

enum class Direction
{
  R,   ///< right, 0-22
  FR,  ///< front-right, 23-67
  F,   ///< front, 68-122
  FL,  ///< front-left, 123-167
  L    ///< left, 168-180
};

/// True when a bearing lies in the field of view (exact value, 0 <= b <= 180).
bool inFieldOfView(double bearing_deg);

/// Table 1 band of a bearing in the field of view. The bands are integer degrees, so a
/// fractional bearing is rounded half up first (22.49 -> R, 22.5 -> FR).
/// Throws std::out_of_range for a bearing outside 0..180.
Direction directionFromBearing(double bearing_deg);

/// "R", "FR", "F", "FL", "L".
const char* toString(Direction d);

/// Inverse of toString(); empty for anything else (case-sensitive).
std::optional<Direction> parseDirection(const std::string& s);

/// Bearing (robot frame, degrees) in -180..180 of a point at displacement (dx, dy) in the world
/// frame seen from heading `heading_deg` (world frame, counter-clockwise from +x). 90 is ahead.
double bearingTo(double dx, double dy, double heading_deg);

/// Normalise an angle in degrees to (-180, 180].
double normalizeDeg(double a);

}  // namespace core
}  // namespace lm_nav

#endif  // LM_NAV_CORE_DIRECTION_H
