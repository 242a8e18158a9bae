#include "lm_nav/core/automaton.h"

#include <sstream>
#include <stdexcept>

namespace lm_nav
{
namespace core
{
Automaton::Automaton(std::string name) : name_(std::move(name)), states_{"S", "T"}, arcs_(2)
{
}

int Automaton::addState(const std::string& name)
{
  for (const std::string& s : states_)
  {
    if (s == name)
      throw std::invalid_argument(name_ + ": duplicate state '" + name + "'");
  }
  states_.push_back(name);
  arcs_.emplace_back();
  return static_cast<int>(states_.size()) - 1;
}

void Automaton::addArc(int from, int to, Guard guard, Action action, Effect effect, std::string label)
{
  const int n = static_cast<int>(states_.size());
  if (from < 0 || from >= n || to < 0 || to >= n)
    throw std::invalid_argument(name_ + ": arc between unknown states");
  if (from == kFinal)
    throw std::invalid_argument(name_ + ": no arc may leave T");
  arcs_[static_cast<size_t>(from)].push_back(
      Arc{from, to, std::move(guard), action, std::move(effect), std::move(label)});
}

Action Automaton::step(const Observation& in)
{
  if (state_ == kFinal)
    throw std::logic_error(name_ + ": stepped in its final state T");
  for (const Arc& a : arcs_[static_cast<size_t>(state_)])
  {
    if (!a.guard || a.guard(in))
    {
      if (a.effect)
        a.effect(in);
      state_ = a.to;
      return a.action;
    }
  }
  throw std::logic_error(name_ + ": no arc fires in state " + stateName());
}

std::string Automaton::toDot() const
{
  std::ostringstream os;
  os << "digraph \"" << name_ << "\" {\n  rankdir=LR;\n  T [shape=doublecircle];\n";
  for (const auto& from : arcs_)
  {
    for (const Arc& a : from)
    {
      os << "  \"" << states_[static_cast<size_t>(a.from)] << "\" -> \"" << states_[static_cast<size_t>(a.to)]
         << "\" [label=\"" << (a.label.empty() ? "true" : a.label) << " / " << toString(a.action) << "\"];\n";
    }
  }
  os << "}\n";
  return os.str();
}

}  // namespace core
}  // namespace lm_nav
