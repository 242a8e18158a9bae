#include "lm_nav/lab/colony_study.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "lm_nav/core/param_text.h"
#include "lm_nav/core/rng.h"
#include "lm_nav/core/streams.h"
#include "lm_nav/lab/parallel.h"

namespace lm_nav
{
namespace lab
{
using namespace core;

namespace
{
const std::vector<ColonyArm> kArms = {{"shared", ColonyStrategy::Shared, false},
                                      {"paper", ColonyStrategy::Shared, true},
                                      {"private", ColonyStrategy::Private, false},
                                      {"search", ColonyStrategy::Search, false},
                                      {"oracle", ColonyStrategy::Oracle, false}};

const ColonyArm& armNamed(const std::string& name)
{
  for (const ColonyArm& a : kArms)
  {
    if (a.name == name)
      return a;
  }
  throw std::invalid_argument("unknown colony arm '" + name + "' (expected " + allColonyArms() + ")");
}

/// The most values of all the study's lists together: the study's runs grow with their product.
constexpr size_t kMaxListValues = 64;

/// The shortest text that reads back as `v` exactly: a loss is written and compared by it.
std::string numberText(double v)
{
  for (int precision = 6; precision <= 17; ++precision)
  {
    std::ostringstream os;
    os.precision(precision);
    os << v;
    if (std::stod(os.str()) == v)
      return os.str();
  }
  return formatNumber("%.17g", v);
}

/// A set of runs the summaries group by: one size, loss and variation.
struct SetKey
{
  int foragers = 0;
  double loss = 0.0;
  std::string vary_key, vary_value;
  bool operator<(const SetKey& o) const
  {
    return std::tie(foragers, loss, vary_key, vary_value) < std::tie(o.foragers, o.loss, o.vary_key, o.vary_value);
  }
};

SetKey keyOf(const ColonyRunSpec& s)
{
  return {s.foragers, s.loss, s.vary_key, s.vary_value};
}

/// The rows of one set, per arm, in seed order.
using ArmRows = std::map<std::string, std::vector<const ColonyRow*>>;

std::map<SetKey, ArmRows> groupRows(const std::vector<ColonyRow>& rows)
{
  std::map<SetKey, ArmRows> sets;
  for (const ColonyRow& r : rows)
    sets[keyOf(r.spec)][r.spec.arm].push_back(&r);
  for (auto& set : sets)
  {
    for (auto& arm : set.second)
      std::stable_sort(arm.second.begin(), arm.second.end(),
                       [](const ColonyRow* a, const ColonyRow* b) { return a->spec.seed < b->spec.seed; });
  }
  return sets;
}

template <typename Fn>
std::vector<double> figures(const std::vector<const ColonyRow*>& rows, Fn fn)
{
  std::vector<double> out;
  for (const ColonyRow* r : rows)
    out.push_back(fn(*r));
  return out;
}

std::vector<double> throughputs(const std::vector<const ColonyRow*>& rows)
{
  return figures(rows, [](const ColonyRow& r) { return r.throughput(); });
}

/// The two arms' throughputs over the seeds both ran.
Ratio ratioOf(const ArmRows& set, const std::string& a, const std::string& b)
{
  const auto ia = set.find(a), ib = set.find(b);
  if (ia == set.end() || ib == set.end())
    return Ratio();
  std::vector<double> x, y;
  size_t j = 0;
  for (const ColonyRow* r : ia->second)
  {
    while (j < ib->second.size() && ib->second[j]->spec.seed < r->spec.seed)
      ++j;
    if (j < ib->second.size() && ib->second[j]->spec.seed == r->spec.seed)
    {
      x.push_back(r->throughput());
      y.push_back(ib->second[j]->throughput());
    }
  }
  return pairedRatio(x, y);
}

double share(double part, double whole)
{
  return whole > 0 ? part / whole : 0.0;
}

/// An arm's figures over the runs of one set, as the summary, the report and its goals give them.
struct ArmFigures
{
  Estimate throughput;
  Estimate first_delivery;  ///< over the runs that delivered; n says how many
  double failed_share = 0;  ///< trips that failed or were lost, of all the arm's trips (pooled)
  double lost_per_run = 0;
  Estimate idle, scout_idle, forager_idle;
  Estimate forage_trip;  ///< over the runs with a foraging trip home
  Estimate stale_life;   ///< over the runs with a stale route retired
  int64_t corrupt_followed = 0;
};

ArmFigures armFigures(const std::vector<const ColonyRow*>& rs)
{
  ArmFigures a;
  a.throughput = meanOf(throughputs(rs));
  std::vector<double> first, trip, stale;
  double failed = 0, trips = 0, lost = 0;
  for (const ColonyRow* r : rs)
  {
    if (r->first_delivery > 0)
      first.push_back(r->first_delivery);
    if (r->mean_forage_trip > 0)
      trip.push_back(r->mean_forage_trip);
    if (r->stale_retired > 0)
      stale.push_back(r->mean_stale_life);
    failed += r->failed_trips;
    trips += r->scout_trips + r->forage_trips;
    lost += r->lost;
    a.corrupt_followed += r->corrupt_followed;
  }
  a.first_delivery = meanOf(first);
  a.forage_trip = meanOf(trip);
  a.stale_life = meanOf(stale);
  a.failed_share = share(failed, trips);
  a.lost_per_run = rs.empty() ? 0.0 : lost / static_cast<double>(rs.size());
  a.idle = meanOf(figures(rs, [](const ColonyRow& r) { return r.idle_share; }));
  a.scout_idle = meanOf(figures(rs, [](const ColonyRow& r) { return r.scout_idle_share; }));
  a.forager_idle = meanOf(figures(rs, [](const ColonyRow& r) { return r.forager_idle_share; }));
  return a;
}

/// A mean for a table, or "-" when no run gave it.
std::string meanText(const Estimate& e, const char* fmt)
{
  return e.n ? formatNumber(fmt, e.mean) : std::string("-");
}

std::string ratioText(const Ratio& r)
{
  if (r.n == 0 || !std::isfinite(r.value))
    return "-";
  return formatNumber("%.2f", r.value) + " [" + formatNumber("%.2f", r.lo) + ", " + formatNumber("%.2f", r.hi) + "]";
}

std::string estimateText(const Estimate& e, const char* fmt = "%.2f")
{
  return formatNumber(fmt, e.mean) + " ± " + formatNumber(fmt, e.ci95);
}

/// The generator parameters with one variation applied; throws std::invalid_argument naming the
/// key and value.
GeneratorParams varied(const GeneratorParams& base, const std::string& key, const std::string& value)
{
  GeneratorParams g = base;
  if (key.empty())
    return g;
  if (key != "band")
  {
    setGeneratorParam(g, key, value);
    return g;
  }
  const size_t dash = value.find('-');
  if (dash == std::string::npos)
    throw std::invalid_argument(paramTextError("band", value, "expected LO-HI"));
  setGeneratorParam(g, "target_min_distance", value.substr(0, dash));
  setGeneratorParam(g, "target_max_distance", value.substr(dash + 1));
  return g;
}

/// The colony parameters of one run.
ColonyParams runParams(const ColonyStudyParams& p, const ColonyRunSpec& s)
{
  ColonyParams cp = p.colony;
  cp.foragers = s.foragers;
  cp.link.loss = s.loss;
  return cp;
}

ColonyRow rowOf(const ColonyRunSpec& spec, const ColonyResult& r, int series_step, int scouts_of)
{
  ColonyRow row;
  row.spec = spec;
  row.ticks = r.ticks;
  row.robots = r.robots;
  row.delivered = r.delivered();
  row.first_delivery = r.firstDelivery();
  row.scout_trips = r.scout_trips;
  row.forage_trips = r.forage_trips;
  row.failed_trips = r.failed_trips;
  row.lost = r.lost;
  row.idle_share = r.idleShare();
  const size_t scouts = std::min(static_cast<size_t>(std::max(scouts_of, 0)), r.idle_ticks.size());
  int64_t scout_idle = 0, forager_idle = 0;
  for (size_t i = 0; i < r.idle_ticks.size(); ++i)
    (i < scouts ? scout_idle : forager_idle) += r.idle_ticks[i];
  if (scouts > 0)
    row.scout_idle_share = static_cast<double>(scout_idle) / (static_cast<double>(scouts) * r.ticks);
  if (r.idle_ticks.size() > scouts)
    row.forager_idle_share =
        static_cast<double>(forager_idle) / (static_cast<double>(r.idle_ticks.size() - scouts) * r.ticks);
  row.door_waits = r.door_waits;
  row.mean_scout_trip = r.scout_trips_home ? static_cast<double>(r.scout_trip_ticks) / r.scout_trips_home : 0.0;
  row.mean_forage_trip = r.forage_trips_home ? static_cast<double>(r.forage_trip_ticks) / r.forage_trips_home : 0.0;
  row.routes_stored = r.routes_stored;
  row.stale_retired = r.stale_retired;
  row.mean_stale_life = r.stale_retired ? static_cast<double>(r.stale_life_ticks) / r.stale_retired : 0.0;
  row.false_stale = r.false_stale;
  row.stale_at_end = r.stale_at_end;
  row.link_transfers = r.link_transfers;
  row.link_delivered = r.link_delivered;
  row.link_damaged = r.link_damaged;
  row.link_damaged_refused = r.link_damaged_refused;
  row.corrupt_followed = r.corrupt_followed;
  for (int t = series_step; t <= r.ticks; t += series_step)
    row.series.push_back(r.deliveredBy(t));
  return row;
}

const char* const kCsvHeader =
    "arm,foragers,loss,vary_key,vary_value,seed,ticks,robots,delivered,throughput,first_delivery,scout_trips,"
    "forage_trips,failed_trips,lost,idle_share,scout_idle_share,forager_idle_share,door_waits,mean_scout_trip,mean_"
    "forage_trip,routes_stored,"
    "stale_retired,mean_stale_life,false_stale,stale_at_end,link_transfers,link_delivered,link_damaged,"
    "link_damaged_refused,corrupt_followed,series";
constexpr size_t kCsvColumns = 32;
}  // namespace

TrialParams colonyRobots(TrialParams params)
{
  params.max_ticks = std::max(params.max_ticks, kColonyLegBudget);
  return params;
}

std::string allColonyArms()
{
  std::string s;
  for (const ColonyArm& a : kArms)
    s += (s.empty() ? "" : ",") + a.name;
  return s;
}

std::vector<ColonyArm> parseColonyArms(const std::string& list)
{
  std::vector<ColonyArm> arms;
  for (const std::string& name : splitList(list))
  {
    const ColonyArm& a = armNamed(name);
    for (const ColonyArm& b : arms)
    {
      if (b.name == a.name)
        throw std::invalid_argument("colony arm '" + name + "' is given twice");
    }
    arms.push_back(a);
  }
  return arms;
}

void ColonyStudyParams::validate() const
{
  world.validate();
  trial.validate();
  paper.validate();
  colony.validate();
  if (fixed_world && fixed_world->sources().empty())
    throw std::invalid_argument("the colony's world file holds no food sources");
  if (fixed_world && !variations.empty())
    throw std::invalid_argument("variations need generated worlds, not a world file");
  if (!fixed_world && world.sources < 1)
    throw std::invalid_argument(paramError("sources", world.sources, "must be >= 1 for a colony"));
  if (arms.empty())
    throw std::invalid_argument(paramName("arms") + " is empty");
  if (foragers.empty())
    throw std::invalid_argument(paramName("foragers") + " is empty");
  for (int m : foragers)
  {
    if (m < 0 || colony.scouts + m > kMaxColonyRobots)
      throw std::invalid_argument(paramError(
          "foragers", m,
          "must be in 0.." + std::to_string(kMaxColonyRobots - colony.scouts) + " (scouts + foragers <= the limit)"));
  }
  if (std::find(foragers.begin(), foragers.end(), headline_foragers) == foragers.end())
    throw std::invalid_argument(paramError("headline", headline_foragers, "must be one of the sizes (foragers)"));
  if (headline_foragers < 0 || colony.scouts + headline_foragers > kMaxColonyRobots)
    throw std::invalid_argument(paramError("headline_foragers", headline_foragers,
                                           "must be in 0.." + std::to_string(kMaxColonyRobots - colony.scouts)));
  for (double p : losses)
  {
    if (!(p >= 0.0 && p <= 1.0))
      throw std::invalid_argument(paramError("loss", p, "must be in [0, 1]"));
  }
  size_t values = foragers.size() + losses.size();
  for (const ColonyVariation& v : variations)
    values += v.second.size();
  if (values > kMaxListValues)
    throw std::invalid_argument("the study's sizes, losses and variations hold " + std::to_string(values) +
                                " values: more than the limit of " + std::to_string(kMaxListValues));
  if (seeds < 1 || seeds > 100000)
    throw std::invalid_argument(paramError("seeds", seeds, "must be in 1..100000"));
  if (!core::seedsFit(first_seed, static_cast<uint64_t>(seeds)))
    throw std::invalid_argument(
        paramError("seed", first_seed,
                   "with " + std::to_string(seeds) + " seeds the last would pass 2^64 - 1 (seeds do not wrap)"));
  if (jobs < 1)
    throw std::invalid_argument(paramError("jobs", jobs, "must be >= 1"));
  if (series_step < 1)
    throw std::invalid_argument(paramError("series_step", series_step, "must be >= 1"));
  shardTrials(static_cast<size_t>(seeds), shard_index, shard_count);
  for (size_t k = 0; k < variations.size(); ++k)
  {
    const ColonyVariation& v = variations[k];
    for (size_t j = 0; j < k; ++j)
    {
      if (variations[j].first == v.first)
        throw std::invalid_argument("variation key '" + v.first + "' is given twice");
    }
    for (size_t i = 0; i < v.second.size(); ++i)
    {
      if (std::find(v.second.begin(), v.second.begin() + static_cast<std::ptrdiff_t>(i), v.second[i]) !=
          v.second.begin() + static_cast<std::ptrdiff_t>(i))
        throw std::invalid_argument(paramTextError(v.first, v.second[i], "given twice"));
      const GeneratorParams g = varied(world, v.first, v.second[i]);
      g.validate();
      if (g.sources < 1)
        throw std::invalid_argument(paramError(v.first, g.sources, "leaves no food sources for a colony"));
    }
  }
  const auto extra_losses =
      static_cast<size_t>(std::count_if(losses.begin(), losses.end(), [&](double l) { return l != colony.link.loss; }));
  const size_t runs = (foragers.size() * arms.size() + extra_losses +
                       [&]
                       {
                         size_t n = 0;
                         for (const ColonyVariation& v : variations)
                           n += v.second.size() * arms.size();
                         return n;
                       }()) *
                      static_cast<size_t>(seeds);
  if (runs > kMaxColonyRuns)
    throw std::invalid_argument("the study plans " + std::to_string(runs) + " runs: more than the limit of " +
                                std::to_string(kMaxColonyRuns));
  if (colony.ticks / series_step > kMaxSeriesPoints)
    throw std::invalid_argument(paramError("series_step", series_step,
                                           "gives more than " + std::to_string(kMaxSeriesPoints) + " points a run"));
}

std::string colonyRunKey(const ColonyRunSpec& s)
{
  return s.arm + "|" + std::to_string(s.foragers) + "|" + numberText(s.loss) + "|" + s.vary_key + "|" + s.vary_value +
         "|" + std::to_string(s.seed);
}

std::vector<ColonyRunSpec> planColonyRuns(const ColonyStudyParams& p)
{
  const auto range = shardTrials(static_cast<size_t>(p.seeds), p.shard_index, p.shard_count);
  std::vector<ColonyRunSpec> runs;
  auto add = [&](const std::string& arm, int m, double loss, const std::string& key, const std::string& value)
  {
    for (size_t i = range.first; i < range.second; ++i)
      runs.push_back(ColonyRunSpec{arm, m, loss, key, value, p.first_seed + i});
  };
  for (int m : p.foragers)
  {
    for (const ColonyArm& a : p.arms)
      add(a.name, m, p.colony.link.loss, "", "");
  }
  for (double loss : p.losses)
  {
    if (loss != p.colony.link.loss)
      add("shared", p.headline_foragers, loss, "", "");
  }
  for (const ColonyVariation& v : p.variations)
  {
    for (const std::string& value : v.second)
    {
      for (const ColonyArm& a : p.arms)
        add(a.name, p.headline_foragers, p.colony.link.loss, v.first, value);
    }
  }
  return runs;
}

World colonyWorld(const ColonyStudyParams& p, const ColonyRunSpec& s, WorldGenerator& generator)
{
  if (p.fixed_world)
    return *p.fixed_world;
  const GeneratorParams g = varied(p.world, s.vary_key, s.vary_value);
  Rng rng(s.seed);
  return generator.generate(g, rng);
}

std::vector<ColonyRow> runColonyStudy(const ColonyStudyParams& p, const std::function<void(size_t, size_t)>& progress)
{
  p.validate();
  const std::vector<ColonyRunSpec> runs = planColonyRuns(p);
  std::vector<ColonyRow> rows(runs.size());
  parallelFor<WorldGenerator>(
      runs.size(), p.jobs,
      [&](size_t i, WorldGenerator& generator)
      {
        const ColonyRunSpec& s = runs[i];
        const ColonyArm& arm = armNamed(s.arm);
        const World world = colonyWorld(p, s, generator);
        const ColonyResult r = runColony(world, arm.paper ? p.paper : p.trial, runParams(p, s), arm.strategy, s.seed);
        rows[i] = rowOf(s, r, p.series_step, p.colony.scouts);
      },
      progress);
  return rows;
}

std::string colonyRowsCsv(const std::vector<ColonyRow>& rows)
{
  std::ostringstream os;
  os << kCsvHeader << '\n';
  for (const ColonyRow& r : rows)
  {
    os << r.spec.arm << ',' << r.spec.foragers << ',' << numberText(r.spec.loss) << ',' << r.spec.vary_key << ','
       << r.spec.vary_value << ',' << r.spec.seed << ',' << r.ticks << ',' << r.robots << ',' << r.delivered << ','
       << formatNumber("%.3f", r.throughput()) << ',' << r.first_delivery << ',' << r.scout_trips << ','
       << r.forage_trips << ',' << r.failed_trips << ',' << r.lost << ',' << formatNumber("%.6f", r.idle_share) << ','
       << formatNumber("%.6f", r.scout_idle_share) << ',' << formatNumber("%.6f", r.forager_idle_share) << ','
       << r.door_waits << ',' << formatNumber("%.3f", r.mean_scout_trip) << ','
       << formatNumber("%.3f", r.mean_forage_trip) << ',' << r.routes_stored << ',' << r.stale_retired << ','
       << formatNumber("%.3f", r.mean_stale_life) << ',' << r.false_stale << ',' << r.stale_at_end << ','
       << r.link_transfers << ',' << r.link_delivered << ',' << r.link_damaged << ',' << r.link_damaged_refused << ','
       << r.corrupt_followed << ',';
    for (size_t k = 0; k < r.series.size(); ++k)
      os << (k ? ";" : "") << r.series[k];
    os << '\n';
  }
  return os.str();
}

namespace
{
/// One runs.csv line's fields in order, each read by its type and range; a field that is not is
/// refused naming the file, the line and the column by its header name.
class RowFields
{
public:
  RowFields(std::vector<std::string> fields, std::string where) : f_(std::move(fields)), where_(std::move(where))
  {
    static const std::vector<std::string> names = splitList(kCsvHeader);
    names_ = &names;
  }
  const std::string& text()
  {
    return f_[col_++];
  }
  int count(int64_t max = INT32_MAX)
  {
    return static_cast<int>(integer(0, max));
  }
  int64_t integer(int64_t lo, int64_t hi)
  {
    const auto v = parseIntIn(f_[col_], lo, hi);
    if (!v)
      fail("an integer in " + std::to_string(lo) + ".." + std::to_string(hi));
    ++col_;
    return *v;
  }
  uint64_t seed()
  {
    const auto v = parseUint64(f_[col_]);
    if (!v)
      fail("a seed below 2^64");
    ++col_;
    return *v;
  }
  double number(double lo, double hi)
  {
    const auto v = parseNumber(f_[col_]);
    if (!v || !(*v >= lo && *v <= hi))
      fail("a number in [" + formatNumber("%g", lo) + ", " + formatNumber("%g", hi) + "]");
    ++col_;
    return *v;
  }
  [[noreturn]] void fail(const std::string& expected) const
  {
    throw std::runtime_error(where_ + "column '" + (*names_)[col_] + "': expected " + expected + ", got '" + f_[col_] +
                             "'");
  }

private:
  std::vector<std::string> f_;
  std::string where_;
  const std::vector<std::string>* names_ = nullptr;
  size_t col_ = 0;
};
}  // namespace

std::vector<ColonyRow> parseColonyRowsCsv(const std::string& text, const std::string& file)
{
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line != kCsvHeader)
    throw std::runtime_error(file + ": line 1: expected the header '" + std::string(kCsvHeader) + "'");
  std::vector<ColonyRow> rows;
  int number = 1;
  constexpr double kBig = 1e12;
  while (std::getline(in, line))
  {
    ++number;
    const std::string where = file + ": line " + std::to_string(number) + ": ";
    std::vector<std::string> cut = splitList(line);
    if (cut.size() != kCsvColumns)
      throw std::runtime_error(where + "expected " + std::to_string(kCsvColumns) + " columns, got " +
                               std::to_string(cut.size()));
    RowFields f(std::move(cut), where);
    ColonyRow r;
    r.spec.arm = f.text();
    if (std::none_of(kArms.begin(), kArms.end(), [&](const ColonyArm& a) { return a.name == r.spec.arm; }))
      throw std::runtime_error(where + "column 'arm': unknown colony arm '" + r.spec.arm + "' (expected " +
                               allColonyArms() + ")");
    r.spec.foragers = f.count(kMaxColonyRobots);
    r.spec.loss = f.number(0.0, 1.0);
    r.spec.vary_key = f.text();
    r.spec.vary_value = f.text();
    r.spec.seed = f.seed();
    r.ticks = static_cast<int>(f.integer(1, kMaxColonyTicks));
    r.robots = static_cast<int>(f.integer(1, kMaxColonyRobots));
    r.delivered = f.count();
    f.number(0.0, kBig);  // throughput: made from delivered and ticks
    r.first_delivery = static_cast<int>(f.integer(-1, kMaxColonyTicks));
    r.scout_trips = f.count();
    r.forage_trips = f.count();
    r.failed_trips = f.count();
    r.lost = f.count(kMaxColonyRobots);
    r.idle_share = f.number(0.0, 1.0);
    r.scout_idle_share = f.number(0.0, 1.0);
    r.forager_idle_share = f.number(0.0, 1.0);
    r.door_waits = f.count();
    r.mean_scout_trip = f.number(0.0, kBig);
    r.mean_forage_trip = f.number(0.0, kBig);
    r.routes_stored = f.count();
    r.stale_retired = f.count();
    r.mean_stale_life = f.number(0.0, kBig);
    r.false_stale = f.count();
    r.stale_at_end = f.count();
    r.link_transfers = f.integer(0, INT64_MAX);
    r.link_delivered = f.integer(0, INT64_MAX);
    r.link_damaged = f.integer(0, INT64_MAX);
    r.link_damaged_refused = f.integer(0, INT64_MAX);
    r.corrupt_followed = f.count();
    const std::string series = f.text();
    for (const std::string& item : series.empty() ? std::vector<std::string>() : splitList(series, ';'))
    {
      const auto v = parseIntIn(item, 0, INT32_MAX);
      if (!v)
        throw std::runtime_error(where + "column 'series': expected counts separated by ';', got '" + series + "'");
      r.series.push_back(static_cast<int>(*v));
    }
    rows.push_back(std::move(r));
  }
  return rows;
}

Estimate meanOf(const std::vector<double>& v)
{
  Estimate e;
  e.n = v.size();
  if (v.empty())
    return e;
  double sum = 0.0;
  for (double x : v)
    sum += x;
  e.mean = sum / static_cast<double>(v.size());
  if (v.size() < 2)
    return e;
  double ss = 0.0;
  for (double x : v)
    ss += (x - e.mean) * (x - e.mean);
  e.ci95 = 1.96 * std::sqrt(ss / static_cast<double>(v.size() - 1) / static_cast<double>(v.size()));
  return e;
}

Ratio pairedRatio(const std::vector<double>& a, const std::vector<double>& b)
{
  Ratio r;
  r.n = std::min(a.size(), b.size());
  if (r.n == 0)
    return r;
  auto ratio = [&](const std::vector<size_t>& idx)
  {
    double x = 0.0, y = 0.0;
    for (size_t i : idx)
    {
      x += a[i];
      y += b[i];
    }
    return y > 0.0 ? x / y : std::numeric_limits<double>::infinity();
  };
  std::vector<size_t> idx(r.n);
  for (size_t i = 0; i < r.n; ++i)
    idx[i] = i;
  r.value = ratio(idx);
  Rng rng(1);
  constexpr int kResamples = 2000;
  std::vector<double> draws;
  draws.reserve(kResamples);
  for (int k = 0; k < kResamples; ++k)
  {
    for (size_t& i : idx)
      i = static_cast<size_t>(rng.uniformInt(0, static_cast<int>(r.n) - 1));
    draws.push_back(ratio(idx));
  }
  std::sort(draws.begin(), draws.end());
  r.lo = draws[static_cast<size_t>(0.025 * kResamples)];
  r.hi = draws[static_cast<size_t>(0.975 * kResamples) - 1];
  return r;
}

std::string colonySummaryCsv(const std::vector<ColonyRow>& rows)
{
  std::ostringstream os;
  os << "foragers,loss,vary_key,vary_value,arm,seeds,throughput,throughput_ci95,vs_search,vs_search_lo,vs_search_hi,"
        "vs_oracle,vs_oracle_lo,vs_oracle_hi,first_delivery,failed_share,lost_robots,idle_share,mean_forage_trip,"
        "mean_stale_life,corrupt_followed\n";
  for (const auto& set : groupRows(rows))
  {
    for (const ColonyArm& a : kArms)
    {
      const auto it = set.second.find(a.name);
      if (it == set.second.end())
        continue;
      const ArmFigures f = armFigures(it->second);
      const Ratio vs_search = ratioOf(set.second, a.name, "search");
      const Ratio vs_oracle = ratioOf(set.second, a.name, "oracle");
      auto ratio = [](const Ratio& r, double v) { return r.n && std::isfinite(v) ? formatNumber("%.3f", v) : ""; };
      auto mean = [](const Estimate& e, const char* fmt) { return e.n ? formatNumber(fmt, e.mean) : ""; };
      os << set.first.foragers << ',' << numberText(set.first.loss) << ',' << set.first.vary_key << ','
         << set.first.vary_value << ',' << a.name << ',' << it->second.size() << ','
         << formatNumber("%.3f", f.throughput.mean) << ',' << formatNumber("%.3f", f.throughput.ci95) << ','
         << ratio(vs_search, vs_search.value) << ',' << ratio(vs_search, vs_search.lo) << ','
         << ratio(vs_search, vs_search.hi) << ',' << ratio(vs_oracle, vs_oracle.value) << ','
         << ratio(vs_oracle, vs_oracle.lo) << ',' << ratio(vs_oracle, vs_oracle.hi) << ','
         << mean(f.first_delivery, "%.1f") << ',' << formatNumber("%.4f", f.failed_share) << ','
         << formatNumber("%.3f", f.lost_per_run) << ',' << formatNumber("%.4f", f.idle.mean) << ','
         << mean(f.forage_trip, "%.1f") << ',' << mean(f.stale_life, "%.1f") << ',' << f.corrupt_followed << '\n';
    }
  }
  return os.str();
}

std::string colonyFoodCsv(const ColonyStudyParams& p, const std::vector<ColonyRow>& rows)
{
  std::ostringstream os;
  os << "arm,tick,delivered_mean,delivered_ci95\n";
  const auto sets = groupRows(rows);
  const auto it = sets.find(SetKey{p.headline_foragers, p.colony.link.loss, "", ""});
  if (it == sets.end())
    return os.str();
  for (const ColonyArm& a : kArms)
  {
    const auto arm = it->second.find(a.name);
    if (arm == it->second.end() || arm->second.empty())
      continue;
    const size_t points = arm->second.front()->series.size();
    for (size_t k = 0; k < points; ++k)
    {
      std::vector<double> v;
      for (const ColonyRow* r : arm->second)
        v.push_back(k < r->series.size() ? r->series[k] : 0.0);
      const Estimate e = meanOf(v);
      os << a.name << ',' << (k + 1) * static_cast<size_t>(p.series_step) << ',' << formatNumber("%.3f", e.mean) << ','
         << formatNumber("%.3f", e.ci95) << '\n';
    }
  }
  return os.str();
}

namespace
{
/// What the study's worlds are, for the report's first lines.
std::string worldText(const ColonyStudyParams& p)
{
  if (!p.fixed_world)
    return std::to_string(p.world.sources) + " food sources of " + std::to_string(p.world.source_amount) + " units, " +
           numberText(p.world.target_min_distance) + "-" + numberText(p.world.target_max_distance) +
           " cells from the nest";
  int units = 0;
  for (const FoodSource& f : p.fixed_world->sources())
    units += f.amount;
  return "one world file of " + std::to_string(p.fixed_world->sources().size()) + " food sources, " +
         std::to_string(units) + " units in all";
}

/// One set's table: an arm a line.
std::string setTable(const ArmRows& set)
{
  std::ostringstream os;
  os << "| arm | food / 1000 ticks | x search | x oracle | first delivery | failed trips | lost robots | idle | "
        "foraging trip |\n";
  os << "|---|---:|---|---|---:|---:|---:|---:|---:|\n";
  for (const ColonyArm& a : kArms)
  {
    const auto it = set.find(a.name);
    if (it == set.end())
      continue;
    const ArmFigures f = armFigures(it->second);
    os << "| " << a.name << " | " << estimateText(f.throughput) << " | "
       << (a.name == "search" ? "1" : ratioText(ratioOf(set, a.name, "search"))) << " | "
       << (a.name == "oracle" ? "1" : ratioText(ratioOf(set, a.name, "oracle"))) << " | "
       << meanText(f.first_delivery, "%.0f") << " | " << formatNumber("%.1f", 100.0 * f.failed_share) << " % | "
       << formatNumber("%.2f", f.lost_per_run) << " | " << formatNumber("%.0f", 100.0 * f.idle.mean) << " % | "
       << meanText(f.forage_trip, "%.0f") << " |\n";
  }
  return os.str();
}

bool overlaps(const Estimate& a, const Estimate& b)
{
  return a.mean - a.ci95 <= b.mean + b.ci95 && b.mean - b.ci95 <= a.mean + a.ci95;
}
}  // namespace

std::string colonyHeadline(const ColonyStudyParams& p, const std::vector<ColonyRow>& rows)
{
  const auto sets = groupRows(rows);
  const auto it = sets.find(SetKey{p.headline_foragers, p.colony.link.loss, "", ""});
  if (it == sets.end())
    return "colony: no runs at the headline size\n";
  std::ostringstream os;
  os << "colony (" << p.colony.scouts << " scouts, " << p.headline_foragers << " foragers, " << p.colony.ticks
     << " ticks, " << p.seeds << " seeds): food per 1000 ticks\n";
  for (const ColonyArm& a : kArms)
  {
    const auto arm = it->second.find(a.name);
    if (arm == it->second.end())
      continue;
    os << "  " << a.name << std::string(9 - std::min<size_t>(8, a.name.size()), ' ')
       << estimateText(meanOf(throughputs(arm->second)));
    if (a.name != "search" && it->second.count("search"))
      os << "   x search " << ratioText(ratioOf(it->second, a.name, "search"));
    if (a.name != "oracle" && it->second.count("oracle"))
      os << "   x oracle " << ratioText(ratioOf(it->second, a.name, "oracle"));
    os << '\n';
  }
  return os.str();
}

namespace
{
using Sets = std::map<SetKey, ArmRows>;

/// The report's first lines: what ran, and the arms.
std::string reportIntro(const ColonyStudyParams& p)
{
  std::ostringstream os;
  os << "# lm_nav colony\n\n";
  os << p.colony.scouts << " scouts and M foragers (the search, private and oracle arms have as many robots, "
     << "all of one kind), " << p.colony.ticks << " ticks a run, " << p.seeds << " seeds from " << p.first_seed
     << ", the same worlds for every arm; " << worldText(p) << "; route policy " << toString(p.colony.policy)
     << ", scouts "
     << (p.colony.scouts_idle == ScoutIdle::Rest     ? "rest while a route is live"
         : p.colony.scouts_idle == ScoutIdle::Search ? "search again while a route is live"
                                                     : "forage while a route is live")
     << ", refine " << (p.colony.refine ? "on" : "off")
     << (p.colony.link_rate > 0 ? ", the link carries " + std::to_string(p.colony.link_rate) +
                                      (p.colony.link_rate == 1 ? " frame" : " frames") +
                                      " a tick (a scout stays in while its route is on the air)"
                                : std::string())
     << ". Intervals are 95 %: ± 1.96 standard errors over the seeds for the "
     << "means, 2000 bootstrap resamples of the seeds for the ratios.\n\n";
  os << "Arms: **shared** the colony (scouts hand routes to the store, foragers follow them); **paper** the same "
        "with the paper preset's robots; **private** no sharing, each robot searches and then forages with its "
        "own routes; **search** no memory, every trip a search; **oracle** the bound: every robot on shortest "
        "paths from ground truth, a cell a tick, never in another's way.\n\n";
  return os.str();
}

/// Throughput per arm against colony size, with the ratios.
std::string sizeSection(const ColonyStudyParams& p, const Sets& sets)
{
  std::ostringstream os;
  os << "## Against colony size\n\n";
  os << "| foragers | shared | private | search | oracle | shared x search | shared x oracle | intervals apart |\n";
  os << "|---:|---:|---:|---:|---:|---|---|---|\n";
  for (int m : p.foragers)
  {
    const auto it = sets.find(SetKey{m, p.colony.link.loss, "", ""});
    if (it == sets.end())
      continue;
    auto thr = [&](const std::string& arm)
    {
      const auto a = it->second.find(arm);
      return a == it->second.end() ? Estimate() : meanOf(throughputs(a->second));
    };
    auto text = [](const Estimate& e) { return e.n ? estimateText(e) : std::string("-"); };
    const Estimate sh = thr("shared"), se = thr("search");
    os << "| " << m << " | " << text(sh) << " | " << text(thr("private")) << " | " << text(se) << " | "
       << text(thr("oracle")) << " | " << ratioText(ratioOf(it->second, "shared", "search")) << " | "
       << ratioText(ratioOf(it->second, "shared", "oracle")) << " | "
       << (sh.n && se.n ? (overlaps(sh, se) ? "no" : "yes") : "-") << " |\n";
  }
  os << '\n';
  return os.str();
}

/// The shared colony over each link loss, at the headline size.
std::string lossSection(const ColonyStudyParams& p, const Sets& sets)
{
  std::ostringstream os;
  if (p.losses.size() > 1 || (p.losses.size() == 1 && p.losses.front() != p.colony.link.loss))
  {
    os << "## Against link loss (shared, " << p.headline_foragers << " foragers)\n\n";
    os << "| loss | food / 1000 ticks | of loss " << numberText(p.colony.link.loss)
       << " | routes handed over | damaged frames refused | corrupted routes followed |\n";
    os << "|---:|---:|---:|---:|---:|---:|\n";
    std::vector<double> losses = p.losses;
    if (std::find(losses.begin(), losses.end(), p.colony.link.loss) == losses.end())
      losses.insert(losses.begin(), p.colony.link.loss);
    const auto base = sets.find(SetKey{p.headline_foragers, p.colony.link.loss, "", ""});
    double base_thr = 0.0;
    if (base != sets.end() && base->second.count("shared"))
      base_thr = meanOf(throughputs(base->second.at("shared"))).mean;
    for (double loss : losses)
    {
      const auto it = sets.find(SetKey{p.headline_foragers, loss, "", ""});
      if (it == sets.end() || !it->second.count("shared"))
        continue;
      const auto& rs = it->second.at("shared");
      int64_t sent = 0, taken = 0, damaged = 0, refused = 0, corrupt = 0;
      for (const ColonyRow* r : rs)
      {
        sent += r->link_transfers;
        taken += r->link_delivered;
        damaged += r->link_damaged;
        refused += r->link_damaged_refused;
        corrupt += r->corrupt_followed;
      }
      const Estimate e = meanOf(throughputs(rs));
      os << "| " << numberText(loss) << " | " << estimateText(e) << " | "
         << formatNumber("%.0f", 100.0 * share(e.mean, base_thr)) << " % | " << taken << " of " << sent << " | "
         << refused << " of " << damaged << " | " << corrupt << " |\n";
    }
    os << '\n';
  }
  return os.str();
}

/// Every arm at each variation of the world, at the headline size.
std::string variationSections(const ColonyStudyParams& p, const Sets& sets)
{
  std::ostringstream os;
  for (const ColonyVariation& v : p.variations)
  {
    os << "## Against " << v.first << " (" << p.headline_foragers << " foragers)\n\n";
    for (const std::string& value : v.second)
    {
      const auto it = sets.find(SetKey{p.headline_foragers, p.colony.link.loss, v.first, value});
      if (it == sets.end())
        continue;
      os << "### " << v.first << " = " << value << "\n\n" << setTable(it->second) << '\n';
    }
  }
  return os.str();
}

/// The goals, met or missed, and why.
std::string goalsSection(const ColonyStudyParams& p, const Sets& sets, const std::vector<ColonyRow>& rows)
{
  std::ostringstream os;
  const auto head = sets.find(SetKey{p.headline_foragers, p.colony.link.loss, "", ""});
  os << "## Goals\n\n";
  {
    std::string apart, not_apart;
    for (int m : p.foragers)
    {
      const auto it = sets.find(SetKey{m, p.colony.link.loss, "", ""});
      if (m < 2 || it == sets.end() || !it->second.count("shared") || !it->second.count("search"))
        continue;
      const Estimate sh = meanOf(throughputs(it->second.at("shared")));
      const Estimate se = meanOf(throughputs(it->second.at("search")));
      std::string& into = sh.mean > se.mean && !overlaps(sh, se) ? apart : not_apart;
      into += (into.empty() ? "" : ", ") + std::to_string(m);
    }
    os << "- Sharing above no sharing (search) with intervals apart, at every size from 2: "
       << (not_apart.empty() ? "met" : "missed") << " (apart at " << (apart.empty() ? "none" : apart) << "; not at "
       << (not_apart.empty() ? "none" : not_apart) << ").\n";
  }
  if (head != sets.end() && head->second.count("shared"))
  {
    const Ratio s = ratioOf(head->second, "shared", "search");
    const Ratio o = ratioOf(head->second, "shared", "oracle");
    os << "- At " << p.headline_foragers << " foragers, sharing against no sharing (search): " << ratioText(s)
       << " (goal 2): " << (s.n && s.lo >= 2.0 ? "met" : "missed") << ".\n";
    os << "- Against the oracle: " << ratioText(o) << " (goal 0.5): " << (o.n && o.lo >= 0.5 ? "met" : "missed")
       << ".\n";
    const auto& sh = head->second.at("shared");
    const ArmFigures f = armFigures(sh);
    const Estimate& trip = f.forage_trip;
    os << "- Why: a foraging trip takes " << meanText(trip, "%.0f") << " ticks (the route repeats the "
       << "scout's random walk, loops and all, out and back); the first unit comes home at tick "
       << meanText(f.first_delivery, "%.0f") << " on average (a scout's, with the first route), and the colony's "
       << "robots are idle " << formatNumber("%.0f", 100.0 * f.idle.mean) << " % of the time: the scouts "
       << formatNumber("%.0f", 100.0 * f.scout_idle.mean) << " % (while a route is live), the foragers "
       << formatNumber("%.0f", 100.0 * f.forager_idle.mean) << " % (before the first route, and with none live).\n";
    if (trip.mean > 0.0 && !sh.empty())
    {
      // The most the routes as they are could give: every robot on a trip of that length, back to
      // back from the first tick, none idle, none failing.
      const double bound = 1000.0 * sh.front()->robots / trip.mean;
      const auto search = head->second.find("search");
      const auto oracle = head->second.find("oracle");
      os << "- The routes' own limit: " << sh.front()->robots << " robots on trips of "
         << formatNumber("%.0f", trip.mean) << " ticks back to back, none idle, would deliver "
         << formatNumber("%.1f", bound) << " per 1000 ticks";
      if (search != head->second.end())
        os << ", " << formatNumber("%.2f", bound / meanOf(throughputs(search->second)).mean) << " x search";
      if (oracle != head->second.end())
        os << ", " << formatNumber("%.2f", bound / meanOf(throughputs(oracle->second)).mean) << " x the oracle";
      os << ": a goal beyond that needs shorter routes, not less idling.\n";
    }
  }
  int corrupt = 0;
  for (const ColonyRow& r : rows)
    corrupt += r.corrupt_followed;
  os << "- Corrupted routes followed, over every run: " << corrupt << " (goal 0).\n";
  return os.str();
}

}  // namespace

std::string colonyReport(const ColonyStudyParams& p, const std::vector<ColonyRow>& rows)
{
  const Sets sets = groupRows(rows);
  std::string out = reportIntro(p);
  const auto head = sets.find(SetKey{p.headline_foragers, p.colony.link.loss, "", ""});
  if (head != sets.end())
    out += "## At " + std::to_string(p.headline_foragers) + " foragers\n\n" + setTable(head->second) + "\n";
  return out + sizeSection(p, sets) + lossSection(p, sets) + variationSections(p, sets) + goalsSection(p, sets, rows);
}

}  // namespace lab
}  // namespace lm_nav
