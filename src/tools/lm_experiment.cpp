// lm_experiment: the paper's whole table of experiments in batch, with the table, a picture of one
// trial and the per-trial CSV written to an output folder.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <optional>
#include <thread>
#include <tuple>

#include "cli.h"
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
const char* kDescription = R"(Runs N seeded trials (default 50) on each kind of generated world (obstacles yes/no x
landmarks regular/irregular) and prints Table 3 beside the paper's figures.)";

const char* kFooter =
    R"(Limits: --trials and --sweep-trials 1..100000, --jobs 1..256, seeds below 2^64; generated worlds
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
    lm_nav::cli::CommandLine cl("lm_experiment", kDescription, kFooter);
    lm_nav::core::ExperimentParams p;
    long trials = 50, sweep_trials = 0;
    long jobs = std::min<long>(std::max(1u, std::thread::hardware_concurrency()), lm_nav::core::kMaxJobs);
    std::optional<std::string> topology, kinds_text, followers_text, preset_opt, params_spec, world_params, sweep_spec,
        world_file, paper_opt, out;
    bool quiet_flag = false, deviations_flag = false;
    cl.root()
        .integer("trials", "N", trials, 1, lm_nav::core::kMaxTrials,
                 "trials per kind; trial i uses seed S + i for its world and its robots")
        .seed("seed", "S", p.first_seed, "first seed (default 1)")
        .integer("jobs", "J", jobs, 1, lm_nav::core::kMaxJobs,
                 "worker threads (default: the number of cores); results do not depend on it")
        .text("topology", "T", topology, "mixed (default: bounded and torus alternating by seed), bounded or torus")
        .text("kinds", "K", kinds_text,
              "'all' (default) or kinds like obstacles=yes,landmarks=regular separated by ';'")
        .text("followers", "LIST", followers_text,
              "followers run on every route (default route): route, none, walk, replay\n"
              "(see lm_trial --help); the report compares them on the same trials")
        .text("preset", "P", preset_opt,
              "a parameter preset applied before --params: a name (paper, lm_nav, shipped\n"
              "in config/presets) or a YAML file of key: value lines")
        .text("params", "SPEC", params_spec, "trial parameters key=value,... as for lm_trial")
        .text("world-params", "SPEC", world_params, "generator parameters key=value,... as for lm_world generate")
        .text("world", "FILE", world_file,
              "every trial on this world file instead (seeds vary the robots only);\n"
              "compared with the paper's row of the kind the world is (obstacles or not;\n"
              "landmarks as --kinds gives, default regular)")
        .text("paper", "FILE", paper_opt, "the paper's Table 3 (default: the copy shipped in config/reference)")
        .flag("deviations", deviations_flag,
              "also runs the batch (follower route) once per deviation from the paper, that\n"
              "parameter at the paper's value (config/presets/paper.yaml), and reports each\n"
              "one's effect on the same seeds")
        .text("sweep", "KEY=V1,V2,...[;KEY=...]", sweep_spec,
              "repeats the batch per value of a parameter (trial or generator parameter, or\n"
              "target_distance=LO-HI): success and step change per value and follower;\n"
              "several sweeps separated by ';'")
        .integer("sweep-trials", "N", sweep_trials, 1, lm_nav::core::kMaxTrials,
                 "trials per kind for each sweep value (default: --trials)")
        .text("out", "DIR", out,
              "writes DIR/trials.csv, table3.csv, report.txt, report.md, trial.png, the\n"
              "example pictures outcome_*.png and, with --sweep, sweep.csv")
        .flag("quiet", quiet_flag, "no progress line");
    if (!cl.parse(argc, argv))
      return 0;
    p.trials_per_kind = static_cast<int>(trials);
    p.jobs = static_cast<int>(jobs);
    const std::string topo = topology.value_or("mixed");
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
      p.followers = lm_nav::core::parseFollowerKinds(followers_text.value_or("route"));
    }
    catch (const std::invalid_argument& e)
    {
      throw UsageError(std::string("--followers: ") + e.what());
    }
    const std::string config_dir = lm_nav::tools::configDir();
    const std::string preset = preset_opt.value_or("");
    if (!preset.empty())
      lm_nav::core::applyParamFile(p.trial, lm_nav::core::presetPath(preset, config_dir));
    try
    {
      lm_nav::core::applyTrialSpec(p.trial, params_spec.value_or(""));
    }
    catch (const std::invalid_argument& e)
    {
      throw UsageError(std::string("--params: ") + e.what());
    }
    try
    {
      lm_nav::core::applyGeneratorSpec(p.world, world_params.value_or(""));
      const std::string kinds = kinds_text.value_or("all");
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
    if (const auto& file = world_file)
    {
      auto world = std::make_shared<lm_nav::core::World>(lm_nav::core::loadWorld(*file));
      lm_nav::core::WorldKind kind = p.kinds.size() == 1 ? p.kinds[0] : lm_nav::core::WorldKind();
      kind.obstacles = world->obstacleCellCount() > 0;
      const size_t slash = file->find_last_of('/');
      kind.label = "world " + (slash == std::string::npos ? *file : file->substr(slash + 1));
      p.kinds = {kind};
      p.fixed_world = world;
    }
    const std::string paper_file = paper_opt.value_or(config_dir + "/reference/paper_table3.csv");
    const std::vector<lm_nav::core::PaperRow> paper = lm_nav::core::loadPaperTable(paper_file);
    // Progress only on a terminal: a log file would fill with carriage returns.
    const bool quiet = quiet_flag || !isatty(fileno(stderr));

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
      const std::string spec = sweep_spec.value_or("");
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
    std::vector<std::pair<std::string, std::string>> paper_values;
    if (deviations_flag)
      paper_values = lm_nav::core::loadParamFile(lm_nav::core::presetPath("paper", config_dir));

    // Every output is prepared first and committed together once every check has passed; the
    // folder is made (and checked) before the batch, and removed again if nothing goes in it.
    lm_nav::core::OutputFiles files;
    if (out)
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
    lm_nav::core::ReportInputs report_in;
    report_in.params = &p;
    report_in.rows = &rows;
    report_in.paper = &paper;
    report_in.preset = preset;
    report_in.deviations = &deviations;
    std::string sweep_csv;
    for (const auto& [key, values] : sweeps)
    {
      lm_nav::core::ReportInputs::Sweep sw;
      sw.key = key;
      sw.png = "sweep_" + key + ".png";
      for (const std::string& v : values)
      {
        lm_nav::core::ExperimentParams sp = lm_nav::core::withSweepValue(p, key, v);
        sp.trials_per_kind = sweep_trials > 0 ? static_cast<int>(sweep_trials) : p.trials_per_kind;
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
    std::string printed = report;
    if (out)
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
