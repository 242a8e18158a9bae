// The paper's experiment in batch (section 9): seeded trials on each kind of generated world, and
// the Table 3 summary of them.
#ifndef LM_NAV_LAB_EXPERIMENT_H
#define LM_NAV_LAB_EXPERIMENT_H

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "lm_nav/lab/generator.h"
#include "lm_nav/lab/trial.h"

namespace lm_nav
{
namespace lab
{
/// One kind of world: obstacles yes/no x landmarks regular/irregular.
struct WorldKind
{
  bool obstacles = false;
  LandmarkLayout layout = LandmarkLayout::Regular;
  std::string label;         ///< names a fixed world instead of the generated kind
  std::string name() const;  ///< the label, else e.g. "obstacles=yes,landmarks=irregular"
};
/// The four kinds of Table 3, in its order.
std::vector<WorldKind> tableKinds();

enum class TopologyMix
{
  Bounded,
  Torus,
  Mixed  ///< alternating by trial, as the paper ran both
};

struct ExperimentParams
{
  GeneratorParams world;  ///< base generator settings; obstacles and layout come from the kind
  core::TrialParams trial;
  std::vector<FollowerKind> followers = {FollowerKind::Route};  ///< each runs on every route
  std::vector<WorldKind> kinds = tableKinds();
  int trials_per_kind = 50;
  uint64_t first_seed = 1;
  TopologyMix topology = TopologyMix::Mixed;
  int jobs = 1;  ///< worker threads; results do not depend on it
  /// When set, every trial runs on this world (seeds vary the robots only) and `kinds` must hold
  /// the one kind that describes it.
  std::shared_ptr<const core::World> fixed_world;
  /// Only part shard_index (1-based) of shard_count runs: see shardTrials.
  int shard_index = 1;
  int shard_count = 1;
  /// With sensing=camera: when set, how the camera's detections matched the truth, over the batch.
  std::shared_ptr<vision::PerceptionStats> perception;
  void validate() const;
};

/// The trials (indices from 0, per kind) that shard `index` of `count` runs: the contiguous block
/// floor((index - 1) * trials / count) up to floor(index * trials / count), excluded. The shards
/// of one count cover every trial once, in order; a shard may be empty when count > trials.
std::pair<size_t, size_t> shardTrials(size_t trials, int index, int count);

/// A trial's figures with its kind; the trajectories and traces are dropped to keep batches small.
struct TrialRow
{
  WorldKind kind;
  core::Topology topology = core::Topology::Bounded;
  TrialResult result;
};

/// Trial `i` of an experiment (0 to kinds x trials_per_kind - 1, kind by kind): its kind, seed and
/// topology, and its world (the fixed one, or generated from the seed). runExperiment and the ROS
/// batch driver both take their trials from here.
struct ExperimentTrial
{
  WorldKind kind;
  uint64_t seed = 0;
  core::Topology topology = core::Topology::Bounded;
  std::shared_ptr<const core::World> world;
};
/// A `generator` given keeps its tables from one call to the next (the same worlds).
ExperimentTrial experimentTrial(const ExperimentParams& params, size_t i, WorldGenerator* generator = nullptr);

/// trials.csv: the trial CSV with a topology column, one row per trial and follower, in `rows`' order.
std::string trialsCsv(const std::vector<TrialRow>& rows);

/// Runs trials_per_kind trials on each kind (of them, the shard's). Trial i of kind k has seed
/// first_seed + i, which seeds both its world and its robots, so any row can be rerun alone with
/// lm_trial. `progress` (may be empty) is called after each finished trial with the count done and
/// the total.
std::vector<TrialRow> runExperiment(const ExperimentParams& params,
                                    const std::function<void(size_t, size_t)>& progress = {});

/// Mean and 95 % confidence half-width.
struct Estimate
{
  double mean = 0.0;
  double ci95 = 0.0;
  size_t n = 0;
};

/// The Table 3 figures of a group of trials (only trials whose scout found the target count).
struct GroupStats
{
  size_t trials = 0;          ///< trials with a route
  size_t scout_failures = 0;  ///< trials whose scout never found the target (not counted above)
  size_t successes = 0;
  Estimate packed_pct;              ///< |P'| / |P| in %, per trial
  Estimate step_change_pct;         ///< follower / scout steps in %, mean over successful trials
  double step_change_median = 0.0;  ///< its median (a few long searches lift the mean on short routes)
  double step_total_pct = 0.0;      ///< sum of follower steps / sum of scout steps, successful trials
  Estimate failure_pct;             ///< share of trials in which the follower missed the target
  size_t homing_trials = 0;         ///< scout homing attempts
  size_t scout_homed = 0;
  size_t follower_homing_trials = 0;
  size_t follower_homed = 0;
  size_t success_in_remaining = 0;  ///< successes within max_ticks - scout_steps
  double lost_share_pct = 0.0;      ///< follower ticks spent searching / all follower ticks
  double off_route_pct = 0.0;       ///< follower ticks off the scout's path / all follower ticks
  double blind_pct = 0.0;           ///< follower ticks with no route landmark in view / all follower ticks
  double scout_blind_pct = 0.0;     ///< the same for the scouts' outbound steps on these routes
  SearchSplit search;               ///< the search ticks by what lay ahead (route follower only)
};

/// The rows of `kind` (all when null) and, when `cls` is set, of that route class (only rows with
/// a route then).
std::vector<const TrialRow*> selectRows(const std::vector<TrialRow>& rows, const WorldKind* kind,
                                        const RouteClass* cls);
/// One number with a printf format ("%.1f"), for reports.
std::string formatNumber(const char* format, double v);
/// Whether `list` has follower `k`.
bool hasFollower(const std::vector<FollowerKind>& list, FollowerKind k);
/// A report's rows: each kind of `kinds`, then nullptr for all of them together.
std::vector<const WorldKind*> kindsThenAll(const std::vector<WorldKind>& kinds);
/// Success % of a group and its 95 % interval ("98.3 +- 0.6", with `plus_minus` between), or "-"
/// when the group has no trial with a route.
std::string successText(const GroupStats& s, const char* plus_minus = "+-");

/// The figures of follower `follower` over `rows`.
GroupStats summarise(const std::vector<const TrialRow*>& rows, FollowerKind follower = FollowerKind::Route);
/// Route gain: success of `a` minus success of `b` on the same trials, in points, with a 95 %
/// interval of the paired differences.
Estimate successGain(const std::vector<const TrialRow*>& rows, FollowerKind a, FollowerKind b);

/// One row of Table 3 as the paper gives it.
struct PaperRow
{
  bool obstacles = false;
  LandmarkLayout layout = LandmarkLayout::Regular;
  RouteClass route_class = RouteClass::Short;
  double packed_pct = 0.0;
  double step_change_pct = 0.0;
  double failure_pct = 0.0;
};
/// The largest paper table read, in bytes (refused unread above it): twelve rows take about 300.
constexpr long kMaxPaperTableBytes = 64 * 1024;
/// Reads the paper's table (obstacles,landmarks,route_class,packed_length_pct,step_change_pct,
/// failure_pct): that header, then one row per cell of Table 3, each of the 12 once, in any order;
/// figures plain decimal numbers, packed and failure from 0 to 100, the step change from 0 to
/// 10000. Throws std::runtime_error naming the file, the line and the field.
std::vector<PaperRow> loadPaperTable(const std::string& path);

/// Table 3 beside the paper: one line per kind, route class and follower, CSV.
std::string table3Csv(const std::vector<TrialRow>& rows, const std::vector<PaperRow>& paper,
                      const std::vector<FollowerKind>& followers = {FollowerKind::Route});
/// A readable report: per kind, then per kind and route class, ours beside the paper's.
std::string experimentReport(const std::vector<TrialRow>& rows, const std::vector<PaperRow>& paper,
                             const ExperimentParams& params);

}  // namespace lab
}  // namespace lm_nav

#endif  // LM_NAV_LAB_EXPERIMENT_H
