// Every parameter of a trial (both robots' missions), and the one table that names them: the
// command-line tools, the presets and the ROS nodes all set them through it.
#ifndef LM_NAV_CORE_TRIAL_PARAMS_H
#define LM_NAV_CORE_TRIAL_PARAMS_H

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "lm_nav/core/follower.h"
#include "lm_nav/core/param_table.h"
#include "lm_nav/core/scout.h"
#include "lm_nav/core/simulator.h"

namespace lm_nav
{
namespace core
{
/// The largest max_ticks: a trial keeps every pose of both robots, so the budget bounds its memory
/// (about 50 MB at this limit).
constexpr int kMaxTicksLimit = 1000000;

struct TrialParams
{
  SimParams sim;
  ScoutParams scout;
  FollowerParams follower;
  int max_ticks = 1000;     ///< the scout's budget, each homing's, and the follower's with full_budget
  bool full_budget = true;  ///< the follower gets max_ticks (else what the scout left)
  bool homing = true;       ///< after success, the robot goes home by the reversed route
  void validate() const;
  /// The follower's budget after a scout that took `scout_steps` (method section 9).
  int followerBudget(int scout_steps) const;
};

/// Sets one parameter from text. Throws std::invalid_argument naming the key and the value:
/// "unknown trial parameter 'k'", "parameter 'k' = 'v': expected an integer".
void setTrialParam(TrialParams& params, const std::string& key, const std::string& value);
/// Sets one parameter from a typed value: an Int takes an integer, a Double a number, a YesNo a
/// boolean, a Choice a string; anything else is refused ("parameter 'k': expected a boolean, got
/// a string").
void setTrialParam(TrialParams& params, const std::string& key, const ParamValue& value);
/// "key=value,key=value" with setTrialParam(); the result is validated.
void applyTrialSpec(TrialParams& params, const std::string& spec);
/// The keys the table knows, sorted.
const std::vector<std::string>& trialParamKeys();
/// The type of `key`; throws std::invalid_argument for an unknown key.
ParamType trialParamType(const std::string& key);
/// Every parameter's value as setTrialParam() takes it, by key.
std::vector<std::pair<std::string, std::string>> trialParamValues(const TrialParams& params);
/// All of them as one "key=value,..." spec: applyTrialSpec() on it gives the same parameters back.
std::string trialParamSpec(const TrialParams& params);

}  // namespace core
}  // namespace lm_nav

#endif  // LM_NAV_CORE_TRIAL_PARAMS_H
