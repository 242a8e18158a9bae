#include "lm_nav/lab/experiment.h"

#include <sys/stat.h>
#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "lm_nav/core/param_text.h"
#include "lm_nav/core/streams.h"
#include "lm_nav/lab/parallel.h"

namespace lm_nav
{
namespace lab
{
using namespace core;

namespace
{
Estimate estimate(const std::vector<double>& xs)
{
  Estimate e;
  e.n = xs.size();
  if (xs.empty())
    return e;
  double sum = 0;
  for (double x : xs)
    sum += x;
  e.mean = sum / xs.size();
  if (xs.size() > 1)
  {
    double ss = 0;
    for (double x : xs)
      ss += (x - e.mean) * (x - e.mean);
    e.ci95 = 1.96 * std::sqrt(ss / (xs.size() - 1) / xs.size());
  }
  return e;
}

const PaperRow* findPaper(const std::vector<PaperRow>& paper, const WorldKind& k, RouteClass c)
{
  for (const PaperRow& p : paper)
  {
    if (p.obstacles == k.obstacles && p.layout == k.layout && p.route_class == c)
      return &p;
  }
  return nullptr;
}

const RouteClass kClasses[] = {RouteClass::Short, RouteClass::Medium, RouteClass::Long};

/// The paper's overall figures, from its table: the range of success over its cells and the mean
/// packed length ("-" without a table).
struct PaperSpread
{
  std::string success = "-";
  std::string packed = "-";
};
PaperSpread paperSpread(const std::vector<PaperRow>& paper)
{
  PaperSpread s;
  if (paper.empty())
    return s;
  double lo = 100.0, hi = 0.0, packed = 0.0;
  for (const PaperRow& p : paper)
  {
    lo = std::min(lo, 100.0 - p.failure_pct);
    hi = std::max(hi, 100.0 - p.failure_pct);
    packed += p.packed_pct;
  }
  s.success = formatNumber("%.0f", lo) + "-" + formatNumber("%.0f", hi);
  s.packed = formatNumber("%.1f", packed / paper.size());
  return s;
}
}  // namespace

std::string formatNumber(const char* format, double v)
{
  char buf[64];
  std::snprintf(buf, sizeof(buf), format, v);
  return buf;
}

std::vector<const WorldKind*> kindsThenAll(const std::vector<WorldKind>& kinds)
{
  std::vector<const WorldKind*> out;
  for (const WorldKind& k : kinds)
    out.push_back(&k);
  out.push_back(nullptr);
  return out;
}

std::string successText(const GroupStats& s, const char* plus_minus)
{
  if (s.trials == 0)
    return "-";
  return formatNumber("%.1f", 100.0 - s.failure_pct.mean) + " " + plus_minus + " " +
         formatNumber("%.1f", s.failure_pct.ci95);
}

std::vector<const TrialRow*> selectRows(const std::vector<TrialRow>& rows, const WorldKind* kind, const RouteClass* cls)
{
  std::vector<const TrialRow*> out;
  for (const TrialRow& r : rows)
  {
    if (kind && (r.kind.obstacles != kind->obstacles || r.kind.layout != kind->layout))
      continue;
    if (cls && (!r.result.scout_found || r.result.route_class != *cls))
      continue;
    out.push_back(&r);
  }
  return out;
}

std::string WorldKind::name() const
{
  if (!label.empty())
    return label;
  return std::string("obstacles=") + (obstacles ? "yes" : "no") + ",landmarks=" + toString(layout);
}

std::vector<WorldKind> tableKinds()
{
  return {{false, LandmarkLayout::Regular, {}},
          {false, LandmarkLayout::Irregular, {}},
          {true, LandmarkLayout::Regular, {}},
          {true, LandmarkLayout::Irregular, {}}};
}

void ExperimentParams::validate() const
{
  world.validate();
  trial.validate();
  if (trials_per_kind < 1)
    throw std::invalid_argument(paramError("trials", trials_per_kind, "must be >= 1"));
  if (!core::seedsFit(first_seed, static_cast<uint64_t>(trials_per_kind)))
    throw std::invalid_argument(paramError("seed", first_seed,
                                           "with " + std::to_string(trials_per_kind) +
                                               " trials a kind the last seed would pass 2^64 - 1 (seeds do not wrap)"));
  if (jobs < 1)
    throw std::invalid_argument(paramError("jobs", jobs, "must be >= 1"));
  shardTrials(static_cast<size_t>(trials_per_kind), shard_index, shard_count);
  if (kinds.empty())
    throw std::invalid_argument(paramName("kinds") + " is empty");
  if (followers.empty())
    throw std::invalid_argument(paramName("followers") + " is empty");
  if (fixed_world && kinds.size() != 1)
    throw std::invalid_argument("a fixed world takes exactly one kind, got " + std::to_string(kinds.size()));
}

std::pair<size_t, size_t> shardTrials(size_t trials, int index, int count)
{
  if (count < 1 || index < 1 || index > count)
    throw std::invalid_argument("shard " + std::to_string(index) + "/" + std::to_string(count) +
                                ": expected 1 <= K <= N");
  const auto n = static_cast<size_t>(count);
  return {static_cast<size_t>(index - 1) * trials / n, static_cast<size_t>(index) * trials / n};
}

ExperimentTrial experimentTrial(const ExperimentParams& params, size_t i, WorldGenerator* generator)
{
  const size_t per_kind = static_cast<size_t>(params.trials_per_kind);
  ExperimentTrial t;
  t.kind = params.kinds.at(i / per_kind);
  t.seed = params.first_seed + i % per_kind;
  if (params.fixed_world)
  {
    t.topology = params.fixed_world->topology();
    t.world = params.fixed_world;
    return t;
  }
  GeneratorParams gp = params.world;
  gp.obstacles = t.kind.obstacles;
  gp.layout = t.kind.layout;
  if (params.topology != TopologyMix::Mixed)
    gp.topology = params.topology == TopologyMix::Torus ? Topology::Torus : Topology::Bounded;
  else
    gp.topology = t.seed % 2 == 0 ? Topology::Torus : Topology::Bounded;
  useSensors(gp, params.trial.sim.sensors);
  Rng rng(t.seed);
  t.world = std::make_shared<const World>(generator ? generator->generate(gp, rng) : generateWorld(gp, rng));
  t.topology = gp.topology;
  return t;
}

std::string trialsCsv(const std::vector<TrialRow>& rows)
{
  std::string csv = trialCsvHeader() + ",topology\n";
  for (const auto& r : rows)
    csv += trialCsvRows(r.result, "\"" + r.kind.name() + "\"", std::string(",") + toString(r.topology));
  return csv;
}

std::vector<TrialRow> runExperiment(const ExperimentParams& given, const std::function<void(size_t, size_t)>& progress)
{
  ExperimentParams params = given;
  params.trial = withSensing(given.trial, given.perception);
  params.validate();
  const std::pair<size_t, size_t> range =
      shardTrials(static_cast<size_t>(params.trials_per_kind), params.shard_index, params.shard_count);
  const size_t first = range.first;
  const size_t per_kind = range.second - range.first;
  const size_t total = per_kind * params.kinds.size();
  std::vector<TrialRow> rows(total);
  // One generator per thread: its tables and buffers go from one world to the next.
  parallelFor<WorldGenerator>(
      total, params.jobs,
      [&](size_t i, WorldGenerator& generator)
      {
        // The shard's i-th trial is trial first + i % per_kind of its kind in the whole batch.
        const size_t kind_index = i / per_kind;
        const ExperimentTrial t = experimentTrial(
            params, kind_index * static_cast<size_t>(params.trials_per_kind) + first + i % per_kind, &generator);
        TrialRow row;
        row.kind = t.kind;
        row.topology = t.topology;
        row.result = runTrial(*t.world, params.trial, t.seed, params.followers);
        // Keep the figures only.
        row.result.scout = ScoutRun();
        row.result.scout_home = Episode();
        for (FollowerOutcome& f : row.result.followers)
          f.run = f.home = Episode();
        rows[i] = std::move(row);
      },
      progress);
  return rows;
}

GroupStats summarise(const std::vector<const TrialRow*>& rows, FollowerKind follower)
{
  GroupStats s;
  std::vector<double> packed, change, fail;
  double follower_total = 0, scout_total = 0, all_ticks = 0, lost_ticks = 0, off_route_ticks = 0;
  double blind_ticks = 0, scout_ticks = 0, scout_blind_ticks = 0;
  for (const TrialRow* row : rows)
  {
    const TrialResult& r = row->result;
    if (!r.scout_found)
    {
      ++s.scout_failures;
      continue;
    }
    const FollowerOutcome* f = r.follower(follower);
    if (!f)
      continue;
    ++s.trials;
    if (r.raw_points > 0)
      packed.push_back(100.0 * r.packed_points / r.raw_points);
    fail.push_back(f->success ? 0.0 : 100.0);
    all_ticks += f->steps;
    lost_ticks += f->lost_ticks;
    off_route_ticks += f->off_route_ticks;
    blind_ticks += f->blind_ticks;
    scout_ticks += r.scout_steps;
    scout_blind_ticks += r.scout_blind_ticks;
    s.search += f->search;
    if (f->success)
    {
      ++s.successes;
      s.success_in_remaining += f->success_in_remaining;
      change.push_back(100.0 * f->steps / std::max(1, r.scout_steps));
      follower_total += f->steps;
      scout_total += r.scout_steps;
    }
    if (r.scout_home_run)
    {
      ++s.homing_trials;
      s.scout_homed += r.scout_homed;
    }
    if (f->home_run)
    {
      ++s.follower_homing_trials;
      s.follower_homed += f->homed;
    }
  }
  s.packed_pct = estimate(packed);
  s.step_change_pct = estimate(change);
  if (!change.empty())
  {
    std::sort(change.begin(), change.end());
    const size_t m = change.size() / 2;
    s.step_change_median = change.size() % 2 ? change[m] : (change[m - 1] + change[m]) / 2.0;
  }
  s.failure_pct = estimate(fail);
  s.step_total_pct = scout_total > 0 ? 100.0 * follower_total / scout_total : 0.0;
  s.lost_share_pct = all_ticks > 0 ? 100.0 * lost_ticks / all_ticks : 0.0;
  s.off_route_pct = all_ticks > 0 ? 100.0 * off_route_ticks / all_ticks : 0.0;
  s.blind_pct = all_ticks > 0 ? 100.0 * blind_ticks / all_ticks : 0.0;
  s.scout_blind_pct = scout_ticks > 0 ? 100.0 * scout_blind_ticks / scout_ticks : 0.0;
  return s;
}

Estimate successGain(const std::vector<const TrialRow*>& rows, FollowerKind a, FollowerKind b)
{
  std::vector<double> d;
  for (const TrialRow* row : rows)
  {
    const FollowerOutcome* fa = row->result.follower(a);
    const FollowerOutcome* fb = row->result.follower(b);
    if (fa && fb)
      d.push_back(100.0 * ((fa->success ? 1 : 0) - (fb->success ? 1 : 0)));
  }
  return estimate(d);
}

namespace
{
const char* const kPaperHeader = "obstacles,landmarks,route_class,packed_length_pct,step_change_pct,failure_pct";

/// A figure of the paper's table: a plain decimal number (digits, one point, an exponent; no sign,
/// no hexadecimal, no spaces), finite, within [0, max].
double paperFigure(const std::string& field, const char* name, double max)
{
  const auto number = parseNumber(field);
  if (!number || field[0] == '-')
    throw std::invalid_argument(std::string(name) + " '" + field + "': expected a number");
  const double v = *number;
  if (v > max)
    throw std::invalid_argument(std::string(name) + " '" + field + "': expected a number from 0 to " +
                                std::to_string(static_cast<int>(max)));
  return v;
}

PaperRow paperRow(const std::vector<std::string>& f)
{
  PaperRow r;
  if (f[0] != "yes" && f[0] != "no")
    throw std::invalid_argument("obstacles '" + f[0] + "': expected yes or no");
  r.obstacles = f[0] == "yes";
  const auto layout = parseLandmarkLayout(f[1]);
  if (!layout)
    throw std::invalid_argument("landmarks '" + f[1] + "': expected regular or irregular");
  r.layout = *layout;
  if (f[2] == "short")
    r.route_class = RouteClass::Short;
  else if (f[2] == "medium")
    r.route_class = RouteClass::Medium;
  else if (f[2] == "long")
    r.route_class = RouteClass::Long;
  else
    throw std::invalid_argument("route_class '" + f[2] + "': expected short, medium or long");
  r.packed_pct = paperFigure(f[3], "packed_length_pct", 100.0);
  r.step_change_pct = paperFigure(f[4], "step_change_pct", 10000.0);
  r.failure_pct = paperFigure(f[5], "failure_pct", 100.0);
  return r;
}

std::string cellName(const PaperRow& r)
{
  return std::string("obstacles=") + (r.obstacles ? "yes" : "no") + ",landmarks=" + toString(r.layout) + "," +
         toString(r.route_class);
}
}  // namespace

std::vector<PaperRow> loadPaperTable(const std::string& path)
{
  struct stat st;
  if (::stat(path.c_str(), &st) != 0)
    throw std::runtime_error(path + ": cannot open the file");
  if (!S_ISREG(st.st_mode))
    throw std::runtime_error(path + ": not a file");
  if (st.st_size > kMaxPaperTableBytes)
    throw std::runtime_error(path + ": " + std::to_string(st.st_size) + " bytes, more than the " +
                             std::to_string(kMaxPaperTableBytes) + " a table may have");
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error(path + ": cannot open the file");
  std::vector<PaperRow> rows;
  std::map<std::string, int> seen;  // each cell's line
  std::string line;
  int n = 0;
  while (std::getline(in, line))
  {
    ++n;
    if (!line.empty() && line.back() == '\r')
      line.pop_back();  // a table saved with CRLF line ends
    if (n == 1)
    {
      if (line != kPaperHeader)
        throw std::runtime_error(path + ": line 1: expected the header '" + kPaperHeader + "'");
      continue;
    }
    if (line.empty())
      continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');)
      f.push_back(x);
    if (!line.empty() && line.back() == ',')
      f.push_back("");
    try
    {
      if (f.size() != 6)
        throw std::invalid_argument(std::to_string(f.size()) + " fields, expected 6");
      const PaperRow r = paperRow(f);
      const auto [at, fresh] = seen.emplace(cellName(r), n);
      if (!fresh)
        throw std::invalid_argument("the cell " + cellName(r) + " again (first on line " + std::to_string(at->second) +
                                    ")");
      rows.push_back(r);
    }
    catch (const std::invalid_argument& e)
    {
      throw std::runtime_error(path + ": line " + std::to_string(n) + ": " + e.what());
    }
  }
  if (n == 0)
    throw std::runtime_error(path + ": empty: expected the header '" + std::string(kPaperHeader) + "'");
  for (const bool obstacles : {false, true})
    for (const LandmarkLayout layout : {LandmarkLayout::Regular, LandmarkLayout::Irregular})
      for (const RouteClass c : {RouteClass::Short, RouteClass::Medium, RouteClass::Long})
      {
        PaperRow want;
        want.obstacles = obstacles;
        want.layout = layout;
        want.route_class = c;
        if (!seen.count(cellName(want)))
          throw std::runtime_error(path + ": no row for the cell " + cellName(want) + " (the table has 12)");
      }
  return rows;
}

std::string table3Csv(const std::vector<TrialRow>& rows, const std::vector<PaperRow>& paper,
                      const std::vector<FollowerKind>& followers)
{
  std::ostringstream os;
  os << "obstacles,landmarks,route_class,follower,trials,packed_length_pct,step_change_pct,step_total_pct,"
        "failure_pct,failure_ci95,lost_share_pct,paper_packed_length_pct,paper_step_change_pct,paper_failure_pct\n";
  for (const WorldKind& k : tableKinds())
  {
    for (RouteClass c : kClasses)
    {
      for (FollowerKind f : followers)
      {
        const GroupStats s = summarise(selectRows(rows, &k, &c), f);
        if (s.trials == 0)
          continue;
        const PaperRow* p = findPaper(paper, k, c);
        os << (k.obstacles ? "yes" : "no") << ',' << toString(k.layout) << ',' << toString(c) << ',' << toString(f)
           << ',' << s.trials << ',' << formatNumber("%.1f", s.packed_pct.mean) << ','
           << formatNumber("%.0f", s.step_change_pct.mean) << ',' << formatNumber("%.0f", s.step_total_pct) << ','
           << formatNumber("%.1f", s.failure_pct.mean) << ',' << formatNumber("%.1f", s.failure_pct.ci95) << ','
           << formatNumber("%.1f", s.lost_share_pct) << ',';
        if (p)
          os << p->packed_pct << ',' << p->step_change_pct << ',' << p->failure_pct;
        else
          os << ",,";
        os << '\n';
      }
    }
  }
  return os.str();
}

bool hasFollower(const std::vector<FollowerKind>& list, FollowerKind k)
{
  return std::find(list.begin(), list.end(), k) != list.end();
}

namespace
{
/// What a route costs on the wire, per route class: mean bytes (and the largest compact route).
std::string wireSection(const std::vector<TrialRow>& rows)
{
  std::ostringstream os;
  char line[256];
  os << "\nwire cost of a route (mean bytes; compact: doc/route_format.md; trajectory: the scout's poses, 2 x "
        "float32 a step):\n";
  std::snprintf(line, sizeof(line), "%-7s %6s %8s %9s %14s %8s %11s %11s\n", "route", "routes", "records", "raw CSV",
                "PackedRoute", "compact", "max compact", "trajectory");
  os << line;
  for (RouteClass c : kClasses)
  {
    double n = 0, rec = 0, raw = 0, msg = 0, compact = 0, traj = 0;
    size_t max_compact = 0;
    for (const TrialRow& r : rows)
    {
      const WireCost& w = r.result.wire;
      if (!r.result.scout_found || r.result.route_class != c || w.compact == 0)
        continue;
      ++n, rec += w.records, raw += w.raw_csv, msg += w.packed_message, compact += w.compact, traj += w.trajectory;
      max_compact = std::max(max_compact, w.compact);
    }
    if (n == 0)
      continue;
    std::snprintf(line, sizeof(line), "%-7s %6.0f %8.1f %9.0f %14.0f %8.0f %11zu %11.0f\n", toString(c), n, rec / n,
                  raw / n, msg / n, compact / n, max_compact, traj / n);
    os << line;
  }
  return os.str();
}

/// Every follower on the same routes, per kind: success, steps, lost share, and the route's gain
/// over the same follower without it.
std::string baselinesSection(const std::vector<TrialRow>& rows, const ExperimentParams& params)
{
  std::ostringstream os;
  char line[512];
  os << "\nfollowers on the same worlds, seeds and routes (route: the method; none: the same follower with an "
        "empty route;\nwalk: a fresh random walk; replay: the scout's actions replayed open-loop):\n";
  std::snprintf(line, sizeof(line), "%-34s %-7s %6s %15s %14s %7s %11s %7s\n", "kind", "follower", "routes",
                "success %", "steps %", "lost %", "off route %", "blind %");
  os << line;
  for (const WorldKind* k : kindsThenAll(params.kinds))
  {
    const auto group = selectRows(rows, k, nullptr);
    double scout_blind = 0.0;
    size_t routes = 0;
    for (FollowerKind f : params.followers)
    {
      const GroupStats s = summarise(group, f);
      const std::string steps = s.successes ? formatNumber("%.0f", s.step_change_pct.mean) + " +- " +
                                                  formatNumber("%.0f", s.step_change_pct.ci95)
                                            : "-";
      std::snprintf(line, sizeof(line), "%-34s %-7s %6zu %15s %14s %7.1f %11.1f %7.1f\n", k ? k->name().c_str() : "all",
                    toString(f), s.trials, successText(s).c_str(), steps.c_str(), s.lost_share_pct, s.off_route_pct,
                    s.blind_pct);
      os << line;
      scout_blind = s.scout_blind_pct;
      routes = s.trials;
    }
    std::snprintf(line, sizeof(line), "%-34s %-7s %6zu %15s %14s %7s %11s %7.1f\n", k ? k->name().c_str() : "all",
                  "scout", routes, "-", "-", "-", "-", scout_blind);
    os << line;
    if (hasFollower(params.followers, FollowerKind::Route) && hasFollower(params.followers, FollowerKind::None))
    {
      const Estimate g = successGain(group, FollowerKind::Route, FollowerKind::None);
      std::snprintf(line, sizeof(line), "%-34s %-7s %6zu %15s\n", k ? k->name().c_str() : "all", "gain", g.n,
                    (formatNumber("%+.1f", g.mean) + " +- " + formatNumber("%.1f", g.ci95)).c_str());
      os << line;
    }
  }
  os << "gain: success of route minus success of none on the same trials, in points (paired 95 % interval).\n"
        "lost %: follower ticks spent searching (AroundL/AroundR); walk and replay have no search state.\n"
        "off route %: ticks more than "
     << kOffRouteCells
     << " cells from every cell of the scout's path (ground truth, whatever behaviour drove them).\n"
        "blind %: ticks with no landmark of the route in view (ground truth); the scout's row is its own way out,\n"
        "as blind as a follower repeating it exactly would be.\n";
  return os.str();
}

/// Why the route follower searched: per kind, its search ticks by what ground truth says lay ahead
/// on its route. A search that only turns or looks harder can at best win the ticks of the first
/// three columns; the last needs the follower to move towards landmarks it cannot see.
std::string searchSection(const std::vector<TrialRow>& rows, const ExperimentParams& params)
{
  std::ostringstream os;
  char line[512];
  os << "\nwhere the route follower searched (its search ticks by what lay ahead on its route, judged from "
        "ground truth):\n";
  std::snprintf(line, sizeof(line), "%-34s %6s %7s %10s %9s %9s %9s %14s\n", "kind", "routes", "lost %", "search",
                "in view %", "behind %", "hidden %", "out of range %");
  os << line;
  for (const WorldKind* k : kindsThenAll(params.kinds))
  {
    const GroupStats s = summarise(selectRows(rows, k, nullptr), FollowerKind::Route);
    const double n = s.search.total();
    const auto pct = [n](int v) { return n > 0 ? 100.0 * v / n : 0.0; };
    std::snprintf(line, sizeof(line), "%-34s %6zu %7.1f %10d %9.1f %9.1f %9.1f %14.1f\n", k ? k->name().c_str() : "all",
                  s.trials, s.lost_share_pct, s.search.total(), pct(s.search.in_view), pct(s.search.behind),
                  pct(s.search.hidden), pct(s.search.out_of_range));
    os << line;
  }
  os << "search: search ticks; each counts in the first of these that held for a landmark of a record after "
        "CurrPoint:\nin view (the rules passed it by: spent, or beyond max_skip), behind (within view range, "
        "outside the field\nof view), hidden (in the field of view, line of sight blocked), out of range (none "
        "within view range).\n";
  return os.str();
}

std::string reportHeader(const ExperimentParams& params, FollowerKind method)
{
  const char* topo = params.fixed_world                      ? "one fixed world"
                     : params.topology == TopologyMix::Mixed ? "bounded and torus alternating"
                     : params.topology == TopologyMix::Torus ? "torus"
                                                             : "bounded";
  std::ostringstream os;
  os << "lm_nav experiment: " << params.kinds.size() << " kinds x " << params.trials_per_kind << " trials (seeds "
     << params.first_seed << ".." << params.first_seed + params.trials_per_kind - 1 << "), " << topo << ", max_ticks "
     << params.trial.max_ticks << ", follower budget " << (params.trial.full_budget ? "full" : "remainder") << ", cut "
     << toString(params.trial.follower.cut) << "\nthe method's table: follower '" << toString(method) << "'"
     << "\nparameters (for --params): " << trialParamSpec(params.trial) << "\n\n";
  return os.str();
}

/// The paper's figure for a kind: the mean over its route classes that the table gives.
double paperMean(const std::vector<PaperRow>& paper, const WorldKind& k, double PaperRow::*field)
{
  double sum = 0;
  int n = 0;
  for (RouteClass c : kClasses)
  {
    if (const PaperRow* p = findPaper(paper, k, c))
      sum += p->*field, ++n;
  }
  return n ? sum / n : NAN;
}

std::string homingText(const GroupStats& s)
{
  if (s.homing_trials == 0)
    return "-";
  return formatNumber("%.0f", 100.0 * s.scout_homed / s.homing_trials) + "/" +
         (s.follower_homing_trials ? formatNumber("%.0f", 100.0 * s.follower_homed / s.follower_homing_trials) : "-");
}

std::string stepsText(const GroupStats& s)
{
  return formatNumber("%.0f", s.step_change_pct.mean) + " +- " + formatNumber("%.0f", s.step_change_pct.ci95);
}

/// One line a kind, then all trials, beside the paper's figures.
std::string kindTable(const std::vector<TrialRow>& rows, const std::vector<PaperRow>& paper,
                      const ExperimentParams& params, FollowerKind method)
{
  std::ostringstream os;
  char line[512];
  std::snprintf(line, sizeof(line), "%-34s %6s %5s %15s %7s %14s %6s %7s %7s %6s %9s\n", "kind", "routes", "lost",
                "success %", "paper", "steps %", "paper", "total %", "packed", "paper", "homing %");
  os << line;
  for (const WorldKind& k : params.kinds)
  {
    const GroupStats s = summarise(selectRows(rows, &k, nullptr), method);
    std::snprintf(line, sizeof(line), "%-34s %6zu %5zu %15s %7.1f %14s %6.0f %7.0f %7.1f %6.1f %9s\n", k.name().c_str(),
                  s.trials, s.scout_failures, successText(s).c_str(),
                  100.0 - paperMean(paper, k, &PaperRow::failure_pct), stepsText(s).c_str(),
                  paperMean(paper, k, &PaperRow::step_change_pct), s.step_total_pct, s.packed_pct.mean,
                  paperMean(paper, k, &PaperRow::packed_pct), homingText(s).c_str());
    os << line;
  }
  const GroupStats all = summarise(selectRows(rows, nullptr, nullptr), method);
  const PaperSpread spread = paperSpread(paper);
  std::snprintf(line, sizeof(line), "%-34s %6zu %5zu %15s %7s %14s %6s %7.0f %7.1f %6s %9s\n", "all", all.trials,
                all.scout_failures, successText(all).c_str(), spread.success.c_str(), stepsText(all).c_str(), "",
                all.step_total_pct, all.packed_pct.mean, spread.packed.c_str(), homingText(all).c_str());
  os << line;
  return os.str();
}

std::string scoutsLine(const std::vector<TrialRow>& rows, const ExperimentParams& params)
{
  size_t found = 0, by_class[3] = {0, 0, 0};
  std::vector<int> steps;
  for (const TrialRow& r : rows)
  {
    if (!r.result.scout_found)
      continue;
    ++found;
    ++by_class[static_cast<int>(r.result.route_class)];
    steps.push_back(r.result.scout_steps);
  }
  std::sort(steps.begin(), steps.end());
  char line[512];
  std::snprintf(line, sizeof(line),
                "\nscouts: %zu of %zu found the target within %d ticks (%.1f %%); routes short %zu, medium %zu, "
                "long %zu; median %d steps\n",
                found, rows.size(), params.trial.max_ticks, rows.empty() ? 0.0 : 100.0 * found / rows.size(),
                by_class[0], by_class[1], by_class[2], steps.empty() ? 0 : steps[steps.size() / 2]);
  return line;
}

/// Table 3's own layout: a line a kind and route class.
std::string classTable(const std::vector<TrialRow>& rows, const std::vector<PaperRow>& paper,
                       const ExperimentParams& params, FollowerKind method)
{
  std::ostringstream os;
  char line[512];
  os << "\nby route class (Table 3):\n";
  std::snprintf(line, sizeof(line), "%-34s %-7s %6s %9s %7s %9s %6s %6s %8s %6s\n", "kind", "route", "routes",
                "failure %", "paper", "steps %", "paper", "median", "packed %", "paper");
  os << line;
  for (const WorldKind& k : params.kinds)
  {
    for (RouteClass c : kClasses)
    {
      const GroupStats s = summarise(selectRows(rows, &k, &c), method);
      const PaperRow* p = findPaper(paper, k, c);
      std::snprintf(line, sizeof(line), "%-34s %-7s %6zu %9.1f %7.1f %9.0f %6.0f %6.0f %8.1f %6.1f\n", k.name().c_str(),
                    toString(c), s.trials, s.failure_pct.mean, p ? p->failure_pct : NAN, s.step_change_pct.mean,
                    p ? p->step_change_pct : NAN, s.successes ? s.step_change_median : NAN, s.packed_pct.mean,
                    p ? p->packed_pct : NAN);
      os << line;
    }
  }
  return os.str();
}
}  // namespace

std::string experimentReport(const std::vector<TrialRow>& rows, const std::vector<PaperRow>& paper,
                             const ExperimentParams& params)
{
  const FollowerKind method =
      hasFollower(params.followers, FollowerKind::Route) ? FollowerKind::Route : params.followers[0];
  std::string out = reportHeader(params, method) + kindTable(rows, paper, params, method) + scoutsLine(rows, params) +
                    classTable(rows, paper, params, method);
  out +=
      "\nroutes: trials whose scout found the target; lost: trials whose scout did not (no route, not counted).\n"
      "success/failure: the follower reached the target; steps %: mean of follower/scout steps over successful\n"
      "trials (the paper's measure), median: their median, total %: sum of follower steps / sum of scout steps;\n"
      "+- is a 95 % interval.\n"
      "homing %: scout / follower reached home by the reversed route.\n";
  if (params.followers.size() > 1)
    out += baselinesSection(rows, params);
  if (method == FollowerKind::Route)
    out += searchSection(rows, params);
  return out + wireSection(rows);
}

}  // namespace lab
}  // namespace lm_nav
