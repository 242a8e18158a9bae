#include "lm_nav/core/trial_params.h"

#include <algorithm>
#include <stdexcept>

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
    throw std::invalid_argument(paramError("max_ticks", max_ticks, "must be >= 1"));
  // A trial keeps every pose of both robots (pictures, traces): bounded before a run allocates them.
  if (max_ticks > kMaxTicksLimit)
    throw std::invalid_argument(paramError("max_ticks", max_ticks, "must be <= " + std::to_string(kMaxTicksLimit)));
}

int TrialParams::followerBudget(int scout_steps) const
{
  return full_budget ? max_ticks : std::max(0, max_ticks - scout_steps);
}

namespace
{
using Table = ParamTable<TrialParams>;

Table buildTable()
{
  Table t("trial");
  t.addInt(
      "max_ticks", [](auto& p) -> auto& { return p.max_ticks; });
  t.addYesNo(
      "full_budget", [](auto& p) -> auto& { return p.full_budget; });
  t.addYesNo(
      "homing", [](auto& p) -> auto& { return p.homing; });
  // Both robots find their goal with the same reach.
  t.add("reach",
        {ParamType::Double,
         {},
         [](TrialParams& p, const ParamValue& v) { p.scout.reach = p.follower.reach = paramDouble("reach", v); },
         [](const TrialParams& p) { return paramNumberText(p.scout.reach); }});
  // Both robots decide they have arrived by the same rule.
  t.add("arrive_after", {ParamType::Int,
                         {},
                         [](TrialParams& p, const ParamValue& v)
                         { p.scout.arrive_after = p.follower.arrive_after = paramInt("arrive_after", v); },
                         [](const TrialParams& p) { return std::to_string(p.scout.arrive_after); }});
  t.addChoice(
      "cut", std::vector<CutChoice>{CutChoice::Furthest, CutChoice::Nearest},
      [](auto& p) -> auto& { return p.follower.cut; });
  t.addInt(
      "max_skip", [](auto& p) -> auto& { return p.follower.max_skip; });
  t.addYesNo(
      "spent", [](auto& p) -> auto& { return p.follower.spent; });
  t.addYesNo(
      "bypass_final_arc", [](auto& p) -> auto& { return p.follower.bypass_final_arc; });
  t.addDouble(
      "slip", [](auto& p) -> auto& { return p.sim.slip; });
  t.addInt(
      "home_walk_cap", [](auto& p) -> auto& { return p.follower.home_walk_cap; });
  t.addYesNo(
      "search_last_side", [](auto& p) -> auto& { return p.follower.search_last_side; });
  t.addYesNo(
      "search_keeps_phase", [](auto& p) -> auto& { return p.follower.search_keeps_phase; });
  t.addInt(
      "target_lookback", [](auto& p) -> auto& { return p.follower.target_lookback; });
  t.addInt(
      "target_memory", [](auto& p) -> auto& { return p.follower.target_memory; });
  t.addInt(
      "backtrack_after", [](auto& p) -> auto& { return p.follower.backtrack_after; });
  t.addInt(
      "wall_follow", [](auto& p) -> auto& { return p.follower.wall_follow; });
  t.addInt(
      "wall_hug", [](auto& p) -> auto& { return p.follower.wall_hug; });
  t.addYesNo(
      "retry_other_side", [](auto& p) -> auto& { return p.follower.retry_other_side; });
  t.addYesNo(
      "side_bypass", [](auto& p) -> auto& { return p.follower.side_bypass; });
  t.addDouble(
      "view_range", [](auto& p) -> auto& { return p.sim.sensors.view_range; });
  t.addYesNo(
      "occlusion", [](auto& p) -> auto& { return p.sim.sensors.occlusion; });
  // The follower's odometry turns as the robot does.
  t.add("turn_step",
        {ParamType::Double,
         {},
         [](TrialParams& p, const ParamValue& v)
         { p.sim.kinematics.turn_step_deg = p.follower.behaviours.turn_step_deg = paramDouble("turn_step", v); },
         [](const TrialParams& p) { return paramNumberText(p.sim.kinematics.turn_step_deg); }});
  t.addChoice(
      "sensing", std::vector<Sensing>{Sensing::Truth, Sensing::Camera}, [](auto& p) -> auto& { return p.sim.sensing; });
  t.addInt(
      "image_width", [](auto& p) -> auto& { return p.sim.camera.width; });
  t.addInt(
      "image_height", [](auto& p) -> auto& { return p.sim.camera.height; });
  t.addDouble(
      "image_noise", [](auto& p) -> auto& { return p.sim.camera.pixel_noise; });
  t.addDouble(
      "image_blur", [](auto& p) -> auto& { return p.sim.camera.blur; });
  t.addDouble(
      "image_gain", [](auto& p) -> auto& { return p.sim.camera.gain; });
  t.addDouble(
      "image_hue_shift", [](auto& p) -> auto& { return p.sim.camera.hue_shift_deg; });
  t.addDouble(
      "bearing_noise", [](auto& p) -> auto& { return p.sim.sensors.bearing_noise_deg; });
  t.addDouble(
      "distance_noise", [](auto& p) -> auto& { return p.sim.sensors.distance_noise_pct; });
  t.addDouble(
      "colour_confusion", [](auto& p) -> auto& { return p.sim.sensors.colour_confusion_prob; });
  t.addInt(
      "walk_run_min", [](auto& p) -> auto& { return p.scout.walk.run_min; });
  t.addInt(
      "walk_run_max", [](auto& p) -> auto& { return p.scout.walk.run_max; });
  t.addInt(
      "walk_turn_min", [](auto& p) -> auto& { return p.scout.walk.turn_min; });
  t.addInt(
      "walk_turn_max", [](auto& p) -> auto& { return p.scout.walk.turn_max; });
  // Both robots share the Reflex settings.
  const auto reflex = [&t](const std::string& key, int ReflexParams::*field)
  {
    t.add(key, {ParamType::Int,
                {},
                [key, field](TrialParams& p, const ParamValue& v)
                { p.scout.reflex.*field = p.follower.reflex.*field = paramInt(key, v); },
                [field](const TrialParams& p) { return std::to_string(p.scout.reflex.*field); }});
  };
  reflex("reflex_back_min", &ReflexParams::back_min);
  reflex("reflex_back_max", &ReflexParams::back_max);
  reflex("reflex_turn_min", &ReflexParams::turn_min);
  reflex("reflex_turn_max", &ReflexParams::turn_max);
  reflex("reflex_fwd_min", &ReflexParams::fwd_min);
  reflex("reflex_fwd_max", &ReflexParams::fwd_max);
  t.addInt(
      "reflex_back_cap", [](auto& p) -> auto& { return p.follower.reflex_back_cap; });
  t.addInt(
      "reflex_turn_cap", [](auto& p) -> auto& { return p.follower.reflex_turn_cap; });
  t.addDouble(
      "moveto_reach", [](auto& p) -> auto& { return p.follower.behaviours.moveto_reach; });
  t.addDouble(
      "bypass_far", [](auto& p) -> auto& { return p.follower.behaviours.bypass_far; });
  t.addDouble(
      "bypass_clearance", [](auto& p) -> auto& { return p.follower.behaviours.bypass_clearance; });
  t.addInt(
      "around_fwd", [](auto& p) -> auto& { return p.follower.behaviours.around_fwd; });
  t.addInt(
      "around_turn", [](auto& p) -> auto& { return p.follower.behaviours.around_turn; });
  t.addInt(
      "around_growth", [](auto& p) -> auto& { return p.follower.behaviours.around_growth; });
  t.addChoice(
      "around", std::vector<AroundShape>{AroundShape::Spiral, AroundShape::Closed, AroundShape::Expected},
      [](auto& p) -> auto& { return p.follower.behaviours.around; });
  return t;
}

const Table& table()
{
  static const Table t = buildTable();
  return t;
}
}  // namespace

void setTrialParam(TrialParams& p, const std::string& key, const std::string& value)
{
  table().setText(p, key, value);
}

void setTrialParam(TrialParams& p, const std::string& key, const ParamValue& value)
{
  table().setValue(p, key, value);
}

void applyTrialSpec(TrialParams& p, const std::string& spec)
{
  table().applySpec(p, spec);
  p.validate();
}

const std::vector<std::string>& trialParamKeys()
{
  static const std::vector<std::string> keys = table().keys();
  return keys;
}

ParamType trialParamType(const std::string& key)
{
  return table().entry(key).type;
}

std::vector<std::pair<std::string, std::string>> trialParamValues(const TrialParams& p)
{
  return table().values(p);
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
