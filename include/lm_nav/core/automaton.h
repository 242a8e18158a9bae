// A small explicit Mealy automaton: named states, arcs with a condition on the input and the action
// they emit, start state S and final state T (method section 6).
#ifndef LM_NAV_CORE_AUTOMATON_H
#define LM_NAV_CORE_AUTOMATON_H

#include <functional>
#include <string>
#include <vector>

#include "lm_nav/core/observation.h"

namespace lm_nav
{
namespace core
{
class Automaton
{
public:
  using Guard = std::function<bool(const Observation&)>;
  using Effect = std::function<void(const Observation&)>;

  static constexpr int kStart = 0;  ///< S
  static constexpr int kFinal = 1;  ///< T

  /// Creates the automaton with its states S and T.
  explicit Automaton(std::string name);

  /// Adds a state; names are unique (std::invalid_argument otherwise). Returns its id.
  int addState(const std::string& name);
  /// Adds an arc. Arcs leaving a state are tried in the order they were added; the first whose
  /// guard holds fires: it emits `action`, runs `effect` (counters, latched random choices) and
  /// moves to `to`. An empty guard always holds.
  void addArc(int from, int to, Guard guard, Action action, Effect effect = Effect(), std::string label = "");

  /// One tick. Throws std::logic_error when the automaton is in T or no arc fires: both are
  /// modelling bugs, never a run-time condition.
  Action step(const Observation& in);
  void reset()
  {
    state_ = kStart;
  }

  bool finished() const
  {
    return state_ == kFinal;
  }
  int state() const
  {
    return state_;
  }
  const std::string& stateName() const
  {
    return states_[static_cast<size_t>(state_)];
  }
  const std::string& name() const
  {
    return name_;
  }
  const std::vector<std::string>& states() const
  {
    return states_;
  }
  /// Graphviz text of the automaton, arcs labelled "condition / action".
  std::string toDot() const;

private:
  struct Arc
  {
    int from;
    int to;
    Guard guard;
    Action action;
    Effect effect;
    std::string label;
  };

  std::string name_;
  std::vector<std::string> states_;
  std::vector<std::vector<Arc>> arcs_;  ///< by source state
  int state_ = kStart;
};

}  // namespace core
}  // namespace lm_nav

#endif  // LM_NAV_CORE_AUTOMATON_H
