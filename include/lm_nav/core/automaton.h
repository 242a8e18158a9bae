// A small explicit Mealy automaton: named states, arcs with a condition on the input and the action
// they emit, start state S and final state T (method section 6).
//
// An automaton is a table (AutomatonTable: its states and arcs, conditions and effects named by
// number) and a current state (Automaton). A behaviour's table is built once and shared by all its
// instances: the follower starts a behaviour for every record it acts on, and its automaton is then
// a pointer to the table and a state, with no arc, condition or name built for it.
#ifndef LM_NAV_CORE_AUTOMATON_H
#define LM_NAV_CORE_AUTOMATON_H

#include <string>
#include <vector>

#include "lm_nav/core/observation.h"

namespace lm_nav
{
namespace core
{
class AutomatonTable
{
public:
  static constexpr int kStart = 0;     ///< S
  static constexpr int kFinal = 1;     ///< T
  static constexpr int kAlways = -1;   ///< the guard of an arc that always fires
  static constexpr int kNothing = -1;  ///< the effect of an arc that does nothing but emit

  /// An arc leaving a state: when its guard holds it runs its effect, emits `action` and moves to
  /// `to`. Guards and effects are the owning behaviour's numbers (kAlways, kNothing: none).
  struct Arc
  {
    int to;
    int guard;
    int effect;
    Action action;
  };

  /// Creates the table with its states S and T.
  explicit AutomatonTable(std::string name);

  /// Adds a state; names are unique (std::invalid_argument otherwise). Returns its id.
  int addState(const std::string& name);
  /// Adds an arc. Arcs leaving a state are tried in the order they were added; the first whose
  /// guard holds fires. `label` names the condition in toDot.
  void addArc(int from, int to, int guard, Action action, int effect = kNothing, std::string label = "");

  const std::string& name() const
  {
    return name_;
  }
  const std::vector<std::string>& states() const
  {
    return states_;
  }
  /// The arcs leaving `state`, in the order they are tried.
  const std::vector<Arc>& arcs(int state) const
  {
    return arcs_[static_cast<size_t>(state)];
  }
  /// Graphviz text of the automaton, arcs labelled "condition / action".
  std::string toDot() const;

private:
  std::string name_;
  std::vector<std::string> states_;
  std::vector<std::vector<Arc>> arcs_;            ///< by source state
  std::vector<std::vector<std::string>> labels_;  ///< beside arcs_
};

/// A table and the state it is in. The table outlives it (behaviours' tables are static).
class Automaton
{
public:
  static constexpr int kStart = AutomatonTable::kStart;
  static constexpr int kFinal = AutomatonTable::kFinal;

  explicit Automaton(const AutomatonTable& table) : table_(&table)
  {
  }

  /// One tick: the first arc leaving the current state whose guard holds (`holds(guard)`) fires:
  /// `apply(effect)` runs its effect (counters, latched random choices), the automaton moves to
  /// the arc's target and the arc's action is returned. Throws std::logic_error when the automaton
  /// is in T or no arc fires: both are modelling bugs, never a run-time condition.
  template <typename Holds, typename Apply>
  Action step(Holds&& holds, Apply&& apply)
  {
    if (state_ == kFinal)
      steppedInFinal();
    for (const AutomatonTable::Arc& a : table_->arcs(state_))
    {
      if (a.guard == AutomatonTable::kAlways || holds(a.guard))
      {
        if (a.effect != AutomatonTable::kNothing)
          apply(a.effect);
        state_ = a.to;
        return a.action;
      }
    }
    noArcFires();
  }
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
    return table_->states()[static_cast<size_t>(state_)];
  }
  const std::string& name() const
  {
    return table_->name();
  }
  const std::vector<std::string>& states() const
  {
    return table_->states();
  }
  const AutomatonTable& table() const
  {
    return *table_;
  }
  std::string toDot() const
  {
    return table_->toDot();
  }

private:
  // Out of line: the throws stay off the path of every tick.
  [[noreturn]] void steppedInFinal() const;
  [[noreturn]] void noArcFires() const;

  const AutomatonTable* table_;
  int state_ = kStart;
};

}  // namespace core
}  // namespace lm_nav

#endif  // LM_NAV_CORE_AUTOMATON_H
