// Studies over batches of trials: sweeps of one parameter, and the deviations from the paper,
// each set back to the paper's value in turn. Every batch runs on the same seeds.
#ifndef LM_NAV_LAB_STUDIES_H
#define LM_NAV_LAB_STUDIES_H

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "lm_nav/lab/experiment.h"

namespace lm_nav
{
namespace lab
{
/// Sets one swept value on a copy of the batch: a trial parameter, a generator parameter, or
/// target_distance=LO-HI (the target's distance from home, cells; on bounded worlds with home at
/// (5, 5), so that every band exists). A view_range shorter than the lattice allows makes the
/// lattice denser (spacing <= view_range). Throws std::invalid_argument
/// naming the key and the value.
ExperimentParams withSweepValue(const ExperimentParams& params, const std::string& key, const std::string& value);

/// "KEY=V1,V2,..." to the key and its values; throws std::invalid_argument for a malformed one.
std::pair<std::string, std::vector<std::string>> parseSweep(const std::string& spec);
/// Several sweeps separated by ';', each value checked against `params`
/// with withSweepValue(); throws std::invalid_argument naming the sweep or value.
std::vector<std::pair<std::string, std::vector<std::string>>> parseSweeps(const ExperimentParams& params,
                                                                          const std::string& spec);

struct SweepPoint
{
  std::string value;
  std::vector<TrialRow> rows;
};

/// One line per value, follower and kind (and "all"): key, value, follower, kind, trials, success,
/// its 95 % interval, step change, lost share.
std::string sweepCsv(const std::string& key, const std::vector<SweepPoint>& points, const ExperimentParams& params);

/// One deviation from the paper: a parameter at lm_nav's value and at the paper's.
struct Deviation
{
  std::string key;
  std::string ours;
  std::string paper;
  std::vector<TrialRow> rows;  ///< the batch with only this key at the paper's value
};

/// The deviations table: success (route follower, all kinds) at lm_nav's defaults and with each
/// deviation set back to the paper's value, with 95 % intervals and the paired difference.
std::string deviationsTable(const std::vector<TrialRow>& defaults, const std::vector<Deviation>& deviations,
                            bool markdown);

/// One of the follower's rules beyond the paper: its name, its parameter and the value that
/// removes it.
struct FollowerRule
{
  std::string name;
  std::string key;
  std::string off;
};
/// The rules the ablation removes in turn.
const std::vector<FollowerRule>& followerRules();

/// The rules in use (parameter not already at its off value), in followerRules() order, as
/// deviations without rows: `ours` the value in `trial`, `paper` the value that removes the rule.
std::vector<Deviation> ablationRules(const core::TrialParams& trial);

/// The ablation: per rule in use (its parameter not already at its off value), the batch
/// (follower route) with that rule alone removed, on the same seeds. `progress` gives each
/// batch's progress callback from its name. In the Deviation, `paper` holds the off value.
std::vector<Deviation> runAblation(
    const ExperimentParams& params,
    const std::function<std::function<void(size_t, size_t)>(const std::string&)>& progress);

/// The ablation table: success with all rules and with each removed, 95 % intervals, the paired
/// change.
std::string ablationTable(const std::vector<TrialRow>& all_rules, const std::vector<Deviation>& ablation,
                          bool markdown);

}  // namespace lab
}  // namespace lm_nav

#endif  // LM_NAV_LAB_STUDIES_H
