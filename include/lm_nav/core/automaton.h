// A small explicit Mealy automaton: named states, arcs with a condition on the input and the action
// they emit, start state S and final state T (method section 6).
//
// An automaton is a table and a current state (Automaton). A behaviour's table (ArcTable<B>) is
// built once and shared by all its instances; each arc carries what it does, as boost.sml's
// `src + event[guard] / action = dst`: its target, its guard (a function of the behaviour and the
// tick's observation, with the label toDot prints), its effect and its action. The follower starts
// a behaviour for every record it acts on, and its automaton is then a pointer to the table and a
// state, with no arc, condition or name built for it.
#ifndef LM_NAV_CORE_AUTOMATON_H
#define LM_NAV_CORE_AUTOMATON_H

#include <string>
#include <vector>

#include "lm_nav/core/observation.h"

namespace lm_nav
{
namespace core
{
/// The shape of an automaton, whatever drives it: its states and, per state, its arcs' targets,
/// actions and labels, in the order they are tried (for traces, toDot and the tests).
class AutomatonTable
{
public:
  static constexpr int kStart = 0;  ///< S
  static constexpr int kFinal = 1;  ///< T

  struct ArcShape
  {
    int to;
    Action action;
    std::string label;  ///< the condition, "" for one that always holds
  };

  /// Creates the table with its states S and T.
  explicit AutomatonTable(std::string name);
  virtual ~AutomatonTable() = default;

  /// Adds a state; names are unique (std::invalid_argument otherwise). Returns its id.
  int addState(const std::string& name);

  const std::string& name() const
  {
    return name_;
  }
  const std::vector<std::string>& states() const
  {
    return states_;
  }
  /// The arcs leaving `state`, in the order they are tried.
  const std::vector<ArcShape>& shape(int state) const
  {
    return shapes_[static_cast<size_t>(state)];
  }
  /// Graphviz text of the automaton, arcs labelled "condition / action".
  std::string toDot() const;

protected:
  /// Checks an arc from `from` to `to` and records its shape (std::invalid_argument for one
  /// between unknown states or leaving T).
  void addShape(int from, int to, Action action, std::string label);

private:
  std::string name_;
  std::vector<std::string> states_;
  std::vector<std::vector<ArcShape>> shapes_;  ///< by source state
};

/// A guard of behaviour B: the label toDot prints and the condition (nullptr: always holds).
template <typename B>
struct Guard
{
  const char* label;
  bool (*holds)(const B&, const Observation&);
};
/// An effect of behaviour B (counters, latched random choices); nullptr: none.
template <typename B>
using Effect = void (*)(B&, const Observation&);

/// The table of behaviour B: every arc with its guard and effect.
template <typename B>
class ArcTable : public AutomatonTable
{
public:
  struct Arc
  {
    int to;
    bool (*guard)(const B&, const Observation&);
    Effect<B> effect;
    Action action;
  };

  using AutomatonTable::AutomatonTable;

  /// `from` + observation[guard] / effect, emit `action`, = `to`. Arcs leaving a state are tried in
  /// the order they were added; the first whose guard holds fires.
  void addArc(int from, int to, Guard<B> guard, Action action, Effect<B> effect = nullptr)
  {
    addShape(from, to, action, guard.label);
    arcs_.resize(states().size());
    arcs_[static_cast<size_t>(from)].push_back(Arc{to, guard.holds, effect, action});
  }
  const std::vector<Arc>& arcs(int state) const
  {
    static const std::vector<Arc> none;
    return static_cast<size_t>(state) < arcs_.size() ? arcs_[static_cast<size_t>(state)] : none;
  }

private:
  std::vector<std::vector<Arc>> arcs_;  ///< by source state, beside the shapes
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

  /// One tick of behaviour `b`, whose table this automaton was made with: it must be an ArcTable
  /// of b's own class (each behaviour builds its table and steps with `*this`; a subclass that
  /// steps its parent's table passes the parent). The first arc leaving the current state whose
  /// guard holds fires: its effect runs, the automaton moves to the arc's target and the arc's
  /// action is returned. Throws std::logic_error when the automaton is in T or no arc fires: both
  /// are modelling bugs, never a run-time condition.
  template <typename B>
  Action step(B& b, const Observation& obs)
  {
    if (state_ == kFinal)
      steppedInFinal();
    for (const auto& a : static_cast<const ArcTable<B>*>(table_)->arcs(state_))
    {
      if (!a.guard || a.guard(b, obs))
      {
        if (a.effect)
          a.effect(b, obs);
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
