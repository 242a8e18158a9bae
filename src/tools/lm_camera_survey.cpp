// lm_camera_survey: the camera beside the truth. The paper's batch (route follower) runs with
// sensing=truth and sensing=camera on the same seeds, at the default camera and at each value of
// the sweeps, and the report says how the detections matched the truth and what the camera did
// to the route's success, steps and packed length.
#include <iostream>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "cli.h"
#include "config_dir.h"
#include "lm_nav/lab/experiment.h"
#include "lm_nav/lab/limits.h"
#include "lm_nav/lab/output_files.h"
#include "lm_nav/lab/perception.h"
#include "lm_nav/lab/presets.h"
#include "lm_nav/lab/studies.h"

namespace
{
const char* kDescription =
    R"(Runs N seeded trials (default 100) on each kind of generated world (bounded and torus alternating,
as lm_experiment), the route follower only, twice on the same seeds: with sensing=truth (the
simulator's geometry) and with sensing=camera (each robot renders its view and detects its
landmarks in the image). It does so at the default camera and at each value of the sweeps, and
prints for each setting: detection recall by distance band (landmarks clear in the image, and
partly hidden), precision, colour confusions, the share of detections in another Table 1 band than
the truth's, the distance error (median, 95th percentile), how often the target and the nest were
found, and the route's success (paired by seed), steps and packed length beside the truth's.)";

const char* kFooter = R"(Limits: --trials 1..100000, --jobs 1..256, seeds below 2^64, at most 16 sweep values.
Outputs (--out DIR: perception.md, perception.csv) are written only when every batch has run, all
together. Exit status: 0 done, 2 bad arguments or input, or an output that cannot be written.
)";
constexpr size_t kMaxSettings = 16;
}  // namespace

int main(int argc, char** argv)
{
  long trials = 100, jobs = std::min<long>(std::max(1u, std::thread::hardware_concurrency()), lm_nav::lab::kMaxJobs);
  uint64_t seed = 1;
  std::optional<std::string> preset, params, sweep, out;
  bool quiet = false;
  lm_nav::lab::ExperimentParams base;
  std::vector<std::pair<std::string, lm_nav::lab::ExperimentParams>> settings;
  try
  {
    lm_nav::cli::CommandLine cl("lm_camera_survey", kDescription, kFooter);
    cl.root()
        .integer("trials", "N", trials, 1, lm_nav::lab::kMaxTrials, "trials per kind (default 100)")
        .seed("seed", "S", seed, "the first seed (default 1)")
        .text("preset", "P", preset, "a parameter preset applied before --params (paper, lm_nav, or a YAML file)")
        .text("params", "SPEC", params, "trial parameters key=value,... as for lm_trial (image_* among them)")
        .text("sweep", "KEY=V1,V2,...[;KEY=...]", sweep,
              "camera settings compared besides the default (default image_noise=4,8,16;image_width=180,720)")
        .integer("jobs", "J", jobs, 1, lm_nav::lab::kMaxJobs, "worker threads (results do not depend on it)")
        .text("out", "DIR", out, "writes DIR/perception.md and DIR/perception.csv")
        .flag("quiet", quiet, "no progress line");
    if (!cl.parse(argc, argv))
      return 0;
    lm_nav::cli::checkSeedRange("--seed", seed, "--trials", static_cast<uint64_t>(trials));
    base.trials_per_kind = static_cast<int>(trials);
    base.first_seed = seed;
    base.jobs = static_cast<int>(jobs);
    if (preset && !preset->empty())
      lm_nav::lab::applyParamFile(base.trial, lm_nav::lab::presetPath(*preset, lm_nav::tools::configDir()));
    try
    {
      lm_nav::core::applyTrialSpec(base.trial, params.value_or(""));
    }
    catch (const std::invalid_argument& e)
    {
      throw lm_nav::cli::UsageError(std::string("--params: ") + e.what());
    }
    settings.emplace_back("default", base);
    try
    {
      for (const auto& [key, values] :
           lm_nav::lab::parseSweeps(base, sweep.value_or("image_noise=4,8,16;image_width=180,720")))
      {
        for (const std::string& v : values)
          settings.emplace_back(key + "=" + v, lm_nav::lab::withSweepValue(base, key, v));
      }
    }
    catch (const std::invalid_argument& e)
    {
      throw lm_nav::cli::UsageError(std::string("--sweep: ") + e.what());
    }
    if (settings.size() > kMaxSettings)
      throw lm_nav::cli::UsageError("--sweep: " + std::to_string(settings.size() - 1) + " values, at most " +
                                    std::to_string(kMaxSettings - 1));
  }
  catch (const std::exception& e)
  {
    std::cerr << "lm_camera_survey: " << e.what() << "\n(see lm_camera_survey --help)\n";
    return 2;
  }
  try
  {
    std::vector<lm_nav::lab::CameraComparison> runs;
    for (const auto& [label, p] : settings)
    {
      std::function<void(size_t, size_t)> progress;
      if (!quiet)
        progress = [&label](size_t done, size_t total)
        { std::cerr << "\rlm_camera_survey: " << label << " " << done << "/" << total << std::flush; };
      runs.push_back(lm_nav::lab::compareCamera(p, label, progress));
      if (!quiet)
        std::cerr << "\n";
    }
    const std::string text = "the camera beside the truth (route follower, " + std::to_string(trials) +
                             " trials per kind, seeds " + std::to_string(seed) + ".." +
                             std::to_string(seed + static_cast<uint64_t>(trials) - 1) + "):\n" +
                             lm_nav::lab::perceptionReport(runs, false);
    lm_nav::lab::OutputFiles files;
    if (out)
    {
      files.makeFolder(*out);
      files.add(*out + "/perception.md",
                "# The camera beside the truth\n\n" + lm_nav::lab::perceptionReport(runs, true));
      files.add(*out + "/perception.csv", lm_nav::lab::perceptionCsv(runs));
    }
    files.commit(text);
  }
  catch (const std::exception& e)
  {
    std::cerr << "lm_camera_survey: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
