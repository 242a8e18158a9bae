// lm_benchmark: prints throughput figures of the core. Not a test: figures depend on the machine,
// so they are printed, never asserted.
#include <chrono>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>

#include <sstream>
#include <stdexcept>

#include "cli.h"
#include "config_dir.h"
#include "lm_nav/core/sensors.h"
#include "lm_nav/lab/generator.h"
#include "lm_nav/lab/output_files.h"
#include "lm_nav/lab/route_io.h"
#include "lm_nav/lab/trial.h"
#include "lm_nav/lab/world_io.h"

namespace
{
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0)
{
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

void benchLocator(const lm_nav::core::World& w, const std::string& label)
{
  lm_nav::core::SensorParams sp;
  lm_nav::core::Rng rng(7);
  // Random poses on free cells, drawn before timing.
  std::vector<lm_nav::core::Pose> poses;
  for (int tries = 0; poses.size() < 4096; ++tries)
  {
    if (tries > 10000000)
      throw std::runtime_error(label + ": hardly a free cell to place a robot on");
    const lm_nav::core::Cell c{rng.uniformInt(0, w.width() - 1), rng.uniformInt(0, w.height() - 1)};
    if (w.isFree(c))
      poses.push_back(lm_nav::core::poseAt(c, rng.uniformInt(0, 7) * 45.0));
  }
  size_t seen = 0;
  // Up to 200000 observations, fewer when they take longer than kLocatorSeconds: an observation
  // looks at every landmark, and a world of 10^5 of them would hold the benchmark for minutes.
  constexpr double kLocatorSeconds = 2.0;
  int n = 0;
  const auto t0 = Clock::now();
  while (n < 200000 && (n % 1000 != 0 || secondsSince(t0) < kLocatorSeconds))
  {
    seen += lm_nav::core::observe(w, poses[n % poses.size()], false, n, sp, rng).landmarks.size();
    ++n;
  }
  const double s = secondsSince(t0);
  std::printf("locator (%s): %d observations in %.3f s = %.0f observations/s (%.2f landmarks seen each)\n",
              label.c_str(), n, s, n / s, static_cast<double>(seen) / n);
}

void benchGenerator(const std::string& spec, int n)
{
  lm_nav::lab::GeneratorParams p;
  lm_nav::lab::applyGeneratorSpec(p, spec);
  const auto t0 = Clock::now();
  size_t landmarks = 0;
  lm_nav::lab::WorldGenerator generator;  // one for every world, as the batch keeps one per thread
  for (int i = 0; i < n; ++i)
  {
    lm_nav::core::Rng rng(1000 + i);
    landmarks += generator.generate(p, rng).landmarks().size();
  }
  const double s = secondsSince(t0);
  std::printf("generator (%s): %d worlds in %.3f s = %.1f worlds/s (%.1f landmarks each)\n", spec.c_str(), n, s, n / s,
              static_cast<double>(landmarks) / n);
}
void benchPack()
{
  // 10^6 raw triples as lm_route reads them: 25 landmarks drifting in and out of view.
  std::string text = "step,direction,colour\n";
  text.reserve(20u * 1000000u);
  const char* dirs[] = {"R", "FR", "F", "FL", "L"};
  size_t triples = 0;
  for (int step = 1; triples < 1000000; ++step)
  {
    for (int k = 0; k < 25 && triples < 1000000; ++k)
    {
      if (((step / (7 + k)) + k) % 3 == 0)
      {
        text += std::to_string(step) + "," + dirs[(step + k) % 5] + ",lm_" + std::to_string(k) + "\n";
        ++triples;
      }
    }
  }
  const auto t0 = Clock::now();
  std::istringstream in(text);
  lm_nav::core::RoutePacker packer;
  lm_nav::lab::readRawTriples(in, [&](const lm_nav::core::RawTriple& t) { packer.add(t); });
  std::ostringstream out;
  lm_nav::lab::writeRecords(out, packer.packed().records());
  const double s = secondsSince(t0);
  std::printf("lm_route pack: %zu triples (%.1f MB) -> %zu records in %.3f s = %.2f M triples/s\n", triples,
              text.size() / 1e6, packer.records().size(), s, triples / s / 1e6);
}

void benchTrials(int n)
{
  lm_nav::lab::GeneratorParams gp;
  gp.obstacles = true;
  std::vector<lm_nav::core::World> worlds;
  for (int i = 0; i < n; ++i)
  {
    lm_nav::core::Rng rng(500 + i);
    worlds.push_back(lm_nav::lab::generateWorld(gp, rng));
  }
  const auto t0 = Clock::now();
  long ticks = 0;
  for (int i = 0; i < n; ++i)
  {
    const lm_nav::lab::TrialResult r = lm_nav::lab::runTrial(worlds[i], lm_nav::core::TrialParams(), 500 + i);
    ticks += r.scout_steps + r.scout_home_steps;
    for (const auto& f : r.followers)
      ticks += f.steps + f.home_steps;
  }
  const double s = secondsSince(t0);
  std::printf(
      "trials (obstacles=yes,landmarks=regular, with homing): %d in %.3f s = %.1f trials/s, %.0f robot ticks/s\n", n, s,
      n / s, ticks / s);
}
}  // namespace

const char* kDescription = R"(Prints throughput figures of the core, as they are measured: the landmark locator on FILE
(default: the shipped default world; up to 200000 observations or 2 s), the world generator on each kind of world, lm_route's
packing of 10^6 raw triples, and whole trials. The figures depend on the machine; nothing is
asserted.)";

const char* kFooter =
    "Exit status: 0 done, 2 bad arguments, a bad world file or standard output that cannot be written.\n";

int main(int argc, char** argv)
{
  using lm_nav::cli::UsageError;
  try
  {
    lm_nav::cli::CommandLine cl("lm_benchmark", kDescription, kFooter);
    std::optional<std::string> world_opt;
    cl.root().text("world", "FILE", world_opt, "the world the locator is measured on");
    if (!cl.parse(argc, argv))
      return 0;
    const std::string world_file = world_opt.value_or(lm_nav::tools::configDir() + "/worlds/default.yaml");
    benchLocator(lm_nav::lab::loadWorld(world_file), world_file);
    for (const char* spec : {"obstacles=no,landmarks=regular", "obstacles=no,landmarks=irregular",
                             "obstacles=yes,landmarks=regular", "obstacles=yes,landmarks=irregular"})
      benchGenerator(spec, 40);
    benchPack();
    benchTrials(100);
    lm_nav::lab::writeStdout("");  // flushes and checks what was printed
  }
  catch (const UsageError& e)
  {
    std::fprintf(stderr, "lm_benchmark: %s\n(see lm_benchmark --help)\n", e.what());
    return 2;
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "lm_benchmark: %s\n", e.what());
    return 2;
  }
  return 0;
}
