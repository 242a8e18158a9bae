#include "lm_nav/lab/studies.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <stdexcept>

#include "lm_nav/core/param_text.h"

namespace lm_nav
{
namespace lab
{
using namespace core;

namespace
{

bool isTrialParam(const std::string& key)
{
  for (const std::string& k : trialParamKeys())
  {
    if (k == key)
      return true;
  }
  return false;
}

}  // namespace

std::vector<std::pair<std::string, std::vector<std::string>>> parseSweeps(const ExperimentParams& params,
                                                                          const std::string& spec)
{
  std::vector<std::pair<std::string, std::vector<std::string>>> sweeps;
  if (spec.empty())
    return sweeps;
  for (const std::string& item : splitList(spec, ';'))
  {
    sweeps.push_back(parseSweep(item));
    for (size_t i = 0; i + 1 < sweeps.size(); ++i)
    {
      if (sweeps[i].first == sweeps.back().first)
        throw std::invalid_argument("sweep '" + sweeps.back().first + "' given twice");
    }
    const auto& values = sweeps.back().second;
    for (size_t i = 0; i < values.size(); ++i)
    {
      if (std::find(values.begin(), values.begin() + i, values[i]) != values.begin() + i)
        throw std::invalid_argument("sweep '" + sweeps.back().first + "' value '" + values[i] + "' given twice");
    }
    for (const std::string& v : sweeps.back().second)
      withSweepValue(params, sweeps.back().first, v);
  }
  return sweeps;
}

ExperimentParams withSweepValue(const ExperimentParams& params, const std::string& key, const std::string& value)
{
  ExperimentParams p = params;
  if (key == "target_distance")
  {
    const size_t dash = value.find('-');
    if (dash == std::string::npos)
      throw std::invalid_argument("sweep 'target_distance' value '" + value + "': expected LO-HI, e.g. 20-40");
    setGeneratorParam(p.world, "target_min_distance", value.substr(0, dash));
    setGeneratorParam(p.world, "target_max_distance", value.substr(dash + 1));
    // Bounded worlds with home near a corner (off the lattice), so that every band of distances exists.
    p.topology = TopologyMix::Bounded;
    p.world.home = Cell{5, 5};
  }
  else if (isTrialParam(key))
  {
    setTrialParam(p.trial, key, value);
    // A shorter view needs a denser lattice to keep every cell in sight of a landmark.
    if (key == "view_range")
      p.world.spacing = std::min(p.world.spacing, static_cast<int>(p.trial.sim.sensors.view_range));
  }
  else
  {
    setGeneratorParam(p.world, key, value);
  }
  // The generator's checks see the view range the batch will give it.
  ExperimentParams check = p;
  useSensors(check.world, p.trial.sim.sensors);
  check.validate();
  return p;
}

std::pair<std::string, std::vector<std::string>> parseSweep(const std::string& spec)
{
  const size_t eq = spec.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 >= spec.size())
    throw std::invalid_argument("sweep '" + spec + "': expected KEY=V1,V2,...");
  std::vector<std::string> values;
  std::stringstream ss(spec.substr(eq + 1));
  std::string v;
  while (std::getline(ss, v, ','))
  {
    if (v.empty())
      throw std::invalid_argument("sweep '" + spec + "': an empty value");
    values.push_back(v);
  }
  return {spec.substr(0, eq), values};
}

std::string sweepCsv(const std::string& key, const std::vector<SweepPoint>& points, const ExperimentParams& params)
{
  std::ostringstream os;
  os << "key,value,follower,kind,trials,success_pct,success_ci95,step_change_pct,lost_share_pct\n";
  for (const SweepPoint& pt : points)
  {
    for (FollowerKind f : params.followers)
    {
      for (const WorldKind* k : kindsThenAll(params.kinds))
      {
        const GroupStats s = summarise(selectRows(pt.rows, k, nullptr), f);
        os << key << ',' << pt.value << ',' << toString(f) << ",\"" << (k ? k->name() : "all") << "\"," << s.trials
           << ',' << (s.trials ? formatNumber("%.1f", 100.0 - s.failure_pct.mean) : "") << ','
           << (s.trials ? formatNumber("%.1f", s.failure_pct.ci95) : "") << ','
           << (s.successes ? formatNumber("%.0f", s.step_change_pct.mean) : "") << ','
           << formatNumber("%.1f", s.lost_share_pct) << '\n';
      }
    }
  }
  return os.str();
}

namespace
{
std::string routeSuccess(const std::vector<TrialRow>& rows)
{
  return successText(summarise(selectRows(rows, nullptr, nullptr), FollowerKind::Route));
}

/// The change in success against `base`, paired by kind and seed: the same world and scout.
std::string pairedChange(const std::vector<TrialRow>& base_rows, const std::vector<TrialRow>& rows)
{
  std::map<std::pair<std::string, uint64_t>, bool> base;
  for (const TrialRow& r : base_rows)
  {
    if (const FollowerOutcome* f = r.result.follower(FollowerKind::Route))
      base[{r.kind.name(), r.result.seed}] = f->success;
  }
  double sum = 0, sum2 = 0;
  size_t n = 0;
  for (const TrialRow& r : rows)
  {
    const FollowerOutcome* f = r.result.follower(FollowerKind::Route);
    const auto it = base.find({r.kind.name(), r.result.seed});
    if (!f || it == base.end())
      continue;
    const double d = 100.0 * ((f->success ? 1 : 0) - (it->second ? 1 : 0));
    sum += d, sum2 += d * d, ++n;
  }
  if (n < 2)
    return std::string("-");
  const double mean = sum / n;
  const double var = (sum2 - n * mean * mean) / (n - 1);
  return formatNumber("%+.1f", mean) + " +- " + formatNumber("%.1f", 1.96 * std::sqrt(std::max(0.0, var) / n));
}
}  // namespace

std::string deviationsTable(const std::vector<TrialRow>& defaults, const std::vector<Deviation>& deviations,
                            bool markdown)
{
  std::ostringstream os;
  auto success = [](const std::vector<TrialRow>& rows) { return routeSuccess(rows); };
  auto paired = [&defaults](const std::vector<TrialRow>& rows) { return pairedChange(defaults, rows); };
  char line[256];
  if (markdown)
    os << "| parameter | lm_nav | paper | success % with the paper's value | change (points) |\n"
          "|---|---|---|---:|---:|\n| (lm_nav defaults) | | | "
       << success(defaults) << " | |\n";
  else
  {
    std::snprintf(line, sizeof(line), "%-18s %-8s %-8s %16s %16s\n", "parameter", "lm_nav", "paper", "success %",
                  "change");
    os << line;
    std::snprintf(line, sizeof(line), "%-18s %-8s %-8s %16s %16s\n", "(defaults)", "", "", success(defaults).c_str(),
                  "");
    os << line;
  }
  for (const Deviation& d : deviations)
  {
    if (markdown)
      os << "| `" << d.key << "` | " << d.ours << " | " << d.paper << " | " << success(d.rows) << " | "
         << paired(d.rows) << " |\n";
    else
    {
      std::snprintf(line, sizeof(line), "%-18s %-8s %-8s %16s %16s\n", d.key.c_str(), d.ours.c_str(), d.paper.c_str(),
                    success(d.rows).c_str(), paired(d.rows).c_str());
      os << line;
    }
  }
  return os.str();
}

const std::vector<FollowerRule>& followerRules()
{
  static const std::vector<FollowerRule> rules{
      {"home walk", "home_walk_cap", "0"},
      {"search towards the last side", "search_last_side", "no"},
      {"target look-back", "target_lookback", "0"},
      {"search keeps its phase", "search_keeps_phase", "no"},
      {"wall following to a seen target", "wall_follow", "0"},
      {"backtrack to an earlier record", "backtrack_after", "0"},
      {"retry search on the other side", "retry_other_side", "no"},
      {"bypass FL/FR on their side", "side_bypass", "no"},
      {"follower Reflex back-off cap", "reflex_back_cap", "0"},
      {"follower Reflex turn cap", "reflex_turn_cap", "0"},
      {"bounded cut", "max_skip", "-1"},
  };
  return rules;
}

std::vector<Deviation> ablationRules(const TrialParams& trial)
{
  std::vector<Deviation> out;
  const auto values = trialParamValues(trial);
  for (const FollowerRule& rule : followerRules())
  {
    Deviation d;
    d.key = rule.key;
    d.paper = rule.off;
    for (const auto& kv : values)
      d.ours = kv.first == rule.key ? kv.second : d.ours;
    if (d.ours != rule.off)  // a rule not in use has nothing to remove
      out.push_back(std::move(d));
  }
  return out;
}

std::vector<Deviation> runAblation(
    const ExperimentParams& params,
    const std::function<std::function<void(size_t, size_t)>(const std::string&)>& progress)
{
  std::vector<Deviation> out = ablationRules(params.trial);
  for (Deviation& d : out)
  {
    ExperimentParams p = params;
    p.followers = {FollowerKind::Route};
    setTrialParam(p.trial, d.key, d.paper);
    d.rows = runExperiment(p, progress ? progress("without " + d.key) : nullptr);
  }
  return out;
}

std::string ablationTable(const std::vector<TrialRow>& all_rules, const std::vector<Deviation>& ablation, bool markdown)
{
  std::ostringstream os;
  auto name = [](const std::string& key)
  {
    for (const FollowerRule& r : followerRules())
    {
      if (r.key == key)
        return r.name;
    }
    return key;
  };
  char line[256];
  if (markdown)
    os << "| rule | removed | success % | change vs all rules (points) |\n|---|---|---:|---:|\n| (all rules) | | "
       << routeSuccess(all_rules) << " | |\n";
  else
  {
    std::snprintf(line, sizeof(line), "%-32s %-22s %16s %16s\n", "rule", "removed", "success %", "change");
    os << line;
    std::snprintf(line, sizeof(line), "%-32s %-22s %16s %16s\n", "(all rules)", "", routeSuccess(all_rules).c_str(),
                  "");
    os << line;
  }
  for (const Deviation& d : ablation)
  {
    const std::string removed = d.key + "=" + d.paper;
    if (markdown)
      os << "| " << name(d.key) << " | `" << removed << "` | " << routeSuccess(d.rows) << " | "
         << pairedChange(all_rules, d.rows) << " |\n";
    else
    {
      std::snprintf(line, sizeof(line), "%-32s %-22s %16s %16s\n", name(d.key).c_str(), removed.c_str(),
                    routeSuccess(d.rows).c_str(), pairedChange(all_rules, d.rows).c_str());
      os << line;
    }
  }
  return os.str();
}

}  // namespace lab
}  // namespace lm_nav
