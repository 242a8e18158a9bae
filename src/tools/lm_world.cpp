// lm_world: generate, check and draw world files without ROS.
#include <cmath>
#include <cstdio>
#include <iostream>

#include "cli_args.h"
#include "lm_nav/lab/generator.h"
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
Exit status: 0 ok, 1 the world fails its checks, 2 bad arguments or file.
)";

int summarise(const lm_nav::core::World& w, double view_range)
{
  const int cells = w.width() * w.height();
  std::printf("world: %d x %d, %s\n", w.width(), w.height(), lm_nav::core::toString(w.topology()));
  std::printf("obstacles: %zu blocks, %d cells (%.1f %%)\n", w.obstacleBlocks().size(), w.obstacleCellCount(),
              100.0 * w.obstacleCellCount() / cells);
  std::printf("landmarks: %zu\n", w.landmarks().size());
  std::printf("home: (%d, %d) heading %.0f, nest '%s'\n", w.home().cell.x, w.home().cell.y, w.home().heading_deg,
              w.home().nest_colour.c_str());
  if (w.target())
  {
    double dx, dy;
    w.displacement(w.home().cell.x, w.home().cell.y, w.target()->cell.x, w.target()->cell.y, dx, dy);
    std::printf("target: '%s' at (%d, %d), %.1f cells from home\n", w.target()->colour.c_str(), w.target()->cell.x,
                w.target()->cell.y, std::hypot(dx, dy));
  }
  const auto uncovered = lm_nav::core::uncoveredCells(w, view_range, true);
  std::printf("coverage: %zu free cells see no landmark within %.0f cells\n", uncovered.size(), view_range);
  return uncovered.empty() ? 0 : 1;
}
}  // namespace

int main(int argc, char** argv)
{
  using lm_nav::cli::UsageError;
  try
  {
    if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")
    {
      std::cout << kUsage;
      return argc < 2 ? 2 : 0;
    }
    const std::string cmd = argv[1];
    const lm_nav::cli::Args args(argc, argv, 2, {"seed", "spec", "out", "png", "view-range"}, {"help"});
    if (args.flag("help"))
    {
      std::cout << kUsage;
      return 0;
    }
    const double view_range = args.getDouble("view-range", 20.0);
    lm_nav::core::World world(1, 1, lm_nav::core::Topology::Bounded);
    if (cmd == "generate")
    {
      lm_nav::core::GeneratorParams params;
      params.view_range = view_range;
      if (auto spec = args.get("spec"))
        lm_nav::core::applyGeneratorSpec(params, *spec);
      lm_nav::core::Rng rng(args.getSeed("seed", 1));
      world = lm_nav::core::generateWorld(params, rng);
      if (auto out = args.get("out"))
        lm_nav::core::saveWorld(world, *out);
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
    const int status = summarise(world, view_range);
    if (auto png = args.get("png"))
    {
      lm_nav::core::writePng(*png, lm_nav::core::renderWorld(world));
      std::printf("picture: %s\n", png->c_str());
    }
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
