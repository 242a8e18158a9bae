#include "lm_nav/core/trial_params.h"

#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <stdexcept>

#include "lm_nav/core/param_text.h"

namespace lm_nav
{
namespace core
{
void TrialParams::validate() const
{
  sim.validate();
  scout.validate();
  follower.validate();
  if (max_ticks < 1)
    throw std::invalid_argument("parameter 'max_ticks' = " + std::to_string(max_ticks) + ": must be >= 1");
  // A trial keeps every pose of both robots (pictures, traces): bounded before a run allocates them.
  if (max_ticks > kMaxTicksLimit)
    throw std::invalid_argument("parameter 'max_ticks' = " + std::to_string(max_ticks) +
                                ": must be <= " + std::to_string(kMaxTicksLimit));
}

int TrialParams::followerBudget(int scout_steps) const
{
  return full_budget ? max_ticks : std::max(0, max_ticks - scout_steps);
}

namespace
{
/// One parameter: its type, how to set it from a typed value, how to read it back as text.
struct ParamEntry
{
  ParamType type = ParamType::Int;
  std::vector<std::string> choices;  ///< for a Choice
  std::function<void(TrialParams&, const ParamValue&)> set;
  std::function<std::string(const TrialParams&)> get;
};

std::string numberText(double v)
{
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.10g", v);
  return buf;
}

const char* typeName(ParamType t)
{
  switch (t)
  {
    case ParamType::Int:
      return "an integer";
    case ParamType::Double:
      return "a number";
    case ParamType::YesNo:
      return "a boolean";
    case ParamType::Choice:
      return "a string";
  }
  return "?";
}

const char* valueTypeName(const ParamValue& v)
{
  static const char* const names[] = {"a boolean", "an integer", "a number", "a string"};
  return names[v.index()];
}

[[noreturn]] void wrongType(const std::string& key, ParamType want, const ParamValue& got)
{
  throw std::invalid_argument("parameter '" + key + "': expected " + typeName(want) + ", got " + valueTypeName(got));
}

int intOf(const std::string& key, const ParamValue& v)
{
  const auto* i = std::get_if<int64_t>(&v);
  if (!i)
    wrongType(key, ParamType::Int, v);
  if (*i < std::numeric_limits<int>::min() || *i > std::numeric_limits<int>::max())
    throw std::invalid_argument("parameter '" + key + "' = " + std::to_string(*i) + ": out of range");
  return static_cast<int>(*i);
}

double doubleOf(const std::string& key, const ParamValue& v)
{
  if (const auto* i = std::get_if<int64_t>(&v))
    return static_cast<double>(*i);
  const auto* d = std::get_if<double>(&v);
  if (!d)
    wrongType(key, ParamType::Double, v);
  return *d;
}

bool boolOf(const std::string& key, const ParamValue& v)
{
  const auto* b = std::get_if<bool>(&v);
  if (!b)
    wrongType(key, ParamType::YesNo, v);
  return *b;
}

const std::string& choiceOf(const std::string& key, const ParamValue& v, const std::vector<std::string>& choices)
{
  const auto* s = std::get_if<std::string>(&v);
  if (!s)
    wrongType(key, ParamType::Choice, v);
  for (const std::string& c : choices)
  {
    if (*s == c)
      return c;
  }
  std::string list;
  for (size_t i = 0; i < choices.size(); ++i)
    list += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + choices[i];
  throw std::invalid_argument("parameter '" + key + "' = '" + *s + "': expected " + list);
}

using Table = std::map<std::string, ParamEntry>;

/// Fields are reached through accessors that take a mutable TrialParams; reading goes through a copy.
void addInt(Table& t, const std::string& key, std::function<int&(TrialParams&)> field)
{
  t[key] = {ParamType::Int,
            {},
            [key, field](TrialParams& p, const ParamValue& v) { field(p) = intOf(key, v); },
            [field](const TrialParams& p)
            {
              TrialParams c = p;
              return std::to_string(field(c));
            }};
}

void addDouble(Table& t, const std::string& key, std::function<double&(TrialParams&)> field)
{
  t[key] = {ParamType::Double,
            {},
            [key, field](TrialParams& p, const ParamValue& v) { field(p) = doubleOf(key, v); },
            [field](const TrialParams& p)
            {
              TrialParams c = p;
              return numberText(field(c));
            }};
}

void addYesNo(Table& t, const std::string& key, std::function<bool&(TrialParams&)> field)
{
  t[key] = {ParamType::YesNo,
            {},
            [key, field](TrialParams& p, const ParamValue& v) { field(p) = boolOf(key, v); },
            [field](const TrialParams& p)
            {
              TrialParams c = p;
              return std::string(field(c) ? "yes" : "no");
            }};
}

Table buildTable()
{
  Table t;
  addInt(t, "max_ticks", [](TrialParams& p) -> int& { return p.max_ticks; });
  addYesNo(t, "full_budget", [](TrialParams& p) -> bool& { return p.full_budget; });
  addYesNo(t, "homing", [](TrialParams& p) -> bool& { return p.homing; });
  // Both robots find their goal with the same reach.
  t["reach"] = {ParamType::Double,
                {},
                [](TrialParams& p, const ParamValue& v) { p.scout.reach = p.follower.reach = doubleOf("reach", v); },
                [](const TrialParams& p) { return numberText(p.scout.reach); }};
  // Both robots decide they have arrived by the same rule.
  t["arrive_after"] = {ParamType::Int,
                       {},
                       [](TrialParams& p, const ParamValue& v)
                       { p.scout.arrive_after = p.follower.arrive_after = intOf("arrive_after", v); },
                       [](const TrialParams& p) { return std::to_string(p.scout.arrive_after); }};
  const std::vector<std::string> cuts{toString(CutChoice::Furthest), toString(CutChoice::Nearest)};
  t["cut"] = {ParamType::Choice, cuts,
              [cuts](TrialParams& p, const ParamValue& v)
              { p.follower.cut = choiceOf("cut", v, cuts) == cuts[0] ? CutChoice::Furthest : CutChoice::Nearest; },
              [](const TrialParams& p) { return std::string(toString(p.follower.cut)); }};
  addInt(t, "max_skip", [](TrialParams& p) -> int& { return p.follower.max_skip; });
  addYesNo(t, "spent", [](TrialParams& p) -> bool& { return p.follower.spent; });
  addYesNo(t, "bypass_final_arc", [](TrialParams& p) -> bool& { return p.follower.bypass_final_arc; });
  addDouble(t, "slip", [](TrialParams& p) -> double& { return p.sim.slip; });
  addInt(t, "home_walk_cap", [](TrialParams& p) -> int& { return p.follower.home_walk_cap; });
  addYesNo(t, "search_last_side", [](TrialParams& p) -> bool& { return p.follower.search_last_side; });
  addYesNo(t, "search_keeps_phase", [](TrialParams& p) -> bool& { return p.follower.search_keeps_phase; });
  addInt(t, "target_lookback", [](TrialParams& p) -> int& { return p.follower.target_lookback; });
  addInt(t, "target_memory", [](TrialParams& p) -> int& { return p.follower.target_memory; });
  addInt(t, "backtrack_after", [](TrialParams& p) -> int& { return p.follower.backtrack_after; });
  addInt(t, "wall_follow", [](TrialParams& p) -> int& { return p.follower.wall_follow; });
  addInt(t, "wall_hug", [](TrialParams& p) -> int& { return p.follower.wall_hug; });
  addYesNo(t, "retry_other_side", [](TrialParams& p) -> bool& { return p.follower.retry_other_side; });
  addYesNo(t, "side_bypass", [](TrialParams& p) -> bool& { return p.follower.side_bypass; });
  addDouble(t, "view_range", [](TrialParams& p) -> double& { return p.sim.sensors.view_range; });
  addYesNo(t, "occlusion", [](TrialParams& p) -> bool& { return p.sim.sensors.occlusion; });
  // The follower's odometry turns as the robot does.
  t["turn_step"] = {ParamType::Double,
                    {},
                    [](TrialParams& p, const ParamValue& v) {
                      p.sim.kinematics.turn_step_deg = p.follower.behaviours.turn_step_deg = doubleOf("turn_step", v);
                    },
                    [](const TrialParams& p) { return numberText(p.sim.kinematics.turn_step_deg); }};
  const std::vector<std::string> sensings{toString(Sensing::Truth), toString(Sensing::Camera)};
  t["sensing"] = {ParamType::Choice, sensings,
                  [sensings](TrialParams& p, const ParamValue& v) {
                    p.sim.sensing = choiceOf("sensing", v, sensings) == sensings[0] ? Sensing::Truth : Sensing::Camera;
                  },
                  [](const TrialParams& p) { return std::string(toString(p.sim.sensing)); }};
  addInt(t, "image_width", [](TrialParams& p) -> int& { return p.sim.camera.width; });
  addInt(t, "image_height", [](TrialParams& p) -> int& { return p.sim.camera.height; });
  addDouble(t, "image_noise", [](TrialParams& p) -> double& { return p.sim.camera.pixel_noise; });
  addDouble(t, "image_blur", [](TrialParams& p) -> double& { return p.sim.camera.blur; });
  addDouble(t, "image_gain", [](TrialParams& p) -> double& { return p.sim.camera.gain; });
  addDouble(t, "image_hue_shift", [](TrialParams& p) -> double& { return p.sim.camera.hue_shift_deg; });
  addDouble(t, "bearing_noise", [](TrialParams& p) -> double& { return p.sim.sensors.bearing_noise_deg; });
  addDouble(t, "distance_noise", [](TrialParams& p) -> double& { return p.sim.sensors.distance_noise_pct; });
  addDouble(t, "colour_confusion", [](TrialParams& p) -> double& { return p.sim.sensors.colour_confusion_prob; });
  addInt(t, "walk_run_min", [](TrialParams& p) -> int& { return p.scout.walk.run_min; });
  addInt(t, "walk_run_max", [](TrialParams& p) -> int& { return p.scout.walk.run_max; });
  addInt(t, "walk_turn_min", [](TrialParams& p) -> int& { return p.scout.walk.turn_min; });
  addInt(t, "walk_turn_max", [](TrialParams& p) -> int& { return p.scout.walk.turn_max; });
  // Both robots share the Reflex settings.
  auto reflex = [&t](const std::string& key, int ReflexParams::*field)
  {
    t[key] = {ParamType::Int,
              {},
              [key, field](TrialParams& p, const ParamValue& v)
              { p.scout.reflex.*field = p.follower.reflex.*field = intOf(key, v); },
              [field](const TrialParams& p) { return std::to_string(p.scout.reflex.*field); }};
  };
  reflex("reflex_back_min", &ReflexParams::back_min);
  reflex("reflex_back_max", &ReflexParams::back_max);
  reflex("reflex_turn_min", &ReflexParams::turn_min);
  reflex("reflex_turn_max", &ReflexParams::turn_max);
  reflex("reflex_fwd_min", &ReflexParams::fwd_min);
  reflex("reflex_fwd_max", &ReflexParams::fwd_max);
  addInt(t, "reflex_back_cap", [](TrialParams& p) -> int& { return p.follower.reflex_back_cap; });
  addInt(t, "reflex_turn_cap", [](TrialParams& p) -> int& { return p.follower.reflex_turn_cap; });
  addDouble(t, "moveto_reach", [](TrialParams& p) -> double& { return p.follower.behaviours.moveto_reach; });
  addDouble(t, "bypass_far", [](TrialParams& p) -> double& { return p.follower.behaviours.bypass_far; });
  addDouble(t, "bypass_clearance", [](TrialParams& p) -> double& { return p.follower.behaviours.bypass_clearance; });
  addInt(t, "around_fwd", [](TrialParams& p) -> int& { return p.follower.behaviours.around_fwd; });
  addInt(t, "around_turn", [](TrialParams& p) -> int& { return p.follower.behaviours.around_turn; });
  addInt(t, "around_growth", [](TrialParams& p) -> int& { return p.follower.behaviours.around_growth; });
  const std::vector<std::string> shapes{toString(AroundShape::Spiral), toString(AroundShape::Closed),
                                        toString(AroundShape::Expected)};
  t["around"] = {ParamType::Choice, shapes,
                 [shapes](TrialParams& p, const ParamValue& v)
                 {
                   const std::string c = choiceOf("around", v, shapes);
                   p.follower.behaviours.around = c == shapes[0]   ? AroundShape::Spiral
                                                  : c == shapes[1] ? AroundShape::Closed
                                                                   : AroundShape::Expected;
                 },
                 [](const TrialParams& p) { return std::string(toString(p.follower.behaviours.around)); }};
  return t;
}

const Table& table()
{
  static const Table t = buildTable();
  return t;
}

const ParamEntry& entry(const std::string& key)
{
  const auto it = table().find(key);
  if (it == table().end())
    throw std::invalid_argument("unknown trial parameter '" + key + "'");
  return it->second;
}

/// Text to a typed value of the entry's type, with the text-parsing errors.
ParamValue parseText(const std::string& key, const ParamEntry& e, const std::string& text)
{
  switch (e.type)
  {
    case ParamType::Int:
      return static_cast<int64_t>(parseIntParam(key, text));
    case ParamType::Double:
      return parseDoubleParam(key, text);
    case ParamType::YesNo:
      return parseYesNoParam(key, text);
    case ParamType::Choice:
      return text;
  }
  return text;
}
}  // namespace

void setTrialParam(TrialParams& p, const std::string& key, const std::string& value)
{
  const ParamEntry& e = entry(key);
  e.set(p, parseText(key, e, value));
}

void setTrialParam(TrialParams& p, const std::string& key, const ParamValue& value)
{
  entry(key).set(p, value);
}

void applyTrialSpec(TrialParams& p, const std::string& spec)
{
  forEachKeyValue(spec, [&p](const std::string& k, const std::string& v) { setTrialParam(p, k, v); });
  p.validate();
}

const std::vector<std::string>& trialParamKeys()
{
  static const std::vector<std::string> keys = []
  {
    std::vector<std::string> k;
    for (const auto& kv : table())
      k.push_back(kv.first);
    return k;
  }();
  return keys;
}

ParamType trialParamType(const std::string& key)
{
  return entry(key).type;
}

std::vector<std::pair<std::string, std::string>> trialParamValues(const TrialParams& p)
{
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& kv : table())
    out.emplace_back(kv.first, kv.second.get(p));
  return out;
}

std::string trialParamSpec(const TrialParams& p)
{
  std::string spec;
  for (const auto& kv : trialParamValues(p))
    spec += (spec.empty() ? "" : ",") + kv.first + "=" + kv.second;
  return spec;
}

}  // namespace core
}  // namespace lm_nav
