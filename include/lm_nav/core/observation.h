// What a robot's own sensors give it each tick: the only input of the scout and the follower.
#ifndef LM_NAV_CORE_OBSERVATION_H
#define LM_NAV_CORE_OBSERVATION_H

#include <string>
#include <vector>

#include "lm_nav/core/direction.h"

namespace lm_nav
{
namespace core
{
/// One object reported by the locator.
struct SeenObject
{
  std::string colour;
  double bearing_deg = 90.0;  ///< 0 right .. 90 ahead .. 180 left
  Direction direction = Direction::F;
  double distance = 0.0;  ///< rough distance in cells
};

struct Observation
{
  int tick = 0;
  std::vector<SeenObject> landmarks;  ///< visible landmarks
  std::vector<SeenObject> objects;    ///< visible non-landmark objects: the target, the nest
  bool obstacle_left = false;         ///< IsLF
  bool obstacle_right = false;        ///< IsRF
  bool bump = false;                  ///< the last move was blocked

  /// Inline: the controllers look colours up many times a tick.
  const SeenObject* findLandmark(const std::string& colour) const
  {
    return findIn(landmarks, colour);
  }
  const SeenObject* findObject(const std::string& colour) const
  {
    return findIn(objects, colour);
  }

private:
  /// a == b. Colours of one world mostly share a length and differ in their last characters
  /// ("lm_07", "lm_12"): those are compared first, then the rest byte by byte (colours are short).
  static bool sameColour(const std::string& a, const std::string& b)
  {
    const size_t n = a.size();
    if (n != b.size())
      return false;
    if (n == 0)
      return true;
    const char* p = a.data();
    const char* q = b.data();
    if (p[n - 1] != q[n - 1])
      return false;
    for (size_t k = 0; k + 1 < n; ++k)
    {
      if (p[k] != q[k])
        return false;
    }
    return true;
  }
  static const SeenObject* findIn(const std::vector<SeenObject>& list, const std::string& colour)
  {
    for (const SeenObject& o : list)
    {
      if (sameColour(o.colour, colour))
        return &o;
    }
    return nullptr;
  }
};

/// The robots' actions.
enum class Action
{
  Stop,
  GoFwd,
  GoBack,
  GoLeft,
  GoRight
};
const char* toString(Action a);

}  // namespace core
}  // namespace lm_nav

#endif  // LM_NAV_CORE_OBSERVATION_H
