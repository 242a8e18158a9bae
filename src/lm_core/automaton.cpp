#include "lm_nav/core/automaton.h"

#include <sstream>
#include <stdexcept>

namespace lm_nav
{
namespace core
{
AutomatonTable::AutomatonTable(std::string name) : name_(std::move(name)), states_{"S", "T"}, shapes_(2)
{
}

int AutomatonTable::addState(const std::string& name)
{
  for (const std::string& s : states_)
  {
    if (s == name)
      throw std::invalid_argument(name_ + ": duplicate state '" + name + "'");
  }
  states_.push_back(name);
  shapes_.emplace_back();
  return static_cast<int>(states_.size()) - 1;
}

void AutomatonTable::addShape(int from, int to, Action action, std::string label)
{
  const int n = static_cast<int>(states_.size());
  if (from < 0 || from >= n || to < 0 || to >= n)
    throw std::invalid_argument(name_ + ": arc between unknown states");
  if (from == kFinal)
    throw std::invalid_argument(name_ + ": no arc may leave T");
  shapes_[static_cast<size_t>(from)].push_back(ArcShape{to, action, std::move(label)});
}

std::string AutomatonTable::toDot() const
{
  std::ostringstream os;
  os << "digraph \"" << name_ << "\" {\n  rankdir=LR;\n  T [shape=doublecircle];\n";
  for (size_t from = 0; from < shapes_.size(); ++from)
  {
    for (const ArcShape& a : shapes_[from])
    {
      os << "  \"" << states_[from] << "\" -> \"" << states_[static_cast<size_t>(a.to)] << "\" [label=\""
         << (a.label.empty() ? "true" : a.label) << " / " << toString(a.action) << "\"];\n";
    }
  }
  os << "}\n";
  return os.str();
}

void Automaton::steppedInFinal() const
{
  throw std::logic_error(name() + ": stepped in its final state T");
}

void Automaton::noArcFires() const
{
  throw std::logic_error(name() + ": no arc fires in state " + stateName());
}

}  // namespace core
}  // namespace lm_nav
