// lm_experiment: the paper's whole table of experiments in batch, with the table, a picture of one
// trial and the per-trial CSV written to an output folder; a batch split into shards (one per
// machine or core) and the shards merged into exactly the files one run writes.
#include <dirent.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <thread>
#include <tuple>

#include "cli.h"
#include "config_dir.h"
#include "experiment_shards.h"
#include "lm_nav/lab/experiment.h"
#include "lm_nav/lab/limits.h"
#include "lm_nav/lab/output_files.h"
#include "lm_nav/lab/presets.h"
#include "lm_nav/lab/render.h"
#include "lm_nav/lab/report_md.h"
#include "lm_nav/lab/studies.h"
#include "lm_nav/lab/trial_render.h"
#include "lm_nav/lab/world_io.h"

namespace
{
namespace core = lm_nav::core;
namespace lab = lm_nav::lab;
using lm_nav::cli::UsageError;

const char* kDescription = R"(Runs N seeded trials (default 50) on each kind of generated world (obstacles yes/no x
landmarks regular/irregular) and prints Table 3 beside the paper's figures.
  lm_experiment [OPTIONS]                      the whole batch
  lm_experiment [OPTIONS] --shard K/N --out D  part K of N of it, to be merged (D/shard.txt, D/rows.csv)
  lm_experiment merge D1 D2 ... [--out DIR]    the shards' parts together: the report and files of
                                               one run with the same options, byte for byte)";

const char* kFooter = R"(Shards: part K of N runs trials floor((K-1)T/N) .. floor(KT/N)-1 of each kind (T = --trials,
or --sweep-trials for the sweeps), i.e. seeds S + those; the N parts cover every trial once.
merge needs every part of one configuration (the same options but --shard, --out, --jobs and
--quiet) and refuses anything else, naming the folder and the field; it reads --world, --paper
and --preset files again, which must be where the shards found them, unchanged (shard.txt
holds a digest of each).
Limits: --trials and --sweep-trials 1..100000, --jobs 1..256, --shard N 1..100000, seeds below
2^64 (the last trial's seed too); generated worlds as lm_world's. The report and every file of
--out are written only when the whole batch has run, all together (nothing is left behind when
one of them fails, or when the run is interrupted); files an earlier run left in --out that this
one does not write (a sweep's) are removed with the commit.
Exit status: 0 done, 2 bad arguments or input, or an output that cannot be written.
)";

/// The options that define a batch, as given: what a shard records and a merge checks.
struct BatchOptions
{
  long trials = 50;
  long sweep_trials = 0;  ///< 0: as trials
  uint64_t seed = 1;
  std::optional<std::string> topology, kinds, followers, preset, params, world_params, world, paper, sweep;
  bool deviations = false;
  bool ablation = false;
};

lm_nav::tools::Fields fields(const BatchOptions& o)
{
  lm_nav::tools::Fields f = {{"trials", std::to_string(o.trials)},
                             {"sweep-trials", std::to_string(o.sweep_trials)},
                             {"seed", std::to_string(o.seed)},
                             {"deviations", o.deviations ? "yes" : "no"},
                             {"ablation", o.ablation ? "yes" : "no"}};
  const std::vector<std::pair<std::string, const std::optional<std::string>*>> texts = {
      {"topology", &o.topology}, {"kinds", &o.kinds},   {"followers", &o.followers},
      {"preset", &o.preset},     {"params", &o.params}, {"world-params", &o.world_params},
      {"world", &o.world},       {"paper", &o.paper},   {"sweep", &o.sweep}};
  for (const auto& [key, value] : texts)
  {
    if (*value)
      f.emplace_back(key, **value);
  }
  return f;
}

/// A digest of every file a batch reads (world, paper table, presets), so that a merge notices a
/// file changed since the shards ran: FNV-1a, 64 bits, in hex.
lm_nav::tools::Fields digests(const BatchOptions& o)
{
  const std::string config_dir = lm_nav::tools::configDir();
  lm_nav::tools::Fields files = {{"digest-paper", o.paper.value_or(config_dir + "/reference/paper_table3.csv")}};
  if (o.world)
    files.emplace_back("digest-world", *o.world);
  if (o.preset && !o.preset->empty())
    files.emplace_back("digest-preset", lab::presetPath(*o.preset, config_dir));
  if (o.deviations)
    files.emplace_back("digest-paper-preset", lab::presetPath("paper", config_dir));
  return lm_nav::tools::fileDigests(files);
}

BatchOptions fromFields(const lm_nav::tools::ShardManifest& m)
{
  BatchOptions o;
  const std::string where = m.dir + "/shard.txt: ";
  for (const auto& [key, value] : m.fields)
  {
    std::optional<std::string>* text = key == "topology"       ? &o.topology
                                       : key == "kinds"        ? &o.kinds
                                       : key == "followers"    ? &o.followers
                                       : key == "preset"       ? &o.preset
                                       : key == "params"       ? &o.params
                                       : key == "world-params" ? &o.world_params
                                       : key == "world"        ? &o.world
                                       : key == "paper"        ? &o.paper
                                       : key == "sweep"        ? &o.sweep
                                                               : nullptr;
    if (lm_nav::tools::isDigestField(key))
      continue;  // checked by merge against the files as they are now
    try
    {
      if (text)
        *text = value;
      else if (key == "trials")
        o.trials = lm_nav::cli::parseInt("field 'trials'", value, 1, lab::kMaxTrials);
      else if (key == "sweep-trials")
        o.sweep_trials = lm_nav::cli::parseInt("field 'sweep-trials'", value, 0, lab::kMaxTrials);
      else if (key == "seed")
        o.seed = lm_nav::cli::parseSeed("field 'seed'", value);
      else if (key == "deviations" && (value == "yes" || value == "no"))
        o.deviations = value == "yes";
      else if (key == "ablation" && (value == "yes" || value == "no"))
        o.ablation = value == "yes";
      else
        throw std::runtime_error("field '" + key + "' = '" + value + "' is not one lm_experiment writes");
    }
    catch (const std::exception& e)
    {
      throw std::runtime_error(where + e.what());
    }
  }
  return o;
}

lab::WorldKind parseKind(const std::string& text)
{
  lab::GeneratorParams gp;
  lab::applyGeneratorSpec(gp, text);
  return lab::WorldKind{gp.obstacles, gp.layout, {}};
}

/// A batch configured from its options, every check on them done.
struct Batch
{
  lab::ExperimentParams p;
  std::vector<lab::PaperRow> paper;
  std::string preset;
  std::vector<std::pair<std::string, std::vector<std::string>>> sweeps;
  std::vector<std::pair<std::string, std::string>> paper_values;  ///< with --deviations
  std::vector<lab::Deviation> ablation;                           ///< with --ablation: the rules, no rows yet
  int sweep_trials = 0;
};

std::vector<lab::WorldKind> parseKinds(const std::string& kinds)
{
  if (kinds == "all")
    return lab::tableKinds();
  std::vector<lab::WorldKind> out;
  size_t start = 0;
  while (start <= kinds.size())
  {
    size_t end = kinds.find(';', start);
    if (end == std::string::npos)
      end = kinds.size();
    if (end > start)
    {
      out.push_back(parseKind(kinds.substr(start, end - start)));
      for (size_t i = 0; i + 1 < out.size(); ++i)
      {
        if (out[i].name() == out.back().name())
          throw std::invalid_argument("kind '" + out.back().name() + "' given twice");
      }
    }
    start = end + 1;
  }
  return out;
}

void configureWorlds(lab::ExperimentParams& p, const BatchOptions& o)
{
  try
  {
    lab::applyGeneratorSpec(p.world, o.world_params.value_or(""));
    p.kinds = parseKinds(o.kinds.value_or("all"));
  }
  catch (const std::invalid_argument& e)
  {
    throw UsageError(std::string("--world-params/--kinds: ") + e.what());
  }
  if (const auto& file = o.world)
  {
    auto world = std::make_shared<core::World>(lab::loadTrialWorld(*file));
    lab::WorldKind kind = p.kinds.size() == 1 ? p.kinds[0] : lab::WorldKind();
    kind.obstacles = world->obstacleCellCount() > 0;
    const size_t slash = file->find_last_of('/');
    kind.label = "world " + (slash == std::string::npos ? *file : file->substr(slash + 1));
    p.kinds = {kind};
    p.fixed_world = world;
  }
}

Batch configure(const BatchOptions& o)
{
  Batch b;
  lab::ExperimentParams& p = b.p;
  p.trials_per_kind = static_cast<int>(o.trials);
  p.first_seed = o.seed;
  const std::string topo = o.topology.value_or("mixed");
  if (topo == "mixed")
    p.topology = lab::TopologyMix::Mixed;
  else if (topo == "bounded")
    p.topology = lab::TopologyMix::Bounded;
  else if (topo == "torus")
    p.topology = lab::TopologyMix::Torus;
  else
    throw UsageError("--topology '" + topo + "': expected mixed, bounded or torus");
  try
  {
    p.followers = lab::parseFollowerKinds(o.followers.value_or("route"));
  }
  catch (const std::invalid_argument& e)
  {
    throw UsageError(std::string("--followers: ") + e.what());
  }
  const std::string config_dir = lm_nav::tools::configDir();
  b.preset = o.preset.value_or("");
  if (!b.preset.empty())
    lab::applyParamFile(p.trial, lab::presetPath(b.preset, config_dir));
  try
  {
    core::applyTrialSpec(p.trial, o.params.value_or(""));
  }
  catch (const std::invalid_argument& e)
  {
    throw UsageError(std::string("--params: ") + e.what());
  }
  configureWorlds(p, o);
  b.paper = lab::loadPaperTable(o.paper.value_or(config_dir + "/reference/paper_table3.csv"));
  try
  {
    b.sweeps = lab::parseSweeps(p, o.sweep.value_or(""));
  }
  catch (const std::invalid_argument& e)
  {
    throw UsageError(std::string("--sweep: ") + e.what());
  }
  b.sweep_trials = o.sweep_trials > 0 ? static_cast<int>(o.sweep_trials) : p.trials_per_kind;
  if (o.deviations)
    b.paper_values = lab::loadParamFile(lab::presetPath("paper", config_dir));
  if (o.ablation)
    b.ablation = lab::ablationRules(p.trial);
  return b;
}

/// One batch of trials the experiment runs: the main one, a deviation or a sweep value.
struct Planned
{
  lm_nav::tools::BatchShape shape;  ///< its name in a shard's rows.csv
  std::string progress;
  lab::ExperimentParams params;
};

std::vector<Planned> plan(const Batch& b)
{
  std::vector<Planned> out = {{{"main", static_cast<size_t>(b.p.trials_per_kind)}, "trials", b.p}};
  for (const auto& [key, value] : b.paper_values)
  {
    lab::ExperimentParams d = b.p;
    d.followers = {lab::FollowerKind::Route};
    core::setTrialParam(d.trial, key, value);
    out.push_back({{"deviation " + key, static_cast<size_t>(d.trials_per_kind)}, "deviation " + key, d});
  }
  for (const lab::Deviation& rule : b.ablation)
  {
    lab::ExperimentParams a = b.p;
    a.followers = {lab::FollowerKind::Route};
    core::setTrialParam(a.trial, rule.key, rule.paper);
    out.push_back({{"ablation " + rule.key, static_cast<size_t>(a.trials_per_kind)}, "without " + rule.key, a});
  }
  for (const auto& [key, values] : b.sweeps)
  {
    for (const std::string& v : values)
    {
      lab::ExperimentParams sp = lab::withSweepValue(b.p, key, v);
      sp.trials_per_kind = b.sweep_trials;
      out.push_back(
          {{"sweep " + key + "=" + v, static_cast<size_t>(sp.trials_per_kind)}, "sweep " + key + "=" + v, sp});
    }
  }
  return out;
}

/// The index lab::experimentTrial takes for row `r` of the batch `p`.
size_t trialIndexOf(const lab::ExperimentParams& p, const lab::TrialRow& r)
{
  for (size_t k = 0; k < p.kinds.size(); ++k)
  {
    if (p.kinds[k].name() == r.kind.name())
      return k * static_cast<size_t>(p.trials_per_kind) + static_cast<size_t>(r.result.seed - p.first_seed);
  }
  throw std::logic_error("a row of kind '" + r.kind.name() + "', which the batch does not have");
}

/// A trial rerun in full for its picture (the batch keeps figures only), on the trial's own world.
std::string picture(const lab::ExperimentParams& p, const lab::TrialRow& r)
{
  const lab::ExperimentTrial t = lab::experimentTrial(p, trialIndexOf(p, r));
  const lab::TrialResult full = lab::runTrial(*t.world, p.trial, t.seed, {p.followers.front()});
  return lab::encodePng(lab::renderTrial(
      *t.world, full, t.kind.name() + ", " + core::toString(t.topology) + ", seed " + std::to_string(t.seed)));
}

/// The main picture and one example of each outcome, in the style of the paper's figure 5.
void pictures(const lab::ExperimentParams& p, const std::vector<lab::TrialRow>& rows,
              const std::function<void(const std::string&, const std::string&)>& write,
              std::vector<std::pair<std::string, std::string>>& listed)
{
  // The main picture: of the last kind's successful trials, the one whose scout route is closest
  // to 300 steps (a long route, where cutting the path shows).
  const lab::TrialRow* pick = nullptr;
  for (const auto& r : rows)
  {
    const auto* f = r.result.followers.empty() ? nullptr : &r.result.followers.front();
    if (f && f->success && r.kind.name() == p.kinds.back().name() &&
        (!pick || std::abs(r.result.scout_steps - 300) < std::abs(pick->result.scout_steps - 300)))
      pick = &r;
  }
  if (pick)
    write("trial.png", picture(p, *pick));
  using Outcome = std::function<bool(const lab::TrialResult&, const lab::FollowerOutcome&)>;
  const std::vector<std::tuple<std::string, std::string, Outcome>> outcomes = {
      {"repeats the route", "outcome_repeats.png",
       [](const auto& r, const auto& f)
       { return f.success && f.lost_ticks == 0 && f.steps * 10 >= r.scout_steps * 8; }},
      {"cuts the path", "outcome_cuts.png",
       [](const auto& r, const auto& f) { return f.success && r.scout_steps > 250 && f.steps * 2 < r.scout_steps; }},
      {"lost and recovers", "outcome_recovers.png",
       [](const auto&, const auto& f) { return f.success && f.lost_ticks >= 50; }},
      {"fails", "outcome_fails.png", [](const auto&, const auto& f) { return !f.success; }}};
  for (const auto& [what, file, is] : outcomes)
  {
    for (const auto& r : rows)
    {
      if (!r.result.followers.empty() && is(r.result, r.result.followers.front()))
      {
        write(file, picture(p, r));
        listed.emplace_back(what, file);
        break;
      }
    }
  }
}

/// Removes, with the commit, every file in `out` that a run of this tool writes and this one does
/// not (`ours`; a sweep's picture is plot_sweep.py's, from this run's sweep.csv): a sweep's files
/// beside a report without a sweep would be read as this run's.
void removeStale(const std::string& out, const std::vector<std::string>& ours, lab::OutputFiles& files)
{
  std::vector<std::string> names = {
      "trials.csv",          "table3.csv",       "report.txt",           "report.md",         "sweep.csv", "trial.png",
      "outcome_repeats.png", "outcome_cuts.png", "outcome_recovers.png", "outcome_fails.png", "shard.txt", "rows.csv"};
  if (DIR* d = opendir(out.c_str()))
  {
    while (const dirent* e = readdir(d))
    {
      const std::string name = e->d_name;
      if (name.size() > 10 && name.compare(0, 6, "sweep_") == 0 && name.compare(name.size() - 4, 4, ".png") == 0)
        names.push_back(name);
    }
    closedir(d);
  }
  for (const std::string& name : names)
  {
    if (std::find(ours.begin(), ours.end(), name) == ours.end())
      files.removeStale(out + "/" + name);
  }
}

/// The report and, with `out`, every file of the folder, from the rows of every planned batch;
/// returns what goes to standard output.
std::string report(const Batch& b, std::vector<std::vector<lab::TrialRow>> rows, const std::optional<std::string>& out,
                   lab::OutputFiles& files)
{
  const lab::ExperimentParams& p = b.p;
  const std::vector<lab::TrialRow>& main_rows = rows[0];
  std::vector<lab::Deviation> deviations;
  size_t next = 1;
  for (const auto& [key, value] : b.paper_values)
  {
    lab::Deviation dev;
    dev.key = key;
    for (const auto& kv : core::trialParamValues(p.trial))
      dev.ours = kv.first == key ? kv.second : dev.ours;
    dev.paper = value;
    dev.rows = std::move(rows[next++]);
    deviations.push_back(std::move(dev));
  }
  std::vector<lab::Deviation> ablation = b.ablation;
  for (lab::Deviation& rule : ablation)
    rule.rows = std::move(rows[next++]);
  lab::ReportInputs report_in;
  report_in.params = &p;
  report_in.rows = &main_rows;
  report_in.paper = &b.paper;
  report_in.preset = b.preset;
  report_in.deviations = &deviations;
  report_in.ablation = &ablation;
  std::string sweep_csv;
  for (const auto& [key, values] : b.sweeps)
  {
    lab::ReportInputs::Sweep sw;
    sw.key = key;
    sw.png = "sweep_" + key + ".png";
    for (const std::string& v : values)
      sw.points.push_back({v, std::move(rows[next++])});
    const std::string csv = lab::sweepCsv(key, sw.points, p);
    sweep_csv += sweep_csv.empty() ? csv : csv.substr(csv.find('\n') + 1);
    report_in.sweeps.push_back(std::move(sw));
  }

  std::string text = lab::experimentReport(main_rows, b.paper, p);
  if (!deviations.empty())
    text +=
        "\ndeviations from the paper (follower route, all kinds; each parameter at the paper's value, all "
        "else default; change paired by trial):\n" +
        lab::deviationsTable(main_rows, deviations, false);
  if (!ablation.empty())
    text += "\nablation (follower route, all kinds; each rule removed alone; change paired by trial):\n" +
            lab::ablationTable(main_rows, ablation, false);
  std::string printed = text;
  if (!out)
    return printed;
  std::vector<std::string> written;
  auto write = [&](const std::string& name, const std::string& content)
  {
    files.add(*out + "/" + name, content);
    written.push_back(name);
  };
  write("trials.csv", lab::trialsCsv(main_rows));
  write("table3.csv", lab::table3Csv(main_rows, b.paper, p.followers));
  write("report.txt", text);
  if (!sweep_csv.empty())
    write("sweep.csv", sweep_csv);
  pictures(p, main_rows, write, report_in.pictures);
  write("report.md", lab::reportMarkdown(report_in));
  for (const auto& sw : report_in.sweeps)
    written.push_back(sw.png);
  removeStale(*out, written, files);
  printed +=
      lm_nav::cli::format("\nwritten: %s/{report.txt,report.md,table3.csv,trials.csv,trial.png,outcome_*.png%s}\n",
                          lab::trimSlashes(*out).c_str(), sweep_csv.empty() ? "" : ",sweep.csv");
  return printed;
}

/// Progress only on a terminal: a log file would fill with carriage returns.
std::function<void(size_t, size_t)> progress(bool quiet, const std::string& what)
{
  return [quiet, what](size_t done, size_t total)
  {
    if (!quiet && (done % 20 == 0 || done == total))
      std::fprintf(stderr, "\r%s: %zu / %zu", what.c_str(), done, total), std::fflush(stderr);
    if (!quiet && done == total)
      std::fprintf(stderr, "\n");
  };
}

void addBatchOptions(lm_nav::cli::Command& c, BatchOptions& o)
{
  c.integer("trials", "N", o.trials, 1, lab::kMaxTrials,
            "trials per kind; trial i uses seed S + i for its world and its robots")
      .seed("seed", "S", o.seed, "first seed (default 1)")
      .text("topology", "T", o.topology, "mixed (default: bounded and torus alternating by seed), bounded or torus")
      .text("kinds", "K", o.kinds, "'all' (default) or kinds like obstacles=yes,landmarks=regular separated by ';'")
      .text("followers", "LIST", o.followers,
            "followers run on every route (default route): route, none, walk, replay\n"
            "(see lm_trial --help); the report compares them on the same trials")
      .text("preset", "P", o.preset,
            "a parameter preset applied before --params: a name (paper, lm_nav, shipped\n"
            "in config/presets) or a YAML file of key: value lines")
      .text("params", "SPEC", o.params, "trial parameters key=value,... as for lm_trial")
      .text("world-params", "SPEC", o.world_params, "generator parameters key=value,... as for lm_world generate")
      .text("world", "FILE", o.world,
            "every trial on this world file instead (seeds vary the robots only);\n"
            "compared with the paper's row of the kind the world is (obstacles or not;\n"
            "landmarks as --kinds gives, default regular)")
      .text("paper", "FILE", o.paper, "the paper's Table 3 (default: the copy shipped in config/reference)")
      .flag("deviations", o.deviations,
            "also runs the batch (follower route) once per deviation from the paper, that\n"
            "parameter at the paper's value (config/presets/paper.yaml), and reports each\n"
            "one's effect on the same seeds")
      .flag("ablation", o.ablation,
            "also runs the batch (follower route) once per follower rule beyond the paper\n"
            "in use, that rule removed, and reports each one's effect on the same seeds")
      .text("sweep", "KEY=V1,V2,...[;KEY=...]", o.sweep,
            "repeats the batch per value of a parameter (trial or generator parameter, or\n"
            "target_distance=LO-HI): success and step change per value and follower;\n"
            "several sweeps separated by ';'")
      .integer("sweep-trials", "N", o.sweep_trials, 1, lab::kMaxTrials,
               "trials per kind for each sweep value (default: --trials)")
      .needs("sweep-trials", "sweep")
      .excludes("world", "world-params")
      .excludes("world", "topology");
}

/// Reads and checks the shards of `dirs`, and prepares the merged run's report and files.
std::string merge(const std::vector<std::string>& dirs, const std::optional<std::string>& out, lab::OutputFiles& files)
{
  std::vector<lm_nav::tools::ShardManifest> shards;
  for (const std::string& dir : dirs)
    shards.push_back(lm_nav::tools::readManifest(dir));
  lm_nav::tools::checkShards(shards);
  const BatchOptions o = fromFields(shards.front());
  const Batch b = configure(o);
  lm_nav::tools::checkDigests(shards.front(), digests(o));
  const std::vector<Planned> planned = plan(b);
  std::vector<lm_nav::tools::BatchShape> shapes;
  for (const Planned& pl : planned)
    shapes.push_back(pl.shape);
  if (out)
    files.makeFolder(*out);
  return report(b, lm_nav::tools::mergeRows(shards, shapes, b.p.kinds, b.p.first_seed), out, files);
}
/// A shard's folder: its manifest and the rows of every planned batch; returns the note printed.
std::string shardOutput(const Batch& b, const std::vector<Planned>& planned,
                        const std::vector<std::vector<lab::TrialRow>>& rows, const std::string& manifest_text,
                        const std::string& out, lab::OutputFiles& files)
{
  std::string text = lm_nav::tools::rowsHeader();
  size_t trials = 0;
  for (size_t i = 0; i < planned.size(); ++i)
  {
    text += lm_nav::tools::rowsText(planned[i].shape.name, rows[i], b.p.kinds);
    trials += rows[i].size();
  }
  files.add(out + "/shard.txt", manifest_text);
  files.add(out + "/rows.csv", text);
  removeStale(out, {"shard.txt", "rows.csv"}, files);
  return lm_nav::cli::format("shard %d/%d: %zu trials; written: %s/{shard.txt,rows.csv}\n", b.p.shard_index,
                             b.p.shard_count, trials, lab::trimSlashes(out).c_str());
}

/// Every planned batch in turn, on the run's jobs and shard.
std::vector<std::vector<lab::TrialRow>> runPlanned(const Batch& b, std::vector<Planned>& planned, bool quiet)
{
  std::vector<std::vector<lab::TrialRow>> rows;
  for (Planned& pl : planned)
  {
    pl.params.jobs = b.p.jobs;
    pl.params.shard_index = b.p.shard_index;
    pl.params.shard_count = b.p.shard_count;
    rows.push_back(lab::runExperiment(pl.params, progress(quiet, pl.progress)));
  }
  return rows;
}

/// A shard's shard.txt: its place and the batch's options, with the digests merge checks.
std::string shardManifest(const Batch& b, const BatchOptions& o)
{
  lm_nav::tools::ShardManifest manifest{"", b.p.shard_index, b.p.shard_count, fields(o)};
  for (auto& kv : digests(o))
    manifest.fields.push_back(std::move(kv));
  return lm_nav::tools::manifestText(manifest);
}
}  // namespace

int main(int argc, char** argv)
{
  try
  {
    lm_nav::cli::CommandLine cl("lm_experiment", kDescription, kFooter);
    BatchOptions o;
    long jobs = std::min<long>(std::max(1u, std::thread::hardware_concurrency()), lab::kMaxJobs);
    std::optional<std::string> out, shard_text, merge_out;
    bool quiet_flag = false;
    std::vector<std::string> merge_dirs;
    addBatchOptions(cl.root(), o);
    cl.root()
        .integer("jobs", "J", jobs, 1, lab::kMaxJobs,
                 "worker threads (default: the number of cores); results do not depend on it")
        .text("shard", "K/N", shard_text, "runs part K of N of every batch only, for merge (needs --out)")
        .text("out", "DIR", out,
              "writes DIR/trials.csv, table3.csv, report.txt, report.md, trial.png, the\n"
              "example pictures outcome_*.png and, with --sweep, sweep.csv (with --shard:\n"
              "DIR/shard.txt and DIR/rows.csv)")
        .flag("quiet", quiet_flag, "no progress line");
    lm_nav::cli::Command merge_cmd =
        cl.root().subcommand("merge", "merges the shards in the folders DIR... into one run's report and files");
    merge_cmd.positional("DIR", merge_dirs, "a shard's --out folder")
        .text("out", "DIR", merge_out, "writes the files one run's --out writes");
    if (!cl.parse(argc, argv))
      return 0;

    lab::OutputFiles files;
    if (merge_cmd.chosen())
    {
      // The batch's options come from the shards: one given here would be silently ignored.
      if (fields(o) != fields(BatchOptions()) || out || shard_text)
        throw UsageError("merge takes the batch's options from the shards, and its --out after 'merge'");
      files.commit(merge(merge_dirs, merge_out, files));
      return 0;
    }
    lm_nav::cli::checkSeedRange("--seed", o.seed, "--trials",
                                static_cast<uint64_t>(std::max(o.trials, o.sweep_trials)));
    Batch b = configure(o);
    b.p.jobs = static_cast<int>(jobs);
    if (shard_text)
    {
      std::tie(b.p.shard_index, b.p.shard_count) = lm_nav::tools::parseShard("--shard", *shard_text);
      if (!out)
        throw UsageError("--shard needs --out DIR (the shard's part goes there)");
    }
    std::vector<Planned> planned = plan(b);
    const std::string manifest_text = shard_text ? shardManifest(b, o) : "";
    // Every output is prepared first and committed together once every check has passed; the
    // folder is checked before the batch and made with the commit, so an interrupted run leaves
    // nothing behind.
    if (out)
      files.makeFolder(*out);
    const bool quiet = quiet_flag || !isatty(fileno(stderr));
    std::vector<std::vector<lab::TrialRow>> rows = runPlanned(b, planned, quiet);
    if (!shard_text)
    {
      files.commit(report(b, std::move(rows), out, files));
      return 0;
    }
    files.commit(shardOutput(b, planned, rows, manifest_text, *out, files));
    return 0;
  }
  catch (const UsageError& e)
  {
    std::cerr << "lm_experiment: " << e.what() << "\n(see lm_experiment --help)\n";
    return 2;
  }
  catch (const std::exception& e)
  {
    std::cerr << "lm_experiment: " << e.what() << "\n";
    return 2;
  }
}
