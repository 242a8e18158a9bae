// lm_experiment: the paper's whole table of experiments in batch, with the table, a picture of one
// trial and the per-trial CSV written to an output folder.
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <thread>

#include "cli_args.h"
#include "lm_nav/lab/experiment.h"
#include "lm_nav/lab/render.h"
#include "lm_nav/lab/trial_render.h"
#include "lm_nav/lab/world_io.h"

namespace
{
const char* kUsage = R"(usage: lm_experiment [--trials N] [--seed S] [--jobs J] [--topology mixed|bounded|torus]
                     [--kinds all|KIND;KIND...] [--params SPEC] [--world-params SPEC]
                     [--world FILE] [--paper FILE] [--out DIR] [--quiet]

Runs N seeded trials (default 50) on each kind of generated world (obstacles yes/no x
landmarks regular/irregular) and prints Table 3 beside the paper's figures.

  --trials N          trials per kind; trial i uses seed S + i for its world and its robots
  --seed S            first seed (default 1)
  --jobs J            worker threads (default: the number of cores); results do not depend on it
  --topology T        mixed (default: bounded and torus alternating by seed), bounded or torus
  --kinds K           'all' (default) or kinds like obstacles=yes,landmarks=regular separated by ';'
  --params SPEC       trial parameters key=value,... as for lm_trial
  --world-params SPEC generator parameters key=value,... as for lm_world generate
  --world FILE        every trial on this world file instead (seeds vary the robots only);
                      compared with the paper's row of the kind the world is (obstacles or not;
                      landmarks as --kinds gives, default regular)
  --paper FILE        the paper's Table 3 (default: the copy shipped in config/reference)
  --out DIR           writes DIR/trials.csv, DIR/table3.csv, DIR/report.txt, DIR/trial.png
  --quiet             no progress line
Exit status: 0 done, 2 bad arguments.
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
    const lm_nav::cli::Args args(
        argc, argv, 1,
        {"trials", "seed", "jobs", "topology", "kinds", "params", "world-params", "paper", "out", "world"},
        {"help", "quiet"});
    if (args.flag("help"))
    {
      std::cout << kUsage;
      return 0;
    }
    if (!args.positional().empty())
      throw UsageError("unexpected argument '" + args.positional()[0] + "'");
    lm_nav::core::ExperimentParams p;
    p.trials_per_kind = static_cast<int>(args.getInt("trials", 50));
    if (p.trials_per_kind < 1)
      throw UsageError("--trials " + std::to_string(p.trials_per_kind) + ": must be >= 1");
    p.first_seed = args.getSeed("seed", 1);
    p.jobs = static_cast<int>(args.getInt("jobs", std::max(1u, std::thread::hardware_concurrency())));
    if (p.jobs < 1)
      throw UsageError("--jobs " + std::to_string(p.jobs) + ": must be >= 1");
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
    const std::string paper_file = args.get("paper", std::string(LM_NAV_CONFIG_DIR) + "/reference/paper_table3.csv");
    const std::vector<lm_nav::core::PaperRow> paper = lm_nav::core::loadPaperTable(paper_file);
    // Progress only on a terminal: a log file would fill with carriage returns.
    const bool quiet = args.flag("quiet") || !isatty(fileno(stderr));

    const std::vector<lm_nav::core::TrialRow> rows =
        lm_nav::core::runExperiment(p,
                                    [quiet](size_t done, size_t total)
                                    {
                                      if (!quiet && (done % 20 == 0 || done == total))
                                        std::fprintf(stderr, "\rtrials: %zu / %zu", done, total), std::fflush(stderr);
                                    });
    if (!quiet)
      std::fprintf(stderr, "\n");
    const std::string report = lm_nav::core::experimentReport(rows, paper, p);
    std::cout << report;

    if (auto out = args.get("out"))
    {
      mkdir(out->c_str(), 0755);
      auto write = [&](const std::string& name, const std::string& text)
      {
        const std::string path = *out + "/" + name;
        std::ofstream f(path);
        f << text;
        if (!f)
          throw std::runtime_error(path + ": cannot write the file");
      };
      std::string csv = lm_nav::core::trialCsvHeader() + ",topology\n";
      for (const auto& r : rows)
        csv += lm_nav::core::trialCsvRow(r.result, "\"" + r.kind.name() + "\"") + "," +
               lm_nav::core::toString(r.topology) + "\n";
      write("trials.csv", csv);
      write("table3.csv", lm_nav::core::table3Csv(rows, paper));
      write("report.txt", report);
      // The picture: of the last kind's successful trials, the one whose scout route is closest to
      // 300 steps (a long route, where cutting the path shows), rerun in full.
      const lm_nav::core::TrialRow* pick = nullptr;
      for (const auto& r : rows)
      {
        if (r.result.success && r.kind.name() == p.kinds.back().name() &&
            (!pick || std::abs(r.result.scout_steps - 300) < std::abs(pick->result.scout_steps - 300)))
          pick = &r;
      }
      if (pick)
      {
        const lm_nav::core::TrialRow& r = *pick;
        lm_nav::core::GeneratorParams gp = p.world;
        gp.obstacles = r.kind.obstacles;
        gp.layout = r.kind.layout;
        gp.topology = r.topology;
        gp.view_range = p.trial.sim.sensors.view_range;
        lm_nav::core::Rng rng(r.result.seed);
        const lm_nav::core::World world = p.fixed_world ? *p.fixed_world : lm_nav::core::generateWorld(gp, rng);
        const lm_nav::core::TrialResult full = lm_nav::core::runTrial(world, p.trial, r.result.seed);
        lm_nav::core::writePng(*out + "/trial.png",
                               lm_nav::core::renderTrial(world, full,
                                                         r.kind.name() + ", " + lm_nav::core::toString(r.topology) +
                                                             ", seed " + std::to_string(r.result.seed)));
      }
      std::printf("\nwritten: %s/{report.txt,table3.csv,trials.csv,trial.png}\n", out->c_str());
    }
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
