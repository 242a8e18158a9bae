// lm_experiment: the paper's whole table of experiments in batch, with the table, a picture of one
// trial and the per-trial CSV written to an output folder.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <thread>
#include <tuple>

#include "cli_args.h"
#include "config_dir.h"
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
const char* kUsage = R"(usage: lm_experiment [--trials N] [--seed S] [--jobs J] [--topology mixed|bounded|torus]
                     [--kinds all|KIND;KIND...] [--followers LIST] [--params SPEC] [--world-params SPEC]
                     [--preset NAME|FILE] [--deviations] [--ablation] [--sweep KEY=V1,V2,...[;KEY=...]]
                     [--sweep-trials N] [--world FILE] [--paper FILE] [--out DIR] [--quiet]

Runs N seeded trials (default 50) on each kind of generated world (obstacles yes/no x
landmarks regular/irregular) and prints Table 3 beside the paper's figures.

  --trials N          trials per kind; trial i uses seed S + i for its world and its robots
  --seed S            first seed (default 1)
  --jobs J            worker threads (default: the number of cores); results do not depend on it
  --topology T        mixed (default: bounded and torus alternating by seed), bounded or torus
  --kinds K           'all' (default) or kinds like obstacles=yes,landmarks=regular separated by ';'
  --followers LIST    followers run on every route (default route): route, none, walk, replay
                      (see lm_trial --help); the report compares them on the same trials
  --preset P          a parameter preset applied before --params: a name (paper, lm_nav, shipped
                      in config/presets) or a YAML file of key: value lines
  --params SPEC       trial parameters key=value,... as for lm_trial
  --world-params SPEC generator parameters key=value,... as for lm_world generate
  --world FILE        every trial on this world file instead (seeds vary the robots only);
                      compared with the paper's row of the kind the world is (obstacles or not;
                      landmarks as --kinds gives, default regular)
  --paper FILE        the paper's Table 3 (default: the copy shipped in config/reference)
  --deviations        also runs the batch (follower route) once per deviation from the paper, that
                      parameter at the paper's value (config/presets/paper.yaml), and reports each
                      one's effect on the same seeds
  --ablation          also runs the batch (follower route) once per follower rule beyond the paper
                      in use, that rule removed, and reports each one's effect on the same seeds
  --sweep S           repeats the batch per value of a parameter (trial or generator parameter, or
                      target_distance=LO-HI): success and step change per value and follower;
                      several sweeps separated by ';'
  --sweep-trials N    trials per kind for each sweep value (default: --trials)
  --out DIR           writes DIR/trials.csv, table3.csv, report.txt, report.md, trial.png, the
                      example pictures outcome_*.png and, with --sweep, sweep.csv
  --quiet             no progress line
Limits: --trials and --sweep-trials 1..100000, --jobs 1..256, seeds below 2^64; generated worlds
as lm_world's. The report and every file of --out are written only when the whole batch has run,
all together (nothing is left behind when one of them fails).
Exit status: 0 done, 2 bad arguments or input, or an output that cannot be written.
)";

lm_nav::core::WorldKind parseKind(const std::string& text)
{
  lm_nav::core::GeneratorParams gp;
  lm_nav::core::applyGeneratorSpec(gp, text);
  return lm_nav::core::WorldKind{gp.obstacles, gp.layout, {}};
}
}  // namespace

int main(int argc, char** argv)
{
  using lm_nav::cli::UsageError;
  try
  {
    const lm_nav::cli::Args args(argc, argv, 1,
                                 {"trials", "seed", "jobs", "topology", "kinds", "followers", "preset", "params",
                                  "world-params", "sweep", "sweep-trials", "paper", "out", "world"},
                                 {"help", "quiet", "deviations", "ablation"});
    if (args.flag("help"))
    {
      std::cout << kUsage;
      return 0;
    }
    if (!args.positional().empty())
      throw UsageError("unexpected argument '" + args.positional()[0] + "'");
    lm_nav::core::ExperimentParams p;
    p.trials_per_kind = static_cast<int>(args.getInt("trials", 50, 1, lm_nav::core::kMaxTrials));
    p.first_seed = args.getSeed("seed", 1);
    const long cores = std::min<long>(std::max(1u, std::thread::hardware_concurrency()), lm_nav::core::kMaxJobs);
    p.jobs = static_cast<int>(args.getInt("jobs", cores, 1, lm_nav::core::kMaxJobs));
    const std::string topo = args.get("topology", "mixed");
    if (topo == "mixed")
      p.topology = lm_nav::core::TopologyMix::Mixed;
    else if (topo == "bounded")
      p.topology = lm_nav::core::TopologyMix::Bounded;
    else if (topo == "torus")
      p.topology = lm_nav::core::TopologyMix::Torus;
    else
      throw UsageError("--topology '" + topo + "': expected mixed, bounded or torus");
    try
    {
      p.followers = lm_nav::core::parseFollowerKinds(args.get("followers", "route"));
    }
    catch (const std::invalid_argument& e)
    {
      throw UsageError(std::string("--followers: ") + e.what());
    }
    const std::string config_dir = lm_nav::tools::configDir();
    const std::string preset = args.get("preset", "");
    if (!preset.empty())
      lm_nav::core::applyParamFile(p.trial, lm_nav::core::presetPath(preset, config_dir));
    try
    {
      lm_nav::core::applyTrialSpec(p.trial, args.get("params", ""));
    }
    catch (const std::invalid_argument& e)
    {
      throw UsageError(std::string("--params: ") + e.what());
    }
    try
    {
      lm_nav::core::applyGeneratorSpec(p.world, args.get("world-params", ""));
      const std::string kinds = args.get("kinds", "all");
      if (kinds != "all")
      {
        p.kinds.clear();
        size_t start = 0;
        while (start <= kinds.size())
        {
          size_t end = kinds.find(';', start);
          if (end == std::string::npos)
            end = kinds.size();
          if (end > start)
            p.kinds.push_back(parseKind(kinds.substr(start, end - start)));
          start = end + 1;
        }
      }
    }
    catch (const std::invalid_argument& e)
    {
      throw UsageError(std::string("--world-params/--kinds: ") + e.what());
    }
    if (auto file = args.get("world"))
    {
      auto world = std::make_shared<lm_nav::core::World>(lm_nav::core::loadWorld(*file));
      lm_nav::core::WorldKind kind = p.kinds.size() == 1 ? p.kinds[0] : lm_nav::core::WorldKind();
      kind.obstacles = world->obstacleCellCount() > 0;
      const size_t slash = file->find_last_of('/');
      kind.label = "world " + (slash == std::string::npos ? *file : file->substr(slash + 1));
      p.kinds = {kind};
      p.fixed_world = world;
    }
    const std::string paper_file = args.get("paper", lm_nav::tools::configDir() + "/reference/paper_table3.csv");
    const std::vector<lm_nav::core::PaperRow> paper = lm_nav::core::loadPaperTable(paper_file);
    // Progress only on a terminal: a log file would fill with carriage returns.
    const bool quiet = args.flag("quiet") || !isatty(fileno(stderr));

    auto progress = [quiet](const std::string& what)
    {
      return [quiet, what](size_t done, size_t total)
      {
        if (!quiet && (done % 20 == 0 || done == total))
          std::fprintf(stderr, "\r%s: %zu / %zu", what.c_str(), done, total), std::fflush(stderr);
        if (!quiet && done == total)
          std::fprintf(stderr, "\n");
      };
    };
    // Every check on the arguments comes before the first batch.
    std::vector<std::pair<std::string, std::vector<std::string>>> sweeps;
    {
      const std::string spec = args.get("sweep", "");
      size_t start = 0;
      while (!spec.empty() && start <= spec.size())
      {
        size_t end = spec.find(';', start);
        if (end == std::string::npos)
          end = spec.size();
        try
        {
          sweeps.push_back(lm_nav::core::parseSweep(spec.substr(start, end - start)));
          for (const std::string& v : sweeps.back().second)
            lm_nav::core::withSweepValue(p, sweeps.back().first, v);
        }
        catch (const std::invalid_argument& e)
        {
          throw UsageError(std::string("--sweep: ") + e.what());
        }
        start = end + 1;
      }
    }
    const int sweep_trials =
        static_cast<int>(args.getInt("sweep-trials", p.trials_per_kind, 1, lm_nav::core::kMaxTrials));
    std::vector<std::pair<std::string, std::string>> paper_values;
    if (args.flag("deviations"))
      paper_values = lm_nav::core::loadParamFile(lm_nav::core::presetPath("paper", config_dir));

    // Every output is prepared first and committed together once every check has passed; the
    // folder is made (and checked) before the batch, and removed again if nothing goes in it.
    lm_nav::core::OutputFiles files;
    if (auto out = args.get("out"))
      files.makeFolder(*out);

    const std::vector<lm_nav::core::TrialRow> rows = lm_nav::core::runExperiment(p, progress("trials"));
    std::vector<lm_nav::core::Deviation> deviations;
    for (const auto& [key, value] : paper_values)
    {
      lm_nav::core::ExperimentParams d = p;
      d.followers = {lm_nav::core::FollowerKind::Route};
      lm_nav::core::Deviation dev;
      dev.key = key;
      for (const auto& kv : lm_nav::core::trialParamValues(p.trial))
        dev.ours = kv.first == key ? kv.second : dev.ours;
      lm_nav::core::setTrialParam(d.trial, key, value);
      dev.paper = value;
      dev.rows = lm_nav::core::runExperiment(d, progress("deviation " + key));
      deviations.push_back(std::move(dev));
    }
    const auto ablation =
        args.flag("ablation") ? lm_nav::core::runAblation(p, progress) : std::vector<lm_nav::core::Deviation>();
    lm_nav::core::ReportInputs report_in;
    report_in.params = &p;
    report_in.rows = &rows;
    report_in.paper = &paper;
    report_in.preset = preset;
    report_in.deviations = &deviations;
    report_in.ablation = &ablation;
    std::string sweep_csv;
    for (const auto& [key, values] : sweeps)
    {
      lm_nav::core::ReportInputs::Sweep sw;
      sw.key = key;
      sw.png = "sweep_" + key + ".png";
      for (const std::string& v : values)
      {
        lm_nav::core::ExperimentParams sp = lm_nav::core::withSweepValue(p, key, v);
        sp.trials_per_kind = sweep_trials;
        sw.points.push_back({v, lm_nav::core::runExperiment(sp, progress("sweep " + key + "=" + v))});
      }
      const std::string csv = lm_nav::core::sweepCsv(key, sw.points, p);
      sweep_csv += sweep_csv.empty() ? csv : csv.substr(csv.find('\n') + 1);
      report_in.sweeps.push_back(std::move(sw));
    }

    std::string report = lm_nav::core::experimentReport(rows, paper, p);
    if (!deviations.empty())
      report +=
          "\ndeviations from the paper (follower route, all kinds; each parameter at the paper's value, all "
          "else default; change paired by trial):\n" +
          lm_nav::core::deviationsTable(rows, deviations, false);
    if (!ablation.empty())
      report += "\nablation (follower route, all kinds; each rule removed alone; change paired by trial):\n" +
                lm_nav::core::ablationTable(rows, ablation, false);
    std::string printed = report;
    if (auto out = args.get("out"))
    {
      auto write = [&](const std::string& name, const std::string& text) { files.add(*out + "/" + name, text); };
      std::string csv = lm_nav::core::trialCsvHeader() + ",topology\n";
      for (const auto& r : rows)
        csv += lm_nav::core::trialCsvRows(r.result, "\"" + r.kind.name() + "\"",
                                          std::string(",") + lm_nav::core::toString(r.topology));
      write("trials.csv", csv);
      write("table3.csv", lm_nav::core::table3Csv(rows, paper, p.followers));
      write("report.txt", report);
      if (!sweep_csv.empty())
        write("sweep.csv", sweep_csv);
      // A trial rerun in full for its picture (the batch keeps figures only).
      auto picture = [&](const lm_nav::core::TrialRow& r, const std::string& file)
      {
        lm_nav::core::GeneratorParams gp = p.world;
        gp.obstacles = r.kind.obstacles;
        gp.layout = r.kind.layout;
        gp.topology = r.topology;
        gp.view_range = p.trial.sim.sensors.view_range;
        lm_nav::core::Rng rng(r.result.seed);
        const lm_nav::core::World world = p.fixed_world ? *p.fixed_world : lm_nav::core::generateWorld(gp, rng);
        const lm_nav::core::TrialResult full =
            lm_nav::core::runTrial(world, p.trial, r.result.seed, {p.followers.front()});
        write(file, lm_nav::core::encodePng(lm_nav::core::renderTrial(world, full,
                                                                      r.kind.name() + ", " +
                                                                          lm_nav::core::toString(r.topology) +
                                                                          ", seed " + std::to_string(r.result.seed))));
      };
      // The main picture: of the last kind's successful trials, the one whose scout route is closest
      // to 300 steps (a long route, where cutting the path shows).
      const lm_nav::core::TrialRow* pick = nullptr;
      for (const auto& r : rows)
      {
        const auto* f = r.result.followers.empty() ? nullptr : &r.result.followers.front();
        if (f && f->success && r.kind.name() == p.kinds.back().name() &&
            (!pick || std::abs(r.result.scout_steps - 300) < std::abs(pick->result.scout_steps - 300)))
          pick = &r;
      }
      if (pick)
        picture(*pick, "trial.png");
      // One example of each outcome, in the style of the paper's figure 5.
      using Outcome = std::function<bool(const lm_nav::core::TrialResult&, const lm_nav::core::FollowerOutcome&)>;
      const std::vector<std::tuple<std::string, std::string, Outcome>> outcomes = {
          {"repeats the route", "outcome_repeats.png",
           [](const auto& r, const auto& f)
           { return f.success && f.lost_ticks == 0 && f.steps * 10 >= r.scout_steps * 8; }},
          {"cuts the path", "outcome_cuts.png",
           [](const auto& r, const auto& f)
           { return f.success && r.scout_steps > 250 && f.steps * 2 < r.scout_steps; }},
          {"lost and recovers", "outcome_recovers.png",
           [](const auto&, const auto& f) { return f.success && f.lost_ticks >= 50; }},
          {"fails", "outcome_fails.png", [](const auto&, const auto& f) { return !f.success; }}};
      for (const auto& [what, file, is] : outcomes)
      {
        for (const auto& r : rows)
        {
          if (!r.result.followers.empty() && is(r.result, r.result.followers.front()))
          {
            picture(r, file);
            report_in.pictures.emplace_back(what, file);
            break;
          }
        }
      }
      write("report.md", lm_nav::core::reportMarkdown(report_in));
      printed +=
          lm_nav::cli::format("\nwritten: %s/{report.txt,report.md,table3.csv,trials.csv,trial.png,outcome_*.png%s}\n",
                              out->c_str(), sweep_csv.empty() ? "" : ",sweep.csv");
    }
    files.commit(printed);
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
