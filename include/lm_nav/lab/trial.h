// One trial of the paper's experiment (method section 9): the scout's mission, then, when it found
// the target, the follower's on its packed route; each robot homes afterwards with homing on.
#ifndef LM_NAV_LAB_TRIAL_H
#define LM_NAV_LAB_TRIAL_H

#include <string>

#include "lm_nav/core/mission_run.h"
#include "lm_nav/core/trial_params.h"
#include "lm_nav/core/world.h"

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

/// CSV header and one row of a trial's figures.
std::string trialCsvHeader();
std::string trialCsvRow(const TrialResult& r, const std::string& kind = "");

}  // namespace core
}  // namespace lm_nav

#endif  // LM_NAV_LAB_TRIAL_H
