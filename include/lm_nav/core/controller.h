// What drives a robot for one leg of its mission: one observation in, one action out. The scout,
// the follower and the baselines all are controllers; none of them sees anything but observations.
#ifndef LM_NAV_CORE_CONTROLLER_H
#define LM_NAV_CORE_CONTROLLER_H

#include <string>

#include "lm_nav/core/observation.h"

namespace lm_nav
{
namespace core
{
class Controller
{
public:
  virtual ~Controller() = default;

  /// Chooses the action for this tick.
  virtual Action step(const Observation& obs) = 0;
  /// The controller believes it has reached its goal (the judge may disagree).
  virtual bool done() const = 0;
  /// The automaton that chose the last action, and its state after it.
  virtual const std::string& activeAutomaton() const = 0;
  virtual const std::string& activeState() const = 0;
  /// The follower's CurrPoint (index into its plan); -1 for controllers without a route.
  virtual int currentPoint() const
  {
    return -1;
  }
  /// The last action was part of a search (no route landmark to act on).
  virtual bool searching() const
  {
    return false;
  }
};

/// One tick of an automaton trace: which automaton drove the robot, in which state it ended up,
/// the action it emitted, and (follower) the current route point.
struct TraceEntry
{
  int tick = 0;
  std::string automaton;
  std::string state;
  Action action = Action::Stop;
  int current_point = -1;
  bool searching = false;  ///< the controller had nothing to act on (Controller::searching)
};

}  // namespace core
}  // namespace lm_nav

#endif  // LM_NAV_CORE_CONTROLLER_H
