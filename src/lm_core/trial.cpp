#include "lm_nav/core/trial.h"

#include "lm_nav/core/param_text.h"
#include "lm_nav/core/render.h"

#include <cstdio>
#include <map>
#include <sstream>
#include <stdexcept>

namespace lm_nav
{
namespace core
{
const char* toString(RouteClass c)
{
  switch (c)
  {
    case RouteClass::Short:
      return "short";
    case RouteClass::Medium:
      return "medium";
    case RouteClass::Long:
      return "long";
  }
  return "?";
}

RouteClass routeClassOf(int steps)
{
  if (steps <= 150)
    return RouteClass::Short;
  if (steps <= 250)
    return RouteClass::Medium;
  return RouteClass::Long;
}

void TrialParams::validate() const
{
  sim.validate();
  scout.validate();
  follower.validate();
  if (max_ticks < 1)
    throw std::invalid_argument("parameter 'max_ticks' = " + std::to_string(max_ticks) + ": must be >= 1");
}

TrialResult runTrial(const World& world, const TrialParams& params, uint64_t seed)
{
  params.validate();
  if (!world.target())
    throw std::invalid_argument("runTrial: the world has no target");
  TrialResult r;
  r.seed = seed;
  r.scout = runScout(world, params.sim, params.scout, params.max_ticks, seed);
  r.scout_found = r.scout.found;
  r.scout_steps = r.scout.steps;
  r.raw_points = r.scout.raw.size();
  r.packed_points = r.scout.packed.size();
  r.route_class = routeClassOf(r.scout_steps);
  if (!r.scout_found)
    return r;

  const Target& target = *world.target();
  const Home& home = world.home();
  const int budget = params.full_budget ? params.max_ticks : params.max_ticks - r.scout_steps;
  const int turn = turnRoundTicks(params.sim.kinematics);
  if (params.homing)
  {
    r.scout_home =
        runFollower(world, params.sim, params.follower, r.scout.packed.reversedPlan(), home.nest_colour, home.cell,
                    r.scout.trajectory.back(), params.max_ticks, seed, turn, kHomingSensorStream, kHomingControlStream);
    r.scout_home_run = true;
    r.scout_homed = r.scout_home.done;
    r.scout_home_steps = r.scout_home.steps;
  }
  r.follower =
      runFollower(world, params.sim, params.follower, r.scout.packed.plan(), target.colour, target.cell,
                  poseAt(home.cell, home.heading_deg), budget, seed, 0, kFollowerSensorStream, kFollowerControlStream);
  r.success = r.follower.done;
  r.follower_steps = r.follower.steps;
  if (params.homing && r.success)
  {
    // A different stream from the scout's homing, so the two are independent runs.
    r.follower_home = runFollower(world, params.sim, params.follower, r.scout.packed.reversedPlan(), home.nest_colour,
                                  home.cell, r.follower.trajectory.back(), params.max_ticks, seed ^ 0x5bd1e995ULL, turn,
                                  kHomingSensorStream, kHomingControlStream);
    r.follower_home_run = true;
    r.follower_homed = r.follower_home.done;
    r.follower_home_steps = r.follower_home.steps;
  }
  return r;
}

namespace
{
/// One trial parameter as text: how to set it and how to read it back.
struct TextParam
{
  std::function<void(TrialParams&, const std::string& key, const std::string& value)> set;
  std::function<std::string(const TrialParams&)> get;
};

std::string numberText(double v)
{
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.10g", v);
  return buf;
}

const std::map<std::string, TextParam>& textParams()
{
  static const std::map<std::string, TextParam> table = []
  {
    std::map<std::string, TextParam> t;
    // Accessors give the field to write; reading goes through a copy, as they take non-const params.
    auto i = [&t](const std::string& key, std::function<int&(TrialParams&)> field)
    {
      t[key] = {[field](TrialParams& p, const std::string& k, const std::string& v) { field(p) = parseIntParam(k, v); },
                [field](const TrialParams& p)
                {
                  TrialParams c = p;
                  return std::to_string(field(c));
                }};
    };
    auto d = [&t](const std::string& key, std::function<double&(TrialParams&)> field)
    {
      t[key] = {[field](TrialParams& p, const std::string& k, const std::string& v)
                { field(p) = parseDoubleParam(k, v); },
                [field](const TrialParams& p)
                {
                  TrialParams c = p;
                  return numberText(field(c));
                }};
    };
    auto b = [&t](const std::string& key, std::function<bool&(TrialParams&)> field)
    {
      t[key] = {[field](TrialParams& p, const std::string& k, const std::string& v)
                { field(p) = parseYesNoParam(k, v); },
                [field](const TrialParams& p)
                {
                  TrialParams c = p;
                  return std::string(field(c) ? "yes" : "no");
                }};
    };
    i("max_ticks", [](TrialParams& p) -> int& { return p.max_ticks; });
    b("full_budget", [](TrialParams& p) -> bool& { return p.full_budget; });
    b("homing", [](TrialParams& p) -> bool& { return p.homing; });
    // Both robots find their goal with the same reach.
    t["reach"] = {[](TrialParams& p, const std::string& k, const std::string& v)
                  { p.scout.reach = p.follower.reach = parseDoubleParam(k, v); },
                  [](const TrialParams& p) { return numberText(p.scout.reach); }};
    t["cut"] = {[](TrialParams& p, const std::string&, const std::string& v)
                {
                  if (v == "furthest")
                    p.follower.cut = CutChoice::Furthest;
                  else if (v == "nearest")
                    p.follower.cut = CutChoice::Nearest;
                  else
                    throw std::invalid_argument("parameter 'cut' = '" + v + "': expected furthest or nearest");
                },
                [](const TrialParams& p) { return std::string(toString(p.follower.cut)); }};
    d("view_range", [](TrialParams& p) -> double& { return p.sim.sensors.view_range; });
    b("occlusion", [](TrialParams& p) -> bool& { return p.sim.sensors.occlusion; });
    d("turn_step", [](TrialParams& p) -> double& { return p.sim.kinematics.turn_step_deg; });
    d("bearing_noise", [](TrialParams& p) -> double& { return p.sim.sensors.bearing_noise_deg; });
    d("distance_noise", [](TrialParams& p) -> double& { return p.sim.sensors.distance_noise_pct; });
    d("colour_confusion", [](TrialParams& p) -> double& { return p.sim.sensors.colour_confusion_prob; });
    i("walk_run_min", [](TrialParams& p) -> int& { return p.scout.walk.run_min; });
    i("walk_run_max", [](TrialParams& p) -> int& { return p.scout.walk.run_max; });
    i("walk_turn_min", [](TrialParams& p) -> int& { return p.scout.walk.turn_min; });
    i("walk_turn_max", [](TrialParams& p) -> int& { return p.scout.walk.turn_max; });
    // Both robots share the Reflex settings.
    auto reflex = [&t](const std::string& key, int ReflexParams::*field)
    {
      t[key] = {[field](TrialParams& p, const std::string& k, const std::string& v)
                { p.scout.reflex.*field = p.follower.reflex.*field = parseIntParam(k, v); },
                [field](const TrialParams& p) { return std::to_string(p.scout.reflex.*field); }};
    };
    reflex("reflex_back_min", &ReflexParams::back_min);
    reflex("reflex_back_max", &ReflexParams::back_max);
    reflex("reflex_turn_min", &ReflexParams::turn_min);
    reflex("reflex_turn_max", &ReflexParams::turn_max);
    reflex("reflex_fwd_min", &ReflexParams::fwd_min);
    reflex("reflex_fwd_max", &ReflexParams::fwd_max);
    d("moveto_reach", [](TrialParams& p) -> double& { return p.follower.behaviours.moveto_reach; });
    d("bypass_far", [](TrialParams& p) -> double& { return p.follower.behaviours.bypass_far; });
    d("bypass_clearance", [](TrialParams& p) -> double& { return p.follower.behaviours.bypass_clearance; });
    i("around_fwd", [](TrialParams& p) -> int& { return p.follower.behaviours.around_fwd; });
    i("around_turn", [](TrialParams& p) -> int& { return p.follower.behaviours.around_turn; });
    i("around_growth", [](TrialParams& p) -> int& { return p.follower.behaviours.around_growth; });
    return t;
  }();
  return table;
}
}  // namespace

void setTrialParam(TrialParams& p, const std::string& key, const std::string& value)
{
  const auto it = textParams().find(key);
  if (it == textParams().end())
    throw std::invalid_argument("unknown trial parameter '" + key + "'");
  it->second.set(p, key, value);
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
    for (const auto& kv : textParams())
      k.push_back(kv.first);
    return k;
  }();
  return keys;
}

cv::Mat renderTrial(const World& world, const TrialResult& r, const std::string& title)
{
  cv::Mat img = renderWorld(world);
  drawTrajectory(img, world, r.scout.trajectory, Rgb{240, 140, 20});
  drawTrajectory(img, world, r.follower.trajectory, Rgb{30, 90, 230});
  drawMarkers(img, world);
  drawCaption(img, title);
  drawCaption(img,
              "scout " + std::to_string(r.scout_steps) + " steps (orange), follower " +
                  std::to_string(r.follower_steps) + " steps (blue)",
              1);
  return img;
}

std::vector<std::pair<std::string, std::string>> trialParamValues(const TrialParams& p)
{
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& kv : textParams())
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

std::string trialCsvHeader()
{
  return "kind,seed,scout_found,scout_steps,raw_points,packed_points,follower_steps,success,route_class,"
         "scout_homed,scout_home_steps,follower_homed,follower_home_steps";
}

std::string trialCsvRow(const TrialResult& r, const std::string& kind)
{
  std::ostringstream os;
  os << kind << ',' << r.seed << ',' << (r.scout_found ? 1 : 0) << ',' << r.scout_steps << ',' << r.raw_points << ','
     << r.packed_points << ',' << r.follower_steps << ',' << (r.success ? 1 : 0) << ',' << toString(r.route_class)
     << ',' << (r.scout_homed ? 1 : 0) << ',' << r.scout_home_steps << ',' << (r.follower_homed ? 1 : 0) << ','
     << r.follower_home_steps;
  return os.str();
}

}  // namespace core
}  // namespace lm_nav
