// One table of named parameters for a parameter struct P: each key with its type, how to set it
// from text or from a typed value, and how to read it back as text. The trial's parameters and the
// generator's are tables of this kind, so every key parses, refuses and prints the same way.
#ifndef LM_NAV_CORE_PARAM_TABLE_H
#define LM_NAV_CORE_PARAM_TABLE_H

#include <cstdint>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "lm_nav/core/param_text.h"

namespace lm_nav
{
namespace core
{
enum class ParamType
{
  Int,
  Double,
  YesNo,
  Choice,  ///< one of a few words
  Text     ///< free text the entry's own setter reads (e.g. a cell "x:y")
};
/// A value as a typed source (a ROS parameter server) gives it.
using ParamValue = std::variant<bool, int64_t, double, std::string>;

/// A typed value as an entry's type wants it; each throws std::invalid_argument naming the key:
/// "parameter 'k': expected an integer, got a string", "parameter 'k' = 3000000000: out of range",
/// "parameter 'k' = 'w': expected a or b".
int paramInt(const std::string& key, const ParamValue& value);
double paramDouble(const std::string& key, const ParamValue& value);  ///< an integer is a number too
bool paramYesNo(const std::string& key, const ParamValue& value);
const std::string& paramText(const std::string& key, const ParamValue& value);
const std::string& paramChoice(const std::string& key, const ParamValue& value,
                               const std::vector<std::string>& choices);
/// Text to a typed value of `type`, with the text-parsing errors of param_text.h.
ParamValue parseParamText(const std::string& key, ParamType type, const std::string& text);
/// A double as parameters print it ("%.10g").
std::string paramNumberText(double value);

template <typename P>
class ParamTable
{
public:
  struct Entry
  {
    ParamType type = ParamType::Int;
    std::vector<std::string> choices;  ///< for a Choice
    std::function<void(P&, const ParamValue&)> set;
    std::function<std::string(const P&)> get;
  };

  /// `noun` names the table in "unknown <noun> parameter 'k'".
  explicit ParamTable(std::string noun) : noun_(std::move(noun))
  {
  }

  /// `field` is a generic lambda, `[](auto& p) -> auto& { return p.a.b; }`: one accessor reaches
  /// the field for setting (P&) and for reading back (const P&).
  template <typename F>
  void addInt(const std::string& key, F field)
  {
    add(key, {ParamType::Int,
              {},
              [key, field](P& p, const ParamValue& v) { field(p) = paramInt(key, v); },
              [field](const P& p) { return std::to_string(field(p)); }});
  }
  template <typename F>
  void addDouble(const std::string& key, F field)
  {
    add(key, {ParamType::Double,
              {},
              [key, field](P& p, const ParamValue& v) { field(p) = paramDouble(key, v); },
              [field](const P& p) { return paramNumberText(field(p)); }});
  }
  template <typename F>
  void addYesNo(const std::string& key, F field)
  {
    add(key, {ParamType::YesNo,
              {},
              [key, field](P& p, const ParamValue& v) { field(p) = paramYesNo(key, v); },
              [field](const P& p) { return std::string(field(p) ? "yes" : "no"); }});
  }
  /// An enum field: `values` in the order of `names`, printed with toString.
  template <typename E, typename F>
  void addChoice(const std::string& key, const std::vector<E>& values, F field)
  {
    std::vector<std::string> names;
    for (const E& e : values)
      names.emplace_back(toString(e));
    add(key, {ParamType::Choice, names,
              [key, field, names, values](P& p, const ParamValue& v)
              {
                const std::string& c = paramChoice(key, v, names);
                for (size_t i = 0; i < names.size(); ++i)
                {
                  if (names[i] == c)
                    field(p) = values[i];
                }
              },
              [field](const P& p) { return std::string(toString(field(p))); }});
  }
  /// Any other entry (one key setting two robots' fields, a parsed text).
  void add(const std::string& key, Entry e)
  {
    if (!entries_.emplace(key, std::move(e)).second)
      throw std::logic_error(noun_ + " parameter '" + key + "' is in the table twice");
  }

  const Entry& entry(const std::string& key) const
  {
    const auto it = entries_.find(key);
    if (it == entries_.end())
      throw std::invalid_argument("unknown " + noun_ + " parameter '" + key + "'");
    return it->second;
  }
  void setText(P& p, const std::string& key, const std::string& text) const
  {
    const Entry& e = entry(key);
    e.set(p, parseParamText(key, e.type, text));
  }
  void setValue(P& p, const std::string& key, const ParamValue& value) const
  {
    entry(key).set(p, value);
  }
  /// "key=value,..." with setText (a key given twice is refused).
  void applySpec(P& p, const std::string& spec) const
  {
    forEachKeyValue(spec, [&](const std::string& k, const std::string& v) { setText(p, k, v); });
  }
  /// Sorted by key.
  std::vector<std::string> keys() const
  {
    std::vector<std::string> out;
    for (const auto& kv : entries_)
      out.push_back(kv.first);
    return out;
  }
  /// Every entry that can be read back, as text, sorted by key.
  std::vector<std::pair<std::string, std::string>> values(const P& p) const
  {
    std::vector<std::pair<std::string, std::string>> out;
    for (const auto& kv : entries_)
    {
      if (kv.second.get)
        out.emplace_back(kv.first, kv.second.get(p));
    }
    return out;
  }

private:
  std::string noun_;
  std::map<std::string, Entry> entries_;
};

}  // namespace core
}  // namespace lm_nav

#endif  // LM_NAV_CORE_PARAM_TABLE_H
