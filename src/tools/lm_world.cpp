// lm_world: generate, check and draw world files without ROS.
#include <cmath>
#include <cstdio>
#include <iostream>

#include "cli_args.h"
#include "lm_nav/lab/generator.h"
#include "lm_nav/lab/limits.h"
#include "lm_nav/lab/output_files.h"
#include "lm_nav/lab/render.h"
#include "lm_nav/lab/world_io.h"

namespace
{
const char* kUsage = R"(usage:
  lm_world generate [--seed S] [--spec key=value,...] [--out FILE.yaml] [--png FILE.png]
  lm_world show FILE.yaml [--png FILE.png]

generate  makes a seeded world and prints its summary; --spec sets generator parameters:
          width, height, topology (bounded|torus), landmarks (regular|irregular), spacing,
          irregular_count, obstacles (yes|no), obstacle_density, block_min, block_max,
          view_range, occlusion (yes|no), target_min_distance, target_max_distance,
          home (x:y), home_heading.
show      loads a world file, checks it (including landmark coverage) and prints its summary.
--png     draws the world (north up) to a PNG file.
--view-range R  the range the coverage check (and generate) uses, in (0, 1000], default 20.
Limits: width and height 1..100000, at most 1000000 cells, 100000 obstacle blocks (each no larger
than the grid, 4000000 block cells in all), 100000 landmarks; generated blocks up to 1000 cells
a side; seeds below 2^64. Outputs are written only when every check has passed, all together.
Exit status: 0 ok, 1 the world fails its checks, 2 bad arguments or file, or an output that
cannot be written (then no output is changed).
)";

/// The world's summary; `status` is 1 when some free cell sees no landmark.
using lm_nav::cli::format;

std::string summarise(const lm_nav::core::World& w, double view_range, int& status)
{
  const double cells = static_cast<double>(w.width()) * w.height();
  std::string out = format("world: %d x %d, %s\n", w.width(), w.height(), lm_nav::core::toString(w.topology()));
  out += format("obstacles: %zu blocks, %d cells (%.1f %%)\n", w.obstacleBlocks().size(), w.obstacleCellCount(),
                100.0 * w.obstacleCellCount() / cells);
  out += format("landmarks: %zu\n", w.landmarks().size());
  out += format("home: (%d, %d) heading %.0f, nest '%s'\n", w.home().cell.x, w.home().cell.y, w.home().heading_deg,
                w.home().nest_colour.c_str());
  if (w.target())
  {
    double dx, dy;
    w.displacement(w.home().cell.x, w.home().cell.y, w.target()->cell.x, w.target()->cell.y, dx, dy);
    out += format("target: '%s' at (%d, %d), %.1f cells from home\n", w.target()->colour.c_str(), w.target()->cell.x,
                  w.target()->cell.y, std::hypot(dx, dy));
  }
  const auto uncovered = lm_nav::core::uncoveredCells(w, view_range, true);
  out += format("coverage: %zu free cells see no landmark within %.0f cells\n", uncovered.size(), view_range);
  status = uncovered.empty() ? 0 : 1;
  return out;
}
}  // namespace

int main(int argc, char** argv)
{
  using lm_nav::cli::UsageError;
  try
  {
    if (argc < 2)
      throw UsageError("missing command (generate or show)");
    if (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")
    {
      lm_nav::core::writeStdout(kUsage);
      return 0;
    }
    const std::string cmd = argv[1];
    const lm_nav::cli::Args args(argc, argv, 2, {"seed", "spec", "out", "png", "view-range"}, {"help"});
    if (args.flag("help"))
    {
      lm_nav::core::writeStdout(kUsage);
      return 0;
    }
    const double view_range = args.getDouble("view-range", 20.0, 0.0, lm_nav::core::kMaxViewRange);
    lm_nav::core::World world(1, 1, lm_nav::core::Topology::Bounded);
    // Every output is prepared first and committed together once every check has passed.
    lm_nav::core::OutputFiles files;
    if (cmd == "generate")
    {
      lm_nav::core::GeneratorParams params;
      params.view_range = view_range;
      if (auto spec = args.get("spec"))
        lm_nav::core::applyGeneratorSpec(params, *spec);
      lm_nav::core::Rng rng(args.getSeed("seed", 1));
      world = lm_nav::core::generateWorld(params, rng);
      if (auto out = args.get("out"))
        files.add(*out, lm_nav::core::worldToYaml(world));
    }
    else if (cmd == "show")
    {
      if (args.positional().size() != 1)
        throw UsageError("show needs exactly one world file");
      world = lm_nav::core::loadWorld(args.positional()[0]);
    }
    else
    {
      throw UsageError("unknown command '" + cmd + "'");
    }
    int status = 0;
    std::string summary = summarise(world, view_range, status);
    if (auto png = args.get("png"))
    {
      files.add(*png, lm_nav::core::encodePng(lm_nav::core::renderWorld(world)));
      summary += "picture: " + *png + "\n";
    }
    files.commit(summary);
    return status;
  }
  catch (const UsageError& e)
  {
    std::cerr << "lm_world: " << e.what() << "\n" << kUsage;
    return 2;
  }
  catch (const std::exception& e)
  {
    std::cerr << "lm_world: " << e.what() << "\n";
    return 2;
  }
}
