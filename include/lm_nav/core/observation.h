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

  const SeenObject* findLandmark(const std::string& colour) const;
  const SeenObject* findObject(const std::string& colour) const;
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
