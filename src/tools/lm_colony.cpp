// lm_colony: the foraging colony's study, headless and seeded: every arm (the colony and its
// baselines) on the same worlds over colony sizes, link losses and world variations; the runs'
// CSV, the summary, the food-over-time table and the report written to a folder. A study split
// into shards (one per machine or core) and merged gives exactly the files one run writes.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <unordered_map>
#include <vector>

#include "cli.h"
#include "config_dir.h"
#include "experiment_shards.h"
#include "lm_nav/core/param_text.h"
#include "lm_nav/lab/colony_study.h"
#include "lm_nav/lab/limits.h"
#include "lm_nav/lab/output_files.h"
#include "lm_nav/lab/presets.h"
#include "lm_nav/lab/world_io.h"
#include "lm_nav/lab/yaml_text.h"

namespace
{
namespace lab = lm_nav::lab;
using lm_nav::cli::UsageError;

const char* kDescription =
    R"(Runs the foraging colony (doc/colony.md) and its baselines on the same seeded worlds: for each
seed a generated world with food sources (--world, generator keys as lm_world's), every arm at
every colony size (--foragers), the shared colony at each link loss (--loss) and every arm at
each variation (--vary), all at the headline size (--headline). Arms:
  shared    K scouts hand their routes to the store over the link; M foragers follow them
  paper     the same with the paper preset's robots
  private   no sharing: K + M robots each search, then forage with their own routes
  search    no memory: every trip of K + M robots is a search, home by its reversed route
  oracle    the bound: K + M robots on shortest paths from ground truth, never in each other's way
Writes to --out: runs.csv (one line a run), summary.csv (per set and arm, with 95 % intervals
and the ratios to search and oracle), food_over_time.csv and report.md; prints the headline.
  lm_colony [OPTIONS] --shard K/N --out D  part K of N of the seeds, to be merged (D/shard.txt, D/runs.csv)
  lm_colony merge D1 D2 ... --out DIR      the shards' parts together: the files one run writes)";

const char* kFooter = R"(Limits: --seeds 1..100000, --ticks 1..1000000, --scouts + each of --foragers <= 256,
--foragers, --loss and --vary values at most 64 together, --link-rate 0..1000, --jobs 1..256,
seeds below 2^64.
Exit status: 0 ok, 2 bad arguments, a bad file or an output that cannot be written (nothing is
written before every run is done).
)";

const char* const kDefaultWorld = lab::kColonyWorld;

/// The options that define a study, as given: what a shard records and a merge checks.
struct StudyOptions
{
  long seeds = 20;
  uint64_t seed = 1;
  long ticks = 5000;
  long scouts = 2;
  long headline = -1;  ///< not given: 8 when it is one of the sizes, else the largest
  long link_rate = 0;
  std::optional<std::string> foragers, arms, loss, vary, world, world_file, preset, params, policy, scouts_idle, refine;
};

lm_nav::tools::Fields fields(const StudyOptions& o)
{
  lm_nav::tools::Fields f = {{"seeds", std::to_string(o.seeds)},
                             {"seed", std::to_string(o.seed)},
                             {"ticks", std::to_string(o.ticks)},
                             {"scouts", std::to_string(o.scouts)}};
  if (o.headline >= 0)
    f.emplace_back("headline", std::to_string(o.headline));
  if (o.link_rate > 0)
    f.emplace_back("link-rate", std::to_string(o.link_rate));
  const std::vector<std::pair<const char*, const std::optional<std::string>*>> texts = {
      {"foragers", &o.foragers}, {"arms", &o.arms},
      {"loss", &o.loss},         {"vary", &o.vary},
      {"world", &o.world},       {"world-file", &o.world_file},
      {"preset", &o.preset},     {"params", &o.params},
      {"policy", &o.policy},     {"scouts-idle", &o.scouts_idle},
      {"refine", &o.refine}};
  for (const auto& t : texts)
  {
    if (*t.second)
      f.emplace_back(t.first, **t.second);
  }
  return f;
}

StudyOptions fromFields(const lm_nav::tools::ShardManifest& m)
{
  StudyOptions o;
  for (const auto& kv : m.fields)
  {
    const std::string& k = kv.first;
    const std::string& v = kv.second;
    if (lm_nav::tools::isDigestField(k))
      continue;  // checked by merge against the files as they are now
    auto integer = [&](long& into, long lo, long hi) { into = lm_nav::cli::parseInt("--" + k, v, lo, hi); };
    if (k == "seeds")
      integer(o.seeds, 1, 100000);
    else if (k == "seed")
      o.seed = lm_nav::cli::parseSeed("--seed", v);
    else if (k == "ticks")
      integer(o.ticks, 1, lab::kMaxColonyTicks);
    else if (k == "scouts")
      integer(o.scouts, 0, lab::kMaxColonyRobots);
    else if (k == "headline")
      integer(o.headline, 0, lab::kMaxColonyRobots);
    else if (k == "link-rate")
      integer(o.link_rate, 0, 1000);
    else if (k == "foragers")
      o.foragers = v;
    else if (k == "arms")
      o.arms = v;
    else if (k == "loss")
      o.loss = v;
    else if (k == "vary")
      o.vary = v;
    else if (k == "world")
      o.world = v;
    else if (k == "world-file")
      o.world_file = v;
    else if (k == "preset")
      o.preset = v;
    else if (k == "params")
      o.params = v;
    else if (k == "policy")
      o.policy = v;
    else if (k == "scouts-idle")
      o.scouts_idle = v;
    else if (k == "refine")
      o.refine = v;
    else
      throw std::runtime_error(m.dir + "/shard.txt: unknown field '" + k + "'");
  }
  return o;
}

std::vector<int> parseSizes(const std::string& text)
{
  std::vector<int> out;
  for (const std::string& item : lm_nav::core::splitList(text))
  {
    const auto v = lm_nav::core::parseIntIn(item, 0, lab::kMaxColonyRobots);
    if (!v)
      throw UsageError("--foragers '" + item + "': expected an integer in 0.." + std::to_string(lab::kMaxColonyRobots));
    if (std::find(out.begin(), out.end(), *v) != out.end())
      throw UsageError("--foragers " + item + " is given twice");
    out.push_back(static_cast<int>(*v));
  }
  return out;
}

std::vector<double> parseLosses(const std::string& text)
{
  std::vector<double> out;
  for (const std::string& item : lm_nav::core::splitList(text))
  {
    const auto v = lm_nav::core::parseNumber(item);
    if (!v || !(*v >= 0.0 && *v <= 1.0))
      throw UsageError("--loss '" + item + "': expected a share in [0, 1]");
    if (std::find(out.begin(), out.end(), *v) != out.end())
      throw UsageError("--loss " + item + " is given twice");
    out.push_back(*v);
  }
  return out;
}

/// "key=v1,v2;key2=v3": generator keys (or band=LO-HI) varied at the headline size.
std::vector<lab::ColonyVariation> parseVariations(const std::string& text)
{
  std::vector<lab::ColonyVariation> out;
  for (const std::string& part : lm_nav::core::splitList(text, ';'))
  {
    const size_t eq = part.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == part.size())
      throw UsageError("--vary '" + part + "': expected KEY=V1,V2,...");
    out.emplace_back(part.substr(0, eq), lm_nav::core::splitList(part.substr(eq + 1)));
    for (const std::string& v : out.back().second)
    {
      if (v.empty())
        throw UsageError("--vary '" + part + "': an empty value");
    }
  }
  return out;
}

bool yesNo(const std::string& option, const std::optional<std::string>& v, bool fallback)
{
  if (!v)
    return fallback;
  if (*v == "yes")
    return true;
  if (*v == "no")
    return false;
  throw UsageError("--" + option + " '" + *v + "': expected yes or no");
}

/// The colony's named choices: the forager's policy, the scouts' mode, refinement.
void applyChoices(lab::ColonyParams& colony, const StudyOptions& o)
{
  if (o.policy)
  {
    const auto policy = lab::parseRoutePolicy(*o.policy);
    if (!policy)
      throw UsageError("--policy '" + *o.policy + "': expected newest, shortest or least_used");
    colony.policy = *policy;
  }
  if (o.scouts_idle)
  {
    const auto idle = lab::parseScoutIdle(*o.scouts_idle);
    if (!idle)
      throw UsageError("--scouts-idle '" + *o.scouts_idle + "': expected rest, search or forage");
    colony.scouts_idle = *idle;
  }
  colony.refine = yesNo("refine", o.refine, true);
  colony.link_rate = static_cast<int>(o.link_rate);
}

/// A digest of every file a study reads (its robots' preset, the paper arm's, its world file), so
/// that a merge notices a file changed since the shards ran.
lm_nav::tools::Fields digests(const StudyOptions& o)
{
  const std::string config_dir = lm_nav::tools::configDir();
  lm_nav::tools::Fields files = {{"digest-preset", lab::presetPath(o.preset.value_or("lm_nav"), config_dir)},
                                 {"digest-paper-preset", lab::presetPath("paper", config_dir)}};
  if (o.world_file)
    files.emplace_back("digest-world", *o.world_file);
  return lm_nav::tools::fileDigests(files);
}

lab::ColonyStudyParams configure(const StudyOptions& o)
{
  lab::ColonyStudyParams p;
  const std::string config_dir = lm_nav::tools::configDir();
  try
  {
    lab::applyGeneratorSpec(p.world, o.world.value_or(kDefaultWorld));
    lab::applyParamFile(p.trial, lab::presetPath(o.preset.value_or("lm_nav"), config_dir));
    lm_nav::core::applyTrialSpec(p.trial, o.params.value_or(""));
    lab::applyParamFile(p.paper, lab::presetPath("paper", config_dir));
    if (o.arms)
      p.arms = lab::parseColonyArms(*o.arms);
  }
  catch (const std::invalid_argument& e)
  {
    throw UsageError(std::string("--world/--preset/--params/--arms: ") + e.what());
  }
  if (o.world_file)
  {
    if (o.world || o.vary)
      throw UsageError("--world-file excludes --world and --vary (the file is the world)");
    p.fixed_world = std::make_shared<lm_nav::core::World>(lab::loadWorld(*o.world_file));
  }
  p.trial = lab::colonyRobots(p.trial);
  p.paper = lab::colonyRobots(p.paper);
  p.seeds = static_cast<int>(o.seeds);
  p.first_seed = o.seed;
  p.colony.ticks = static_cast<int>(o.ticks);
  p.colony.scouts = static_cast<int>(o.scouts);
  if (o.foragers)
    p.foragers = parseSizes(*o.foragers);
  if (p.foragers.empty())
    throw UsageError("--foragers: expected at least one size");
  if (o.headline >= 0)
    p.headline_foragers = static_cast<int>(o.headline);
  else if (std::find(p.foragers.begin(), p.foragers.end(), 8) == p.foragers.end())
    p.headline_foragers = *std::max_element(p.foragers.begin(), p.foragers.end());
  if (o.loss)
    p.losses = parseLosses(*o.loss);
  if (o.vary)
    p.variations = parseVariations(*o.vary);
  applyChoices(p.colony, o);
  lm_nav::cli::checkSeedRange("--seed", o.seed, "--seeds", static_cast<uint64_t>(o.seeds));
  try
  {
    p.validate();
  }
  catch (const std::invalid_argument& e)
  {
    throw UsageError(e.what());
  }
  return p;
}

/// The largest shard's runs.csv a merge reads (a run's line is under 1 KB at 5000 ticks).
constexpr int64_t kMaxRunsBytes = int64_t{1} << 30;

const std::vector<std::string> kOutputs = {"runs.csv", "summary.csv", "food_over_time.csv", "report.md"};

/// The study's files and the headline printed.
std::string report(const lab::ColonyStudyParams& p, const std::vector<lab::ColonyRow>& rows,
                   const std::optional<std::string>& out, lab::OutputFiles& files)
{
  std::string text = lab::colonyHeadline(p, rows);
  if (!out)
    return text;
  const std::string dir = lab::trimSlashes(*out);
  files.add(dir + "/runs.csv", lab::colonyRowsCsv(rows));
  files.add(dir + "/summary.csv", lab::colonySummaryCsv(rows));
  files.add(dir + "/food_over_time.csv", lab::colonyFoodCsv(p, rows));
  files.add(dir + "/report.md", lab::colonyReport(p, rows));
  files.removeStale(dir + "/shard.txt");
  return text + "written: " + dir + "/{runs.csv,summary.csv,food_over_time.csv,report.md}\n";
}

/// The shards' runs in the order one run gives them; refuses a run missing, given twice or not
/// of its shard's part.
std::vector<lab::ColonyRow> mergeRuns(const lab::ColonyStudyParams& base,
                                      const std::vector<lm_nav::tools::ShardManifest>& shards)
{
  lab::ColonyStudyParams whole = base;
  whole.shard_index = whole.shard_count = 1;
  const std::vector<lab::ColonyRunSpec> plan = lab::planColonyRuns(whole);
  std::vector<std::optional<lab::ColonyRow>> placed(plan.size());
  std::unordered_map<std::string, size_t> index;
  for (size_t k = 0; k < plan.size(); ++k)
    index.emplace(lab::colonyRunKey(plan[k]), k);
  for (const auto& shard : shards)
  {
    lab::ColonyStudyParams part = base;
    part.shard_index = shard.index;
    part.shard_count = shard.count;
    const std::vector<lab::ColonyRunSpec> mine = lab::planColonyRuns(part);
    const std::string file = shard.dir + "/runs.csv";
    std::string text;
    try
    {
      text = lab::readYamlFile(file, kMaxRunsBytes);
    }
    catch (const std::exception& e)
    {
      throw std::runtime_error(file + ": " + e.what());
    }
    std::vector<lab::ColonyRow> rows = lab::parseColonyRowsCsv(text, file);
    if (rows.size() != mine.size())
      throw std::runtime_error(file + ": " + std::to_string(rows.size()) + " runs, expected " +
                               std::to_string(mine.size()) + " for part " + std::to_string(shard.index) + "/" +
                               std::to_string(shard.count));
    for (size_t i = 0; i < rows.size(); ++i)
    {
      const std::string key = lab::colonyRunKey(rows[i].spec);
      if (key != lab::colonyRunKey(mine[i]))
        throw std::runtime_error(file + ": line " + std::to_string(i + 2) + ": not the run part " +
                                 std::to_string(shard.index) + "/" + std::to_string(shard.count) +
                                 " has in that place");
      placed[index.at(key)] = std::move(rows[i]);
    }
  }
  std::vector<lab::ColonyRow> out;
  for (size_t k = 0; k < plan.size(); ++k)
  {
    if (!placed[k])
      throw std::runtime_error("merge: run " + plan[k].arm + " foragers " + std::to_string(plan[k].foragers) +
                               " seed " + std::to_string(plan[k].seed) + " is in no shard");
    out.push_back(std::move(*placed[k]));
  }
  return out;
}

std::function<void(size_t, size_t)> progress(bool quiet)
{
  return [quiet](size_t done, size_t total)
  {
    if (!quiet && (done % 20 == 0 || done == total))
      std::fprintf(stderr, "\rcolony runs: %zu / %zu", done, total), std::fflush(stderr);
    if (!quiet && done == total)
      std::fprintf(stderr, "\n");
  };
}

/// What the command line gives: the study's options and how to run it.
struct Invocation
{
  StudyOptions o;
  long jobs = std::min<long>(std::max(1u, std::thread::hardware_concurrency()), lab::kMaxJobs);
  std::optional<std::string> out, shard, merge_out;
  bool quiet = false;
  std::vector<std::string> merge_dirs;
};

/// Declares every option into `in`; returns the merge subcommand.
lm_nav::cli::Command declare(lm_nav::cli::CommandLine& cl, Invocation& in)
{
  StudyOptions& o = in.o;
  cl.root()
      .integer("seeds", "N", o.seeds, 1, 100000, "seeds a set (default 20); seed S + i makes world i and its robots")
      .seed("seed", "S", o.seed, "first seed (default 1)")
      .integer("ticks", "T", o.ticks, 1, lab::kMaxColonyTicks, "ticks a run (default 5000)")
      .integer("scouts", "K", o.scouts, 0, lab::kMaxColonyRobots, "scouts (default 2)")
      .text("foragers", "LIST", o.foragers, "colony sizes M (default 1,2,4,8,16,32)")
      .integer("headline", "M", o.headline, 0, lab::kMaxColonyRobots,
               "the size the losses and variations run at, one of --foragers (default 8,\n"
               "or the largest size when 8 is not one)")
      .text("arms", "LIST", o.arms, "arms run (default shared,paper,private,search,oracle)")
      .text("loss", "LIST", o.loss, "link loss shares for the shared colony at the headline size (default 0)")
      .integer("link-rate", "R", o.link_rate, 0, 1000,
               "frames the link carries a tick: a scout stays in while its route is on the air\n"
               "(default 0: a transfer takes no time)")
      .text("vary", "SPEC", o.vary,
            "world variations at the headline size: KEY=V1,V2;KEY2=... over generator\n"
            "keys (sources, source_amount, ...) or band=LO-HI (the food's distance)")
      .text("world", "SPEC", o.world, std::string("generator keys for every world (default ") + kDefaultWorld + ")")
      .text("world-file", "FILE", o.world_file,
            "every run on this world file (with food sources): the seeds vary the robots only")
      .text("preset", "P", o.preset, "the robots' preset: a name (lm_nav, the default; paper) or a YAML file")
      .text("params", "SPEC", o.params, "trial parameters over the preset, key=value,...")
      .text("policy", "P", o.policy, "the route a forager takes: newest (default), shortest, least_used")
      .text("scouts-idle", "MODE", o.scouts_idle,
            "what scouts do while a route is live: rest (the default), search, forage")
      .text("refine", "yes|no", o.refine,
            "a forager that got to food in fewer steps stores its own way (yes, the default)")
      .integer("jobs", "J", in.jobs, 1, lab::kMaxJobs,
               "worker threads (default: the number of cores); results do not depend on it")
      .text("shard", "K/N", in.shard, "runs part K of N of every set's seeds only, for merge (needs --out)")
      .text("out", "DIR", in.out, "writes DIR/runs.csv, summary.csv, food_over_time.csv and report.md")
      .flag("quiet", in.quiet, "no progress line");
  lm_nav::cli::Command merge_cmd =
      cl.root().subcommand("merge", "merges the shards in the folders DIR... into one run's files");
  merge_cmd.positional("DIR", in.merge_dirs, "a shard's --out folder")
      .text("out", "DIR", in.merge_out, "writes the files one run's --out writes");
  return merge_cmd;
}

/// lm_colony merge: the shards' runs checked (parts, options, the files' digests) and reported
/// as one run's; returns what is printed once the files are written.
std::string merge(const Invocation& in, lab::OutputFiles& files)
{
  if (fields(in.o) != fields(StudyOptions()) || in.out || in.shard)
    throw UsageError("merge takes the study's options from the shards, and its --out after 'merge'");
  if (in.merge_dirs.empty())
    throw UsageError("merge needs the shards' folders");
  std::vector<lm_nav::tools::ShardManifest> shards;
  for (const std::string& dir : in.merge_dirs)
    shards.push_back(lm_nav::tools::readManifest(dir));
  lm_nav::tools::checkShards(shards);
  const StudyOptions o = fromFields(shards.front());
  lm_nav::tools::checkDigests(shards.front(), digests(o));
  const lab::ColonyStudyParams p = configure(o);
  if (in.merge_out)
    files.makeFolder(*in.merge_out);
  return report(p, mergeRuns(p, shards), in.merge_out, files);
}

/// The study, or with --shard its part K/N (DIR/shard.txt and DIR/runs.csv, for merge); returns
/// what is printed once the files are written.
std::string study(const Invocation& in, lab::OutputFiles& files)
{
  lab::ColonyStudyParams p = configure(in.o);
  p.jobs = static_cast<int>(in.jobs);
  lm_nav::tools::Fields recorded;  // a shard's options and the digests of its files
  if (in.shard)
  {
    std::tie(p.shard_index, p.shard_count) = lm_nav::tools::parseShard("--shard", *in.shard);
    if (!in.out)
      throw UsageError("--shard needs --out DIR (the shard's part goes there)");
    p.validate();
    recorded = fields(in.o);
    for (auto& kv : digests(in.o))
      recorded.push_back(std::move(kv));
  }
  if (in.out)
    files.makeFolder(*in.out);
  const std::vector<lab::ColonyRow> rows = lab::runColonyStudy(p, progress(in.quiet || !isatty(fileno(stderr))));
  if (!in.shard)
    return report(p, rows, in.out, files);
  const std::string dir = lab::trimSlashes(*in.out);
  files.add(dir + "/shard.txt", lm_nav::tools::manifestText({"", p.shard_index, p.shard_count, recorded}));
  files.add(dir + "/runs.csv", lab::colonyRowsCsv(rows));
  for (const std::string& name : kOutputs)
  {
    if (name != "runs.csv")
      files.removeStale(dir + "/" + name);
  }
  return lm_nav::cli::format("shard %d/%d: %zu runs; written: %s/{shard.txt,runs.csv}\n", p.shard_index, p.shard_count,
                             rows.size(), dir.c_str());
}
}  // namespace

int main(int argc, char** argv)
{
  try
  {
    lm_nav::cli::CommandLine cl("lm_colony", kDescription, kFooter);
    Invocation in;
    lm_nav::cli::Command merge_cmd = declare(cl, in);
    if (!cl.parse(argc, argv))
      return 0;
    lab::OutputFiles files;
    files.commit(merge_cmd.chosen() ? merge(in, files) : study(in, files));
    return 0;
  }
  catch (const UsageError& e)
  {
    std::cerr << "lm_colony: " << e.what() << "\n(see lm_colony --help)\n";
    return 2;
  }
  catch (const std::exception& e)
  {
    std::cerr << "lm_colony: " << e.what() << "\n";
    return 2;
  }
}
