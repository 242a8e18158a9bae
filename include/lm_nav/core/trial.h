// One trial of the paper's experiment (section 9): the scout finds the target, its packed route goes
// to a follower that starts at home with the same heading; optionally both robots home afterwards.
#ifndef LM_NAV_CORE_TRIAL_H
#define LM_NAV_CORE_TRIAL_H

#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "lm_nav/core/follower.h"
#include "lm_nav/core/scout.h"

namespace lm_nav
{
namespace core
{
/// Route classes by the scout's step count.
enum class RouteClass
{
  Short,   ///< up to 150 steps
  Medium,  ///< 151 to 250
  Long     ///< over 250
};
const char* toString(RouteClass c);
RouteClass routeClassOf(int scout_steps);

struct TrialParams
{
  SimParams sim;
  ScoutParams scout;
  FollowerParams follower;
  int max_ticks = 1000;     ///< the scout's budget, and the follower's with full_budget
  bool full_budget = true;  ///< the follower gets max_ticks (else what the scout left)
  bool homing = true;       ///< after success, the follower (and the scout) go home
  void validate() const;
};

struct TrialResult
{
  uint64_t seed = 0;
  bool scout_found = false;
  int scout_steps = 0;
  size_t raw_points = 0;
  size_t packed_points = 0;
  bool success = false;  ///< the follower reached the target
  int follower_steps = 0;
  RouteClass route_class = RouteClass::Short;
  bool scout_home_run = false;  ///< homing was attempted
  bool scout_homed = false;
  int scout_home_steps = 0;
  bool follower_home_run = false;
  bool follower_homed = false;
  int follower_home_steps = 0;

  ScoutRun scout;
  Episode follower;
  Episode scout_home;
  Episode follower_home;
};

/// Runs one trial on `world` (which must have a target). Deterministic in (world, params, seed).
TrialResult runTrial(const World& world, const TrialParams& params, uint64_t seed);

/// Sets one trial parameter from text; keys: max_ticks, full_budget, homing, reach, cut
/// (furthest|nearest), view_range, occlusion, turn_step, bearing_noise, distance_noise,
/// colour_confusion, walk_run_min/max, walk_turn_min/max, reflex_back_min/max,
/// reflex_turn_min/max, reflex_fwd_min/max, moveto_reach, bypass_far, bypass_clearance,
/// around_fwd, around_turn, around_growth. Throws std::invalid_argument naming the key and value.
void setTrialParam(TrialParams& params, const std::string& key, const std::string& value);
/// "key=value,key=value" with setTrialParam(); the result is validated.
void applyTrialSpec(TrialParams& params, const std::string& spec);
/// The keys setTrialParam() knows.
const std::vector<std::string>& trialParamKeys();
/// Every parameter's value as setTrialParam() takes it, by key.
std::vector<std::pair<std::string, std::string>> trialParamValues(const TrialParams& params);
/// All of them as one "key=value,..." spec: applyTrialSpec() on it gives the same parameters back.
std::string trialParamSpec(const TrialParams& params);

/// The trial's picture (like the paper's figure 5): the world, the scout's trajectory in orange, the
/// follower's in blue, the step counts in a caption under `title`.
cv::Mat renderTrial(const World& world, const TrialResult& result, const std::string& title);

/// CSV header and one row of a trial's figures.
std::string trialCsvHeader();
std::string trialCsvRow(const TrialResult& r, const std::string& kind = "");

}  // namespace core
}  // namespace lm_nav

#endif  // LM_NAV_CORE_TRIAL_H
