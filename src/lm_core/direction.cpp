#include "lm_nav/core/direction.h"

#include <cmath>
#include <stdexcept>

namespace lm_nav
{
namespace core
{
bool inFieldOfView(double bearing_deg)
{
  return bearing_deg >= 0.0 && bearing_deg <= kFieldOfViewDeg;
}

Direction directionFromBearing(double bearing_deg)
{
  if (!inFieldOfView(bearing_deg))
  {
    throw std::out_of_range("bearing " + std::to_string(bearing_deg) + " is outside the field of view 0..180");
  }
  const double deg = std::floor(bearing_deg + 0.5);  // round half up
  if (deg <= 22.0)
    return Direction::R;
  if (deg <= 67.0)
    return Direction::FR;
  if (deg <= 122.0)
    return Direction::F;
  if (deg <= 167.0)
    return Direction::FL;
  return Direction::L;
}

const char* toString(Direction d)
{
  switch (d)
  {
    case Direction::R:
      return "R";
    case Direction::FR:
      return "FR";
    case Direction::F:
      return "F";
    case Direction::FL:
      return "FL";
    case Direction::L:
      return "L";
  }
  return "?";
}

std::optional<Direction> parseDirection(const std::string& s)
{
  for (Direction d : {Direction::R, Direction::FR, Direction::F, Direction::FL, Direction::L})
  {
    if (s == toString(d))
      return d;
  }
  return std::nullopt;
}

double normalizeDeg(double a)
{
  a = std::fmod(a, 360.0);
  if (a <= -180.0)
    a += 360.0;
  else if (a > 180.0)
    a -= 360.0;
  return a;
}

double bearingTo(double dx, double dy, double heading_deg)
{
  const double angle = std::atan2(dy, dx) * 180.0 / M_PI;
  return normalizeDeg(90.0 + angle - heading_deg);
}

}  // namespace core
}  // namespace lm_nav
