// One trial of the paper's experiment (method section 9): the scout's mission, then, when it found
// the target, the follower's on its packed route; each robot homes afterwards with homing on.
#ifndef LM_NAV_LAB_TRIAL_H
#define LM_NAV_LAB_TRIAL_H

#include <memory>
#include <string>
#include <vector>

#include "lm_nav/core/mission_run.h"
#include "lm_nav/core/route_codec.h"
#include "lm_nav/core/trial_params.h"
#include "lm_nav/core/world.h"
#include "lm_nav/lab/baselines.h"
#include "lm_nav/lab/off_route.h"
#include "lm_nav/lab/search_split.h"
#include "lm_nav/vision/camera.h"

namespace lm_nav
{
namespace lab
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

/// One follower's run on the scout's route (or beside it, for a baseline).
struct FollowerOutcome
{
  FollowerKind kind = FollowerKind::Route;
  bool success = false;  ///< it reached the target within its budget
  int steps = 0;
  int lost_ticks = 0;  ///< ticks spent searching (AroundL/AroundR)
  /// The route follower's search ticks by what lay ahead on its route (ground truth, for the
  /// report only; zero for the other followers).
  SearchSplit search;
  /// Ticks farther than kOffRouteCells from every cell of the scout's outbound path (ground truth,
  /// for the report only; every follower: what its search or its route did to where it went).
  int off_route_ticks = 0;
  /// Ticks with no landmark of the route in view (ground truth, for the report only; every
  /// follower, so `none` and `walk` too are judged against the route's landmarks).
  int blind_ticks = 0;
  bool success_in_remaining = false;  ///< reached within max_ticks - scout_steps, the paper's accounting
  bool home_run = false;              ///< homing was attempted
  bool homed = false;
  int home_steps = 0;
  core::Episode run;
  core::Episode home;
};

struct TrialResult
{
  uint64_t seed = 0;
  bool scout_found = false;
  int scout_steps = 0;
  size_t raw_points = 0;
  size_t packed_points = 0;
  RouteClass route_class = RouteClass::Short;
  bool scout_home_run = false;  ///< homing was attempted
  bool scout_homed = false;
  int scout_home_steps = 0;
  /// The scout's outbound steps with no landmark of its own route in view (ground truth): the
  /// blind share a follower repeating its path exactly would have.
  int scout_blind_ticks = 0;

  /// What the route costs on the wire (zero when there is no route or it cannot be encoded).
  core::WireCost wire;

  core::ScoutRun scout;
  core::Episode scout_home;
  /// One per follower asked for, in that order; empty when the scout did not find the target.
  std::vector<FollowerOutcome> followers;

  /// The outcome of follower `kind`, or nullptr when it did not run.
  const FollowerOutcome* follower(FollowerKind kind) const;
};

/// The scout's figures of `r` (found, steps, route class, homing) from its mission's legs.
void setScoutFigures(TrialResult& r, const core::MissionRun& scout);
/// A follower's figures from its mission's legs; `scout_steps` and `max_ticks` for the paper's
/// accounting (success within what the scout left). The judged-from-the-trajectory figures
/// (search split, off-route and blind ticks) are the caller's.
FollowerOutcome followerOutcome(FollowerKind kind, const core::MissionRun& run, int scout_steps, int max_ticks);

/// `params` with a camera for its simulators when sensing=camera and it has none (the core has no
/// camera of its own); `perception`, when given, collects how the camera's detections matched the
/// truth. Otherwise `params` as they are.
core::TrialParams withSensing(const core::TrialParams& params,
                              std::shared_ptr<vision::PerceptionStats> perception = nullptr);

/// Runs one trial on `world` (which must have a target): the scout, then each of `followers` on
/// its route from home. Deterministic in (world, params, seed); each follower's result does not
/// depend on which others run.
TrialResult runTrial(const core::World& world, const core::TrialParams& params, uint64_t seed,
                     const std::vector<FollowerKind>& followers = {FollowerKind::Route});

/// CSV header and the rows of a trial's figures: one per follower, or one with an empty follower
/// when the scout found no route.
std::string trialCsvHeader();
std::string trialCsvRows(const TrialResult& r, const std::string& kind = "", const std::string& extra = "");

}  // namespace lab
}  // namespace lm_nav

#endif  // LM_NAV_LAB_TRIAL_H
