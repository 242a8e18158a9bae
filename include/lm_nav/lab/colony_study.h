// The colony's study (lm_colony): every arm (the colony and its baselines) on the same seeded
// worlds, over colony sizes, link losses and world variations; the runs' figures as CSV rows (a
// shard writes them, a merge reads them back), and the summaries, report and plot tables made
// from the rows alone.
#ifndef LM_NAV_LAB_COLONY_STUDY_H
#define LM_NAV_LAB_COLONY_STUDY_H

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "lm_nav/core/trial_params.h"
#include "lm_nav/lab/colony.h"
#include "lm_nav/lab/experiment.h"
#include "lm_nav/lab/generator.h"

namespace lm_nav
{
namespace lab
{
/// The colony's default world: generator keys (a nest in a corner, food 60-90 cells away).
constexpr const char* kColonyWorld =
    "obstacles=yes,home=5:5,target_min_distance=60,target_max_distance=90,sources=3,source_amount=200";
/// The colony's robots' parameters from a trial's: a scout random-walks far for food 60-90 cells
/// away, so every leg's budget is at least kColonyLegBudget (the trial's is 1000).
constexpr int kColonyLegBudget = 2000;
core::TrialParams colonyRobots(core::TrialParams params);

/// The most runs one study plans (every row is kept until the report), and the most points of a
/// run's food-over-time series.
constexpr size_t kMaxColonyRuns = 1000000;
constexpr int kMaxSeriesPoints = 10000;

/// One arm of the study: a strategy with the robots' parameters it runs with.
struct ColonyArm
{
  std::string name;  ///< "shared", "paper" (shared with the paper's preset), "private", "search", "oracle"
  ColonyStrategy strategy = ColonyStrategy::Shared;
  bool paper = false;  ///< the robots take the paper preset's parameters
};
/// The arms by name, in the study's order; throws std::invalid_argument naming an unknown or
/// repeated one.
std::vector<ColonyArm> parseColonyArms(const std::string& list);
/// Every arm, in the order the report gives them.
std::string allColonyArms();

/// One generator key varied over values at the headline colony size ("sources", {"1", "3"}).
/// The key `band` takes "LO-HI" and sets target_min_distance and target_max_distance.
using ColonyVariation = std::pair<std::string, std::vector<std::string>>;

struct ColonyStudyParams
{
  GeneratorParams world;
  /// When set, every run is on this world (a world file with food sources): the seeds vary the
  /// robots only, and there are no variations.
  std::shared_ptr<const core::World> fixed_world;
  core::TrialParams trial;
  core::TrialParams paper;  ///< the paper preset's, for the "paper" arm
  ColonyParams colony;      ///< its foragers and link loss are the study's to set
  std::vector<ColonyArm> arms = parseColonyArms(allColonyArms());
  std::vector<int> foragers = {1, 2, 4, 8, 16, 32};
  int headline_foragers = 8;                ///< the size the losses and variations run at
  std::vector<double> losses = {0.0};       ///< "shared" at the headline size, one set per share
  std::vector<ColonyVariation> variations;  ///< every arm at the headline size, per value
  int seeds = 20;
  uint64_t first_seed = 1;
  int jobs = 1;
  int shard_index = 1;
  int shard_count = 1;
  int series_step = 100;  ///< the food-over-time table's resolution, ticks
  void validate() const;
};

/// One run of the study: which arm, size, loss, variation and seed.
struct ColonyRunSpec
{
  std::string arm;
  int foragers = 0;
  double loss = 0.0;
  std::string vary_key;  ///< empty: the base world
  std::string vary_value;
  uint64_t seed = 0;
};
/// What names a run uniquely (its arm, size, loss as exact text, variation and seed).
std::string colonyRunKey(const ColonyRunSpec& spec);
/// Every run of the study, in the order the rows come: sizes, then losses, then variations, each
/// by arm, then seed. A shard runs the contiguous part of each set of seeds shardTrials() gives it.
std::vector<ColonyRunSpec> planColonyRuns(const ColonyStudyParams& params);

/// What the report reads of one run.
struct ColonyRow
{
  ColonyRunSpec spec;
  int ticks = 0;
  int robots = 0;
  int delivered = 0;
  int first_delivery = -1;
  int scout_trips = 0;
  int forage_trips = 0;
  int failed_trips = 0;
  int lost = 0;
  double idle_share = 0.0;
  double scout_idle_share = 0.0;    ///< of the K robots numbered first (the scouts, in the shared colony)
  double forager_idle_share = 0.0;  ///< of the others
  int door_waits = 0;
  double mean_scout_trip = 0.0;   ///< ticks, over the searches that came home
  double mean_forage_trip = 0.0;  ///< ticks, over the foraging trips that came home
  int routes_stored = 0;
  int stale_retired = 0;
  double mean_stale_life = 0.0;
  int false_stale = 0;
  int stale_at_end = 0;
  int64_t link_transfers = 0;
  int64_t link_delivered = 0;
  int64_t link_damaged = 0;
  int64_t link_damaged_refused = 0;
  int corrupt_followed = 0;
  std::vector<int> series;  ///< units delivered by every series_step ticks
  double throughput() const
  {
    return ticks > 0 ? 1000.0 * delivered / ticks : 0.0;
  }
};

/// The world of a run: the fixed world, or the base generator parameters with the run's
/// variation, seeded by its seed.
core::World colonyWorld(const ColonyStudyParams& params, const ColonyRunSpec& spec, WorldGenerator& generator);
/// Runs the shard's runs on params.jobs threads; progress(done, total) after each.
std::vector<ColonyRow> runColonyStudy(const ColonyStudyParams& params,
                                      const std::function<void(size_t, size_t)>& progress = {});

/// The rows as CSV (runs.csv), and back: a line that does not parse is refused naming the file,
/// line and column.
std::string colonyRowsCsv(const std::vector<ColonyRow>& rows);
std::vector<ColonyRow> parseColonyRowsCsv(const std::string& text, const std::string& file);

/// The mean over the seeds of a cell, with its 95 % interval (normal, 1.96 standard errors).
Estimate meanOf(const std::vector<double>& values);
/// The ratio of two arms' summed deliveries over the same seeds, with a 95 % interval from 2000
/// bootstrap resamples of the seeds (a fixed stream: the same rows give the same interval).
struct Ratio
{
  double value = 0.0;
  double lo = 0.0;
  double hi = 0.0;
  size_t n = 0;
};
Ratio pairedRatio(const std::vector<double>& a, const std::vector<double>& b);

/// The summary table (summary.csv): per size, loss and variation, per arm, the figures with
/// intervals and the ratios to the search baseline and to the oracle.
std::string colonySummaryCsv(const std::vector<ColonyRow>& rows);
/// Units delivered over time at the headline size, per arm (food_over_time.csv).
std::string colonyFoodCsv(const ColonyStudyParams& params, const std::vector<ColonyRow>& rows);
/// The report (report.md): the headline, the sizes, the losses, the variations, the goals.
std::string colonyReport(const ColonyStudyParams& params, const std::vector<ColonyRow>& rows);
/// The headline lines the main job prints.
std::string colonyHeadline(const ColonyStudyParams& params, const std::vector<ColonyRow>& rows);

}  // namespace lab
}  // namespace lm_nav

#endif  // LM_NAV_LAB_COLONY_STUDY_H
