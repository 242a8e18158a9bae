#include "lm_nav/lab/report_md.h"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <vector>

namespace lm_nav
{
namespace lab
{
using namespace core;

namespace
{

const RouteClass kClasses[] = {RouteClass::Short, RouteClass::Medium, RouteClass::Long};

std::string success(const GroupStats& s)
{
  return successText(s, "±");
}

/// One summary of `group` per follower of `followers`, in that order: every column a report's row
/// gives of a follower comes from it.
std::vector<GroupStats> summaries(const std::vector<const TrialRow*>& group, const std::vector<FollowerKind>& followers)
{
  std::vector<GroupStats> stats;
  for (FollowerKind f : followers)
    stats.push_back(summarise(group, f));
  return stats;
}

/// The route follower's summary among `stats` (made by summaries() from `followers`), or nullptr
/// when it did not run.
const GroupStats* routeStats(const std::vector<GroupStats>& stats, const std::vector<FollowerKind>& followers)
{
  const auto at = std::find(followers.begin(), followers.end(), FollowerKind::Route);
  return at != followers.end() ? &stats[static_cast<size_t>(at - followers.begin())] : nullptr;
}

void table3(std::ostringstream& os, const ReportInputs& in)
{
  os << "## Table 3, per cell (follower `route`)\n\n"
        "| obstacles | landmarks | route | routes | success % | paper | steps % (mean) | paper | steps % (median) | "
        "packed % | paper | lost % |\n|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const WorldKind& k : in.params->kinds)
  {
    for (RouteClass c : kClasses)
    {
      const GroupStats s = summarise(selectRows(*in.rows, &k, &c), FollowerKind::Route);
      const PaperRow* p = nullptr;
      for (const PaperRow& r : *in.paper)
      {
        if (r.obstacles == k.obstacles && r.layout == k.layout && r.route_class == c)
          p = &r;
      }
      os << "| " << (k.obstacles ? "yes" : "no") << " | " << toString(k.layout) << " | " << toString(c) << " | "
         << s.trials << " | " << success(s) << " | " << (p ? formatNumber("%.1f", 100.0 - p->failure_pct) : "-")
         << " | " << (s.successes ? formatNumber("%.0f", s.step_change_pct.mean) : "-") << " | "
         << (p ? formatNumber("%.0f", p->step_change_pct) : "-") << " | "
         << (s.successes ? formatNumber("%.0f", s.step_change_median) : "-") << " | "
         << formatNumber("%.1f", s.packed_pct.mean) << " | " << (p ? formatNumber("%.1f", p->packed_pct) : "-") << " | "
         << formatNumber("%.0f", s.lost_share_pct) << " |\n";
    }
  }
  os << "\n";
}

void baselines(std::ostringstream& os, const ReportInputs& in)
{
  const auto& f = in.params->followers;
  os << "## What the route buys: every follower on the same worlds, seeds and routes\n\n"
        "`route` is the method; `none` the same follower given an empty route; `walk` a fresh random walk; "
        "`replay` the scout's actions replayed open-loop. Gain is `route` minus `none`, paired on the same "
        "trials.\n\n| kind |";
  for (FollowerKind k : f)
    os << " " << toString(k) << " % |";
  const bool gain = hasFollower(f, FollowerKind::Route) && hasFollower(f, FollowerKind::None);
  if (gain)
    os << " gain (points) |";
  os << " lost % (route) |";
  for (FollowerKind k : f)
    os << " off route % " << toString(k) << " |";
  os << "\n|---|";
  for (size_t i = 0; i < 2 * f.size() + (gain ? 1 : 0) + 1; ++i)
    os << "---:|";
  os << "\n";
  for (const WorldKind* k : kindsThenAll(in.params->kinds))
  {
    const auto group = selectRows(*in.rows, k, nullptr);
    os << "| " << (k ? k->name() : "all") << " |";
    const std::vector<GroupStats> stats = summaries(group, f);
    for (const GroupStats& s : stats)
      os << " " << success(s) << " |";
    if (gain)
    {
      const Estimate g = successGain(group, FollowerKind::Route, FollowerKind::None);
      os << " " << formatNumber("%+.1f", g.mean) << " ± " << formatNumber("%.1f", g.ci95) << " |";
    }
    const GroupStats* route = routeStats(stats, f);
    const double lost = route ? route->lost_share_pct : summarise(group, FollowerKind::Route).lost_share_pct;
    os << " " << formatNumber("%.0f", lost) << " |";
    for (const GroupStats& s : stats)
      os << " " << formatNumber("%.0f", s.off_route_pct) << " |";
    os << "\n";
  }
  os << "\nOff route: the share of a follower's ticks more than " << kOffRouteCells
     << " cells from every cell of the scout's path, judged from ground truth whatever behaviour drove the tick "
        "(the lost share counts the search state only).\n\n";
}

void sweeps(std::ostringstream& os, const ReportInputs& in)
{
  for (const auto& sw : in.sweeps)
  {
    os << "## Sweep: `" << sw.key << "`\n\n![success and step change against " << sw.key << "](" << sw.png << ")\n\n| "
       << sw.key << " |";
    for (FollowerKind k : in.params->followers)
      os << " " << toString(k) << " % |";
    os << "\n|---|";
    for (size_t i = 0; i < in.params->followers.size(); ++i)
      os << "---:|";
    os << "\n";
    for (const SweepPoint& pt : sw.points)
    {
      os << "| " << pt.value << " |";
      for (FollowerKind k : in.params->followers)
        os << " " << success(summarise(selectRows(pt.rows, nullptr, nullptr), k)) << " |";
      os << "\n";
    }
    os << "\n";
  }
}

/// Every robot's ticks with none of the route's landmarks in view (ground truth), the scout's beside.
void blindShare(std::ostringstream& os, const ReportInputs& in)
{
  const auto& f = in.params->followers;
  os << "## Out of sight of the route's landmarks\n\n"
        "The share of each robot's ticks in which no landmark that the route's records name was in view, "
        "judged from ground truth (range, field of view, line of sight) whatever behaviour drove the tick. The "
        "scout's column is its own way out: a follower that repeated it exactly would be as blind (replay "
        "without slip and with the full budget is), so the world and the scout's walk leave this much for the "
        "search of a follower that searches whenever no record's landmark is in view, as the method's does; "
        "`none` and `walk` are judged against the same landmarks.\n\n| kind | routes | scout % |";
  for (FollowerKind k : f)
    os << " " << toString(k) << " % |";
  os << " lost % (route) |\n|---|---:|---:|";
  for (size_t i = 0; i < f.size() + 1; ++i)
    os << "---:|";
  os << "\n";
  for (const WorldKind* k : kindsThenAll(in.params->kinds))
  {
    const std::vector<GroupStats> stats = summaries(selectRows(*in.rows, k, nullptr), f);
    os << "| " << (k ? k->name() : std::string("all")) << " | " << stats.front().trials << " | "
       << formatNumber("%.1f", stats.front().scout_blind_pct) << " |";
    for (const GroupStats& s : stats)
      os << " " << formatNumber("%.1f", s.blind_pct) << " |";
    const GroupStats* route = routeStats(stats, f);
    os << " " << (route ? formatNumber("%.1f", route->lost_share_pct) : std::string("-")) << " |\n";
  }
  os << "\n";
}

/// The route follower's search ticks by what lay ahead on its route (ground truth).
void searchSplit(std::ostringstream& os, const ReportInputs& in)
{
  os << "## Where the route follower searched\n\n"
        "Its search ticks by what ground truth says of the landmarks of the records after CurrPoint then, each "
        "tick in the first class that held for one of them: in view (passed by: spent, or beyond `max_skip`), "
        "behind (within view range, outside the field of view: a turn would show it), hidden (in the field of "
        "view, line of sight blocked), out of range (none within view range: only moving brings one into "
        "view).\n\n| kind | routes | lost % | search ticks | in view % | behind % | hidden % | out of range % |\n"
        "|---|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const WorldKind* k : kindsThenAll(in.params->kinds))
  {
    const GroupStats s = summarise(selectRows(*in.rows, k, nullptr), FollowerKind::Route);
    const int n = s.search.total();
    const auto pct = [n](int v) { return formatNumber("%.1f", n > 0 ? 100.0 * v / n : 0.0); };
    os << "| " << (k ? k->name() : std::string("all")) << " | " << s.trials << " | "
       << formatNumber("%.1f", s.lost_share_pct) << " | " << n << " | " << pct(s.search.in_view) << " | "
       << pct(s.search.behind) << " | " << pct(s.search.hidden) << " | " << pct(s.search.out_of_range) << " |\n";
  }
  os << "\n";
}
}  // namespace

std::string reportMarkdown(const ReportInputs& in)
{
  std::ostringstream os;
  const ExperimentParams& p = *in.params;
  os << "# lm_nav experiment\n\n"
     << p.kinds.size() << " kinds of world x " << p.trials_per_kind << " trials (seeds " << p.first_seed << "-"
     << p.first_seed + p.trials_per_kind - 1 << "), max_ticks " << p.trial.max_ticks << ", preset `"
     << (in.preset.empty() ? "lm_nav" : in.preset) << "`, obstacle density "
     << formatNumber("%.3f", p.world.obstacle_density) << ", target "
     << formatNumber("%.0f", p.world.target_min_distance) << "-" << formatNumber("%.0f", p.world.target_max_distance)
     << " cells from home.\n\nEvery parameter: `" << trialParamSpec(p.trial)
     << "`\n\nSuccess is the share of trials with a route in which the follower reached the target, ± a 95 % "
        "interval; steps % is the mean of follower/scout steps over successful trials (the paper's measure); lost % "
        "is the share of the follower's ticks spent searching.\n\n";
  table3(os, in);
  if (p.followers.size() > 1)
    baselines(os, in);
  if (!p.followers.empty())
    blindShare(os, in);
  if (hasFollower(p.followers, FollowerKind::Route))
    searchSplit(os, in);
  if (in.deviations && !in.deviations->empty())
  {
    os << "## Deviations from the paper\n\nEach row sets one parameter back to the paper's value "
          "(`config/presets/paper.yaml`), all else at lm_nav's defaults, on the same seeds; the change is paired "
          "by trial.\n\n"
       << deviationsTable(*in.rows, *in.deviations, true) << "\n";
  }
  if (in.ablation && !in.ablation->empty())
  {
    os << "## Ablation: each rule removed in turn\n\nEach row removes one of the follower's rules beyond the paper "
          "(its parameter at the value that switches it off), all else as above, on the same seeds; the change is "
          "paired by trial.\n\n"
       << ablationTable(*in.rows, *in.ablation, true) << "\n";
  }
  sweeps(os, in);
  if (!in.pictures.empty())
  {
    os << "## Example trials\n\nThe scout in orange, the follower in blue.\n\n";
    for (const auto& [what, file] : in.pictures)
      os << "### " << what << "\n\n![" << what << "](" << file << ")\n\n";
  }
  return os.str();
}

}  // namespace lab
}  // namespace lm_nav
