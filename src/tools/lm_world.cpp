// lm_world: generate, check and draw world files without ROS.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <vector>

#include "cli.h"
#include "lm_nav/lab/generator.h"
#include "lm_nav/lab/limits.h"
#include "lm_nav/lab/output_files.h"
#include "lm_nav/lab/render.h"
#include "lm_nav/lab/world_io.h"
#include "lm_nav/vision/camera.h"

namespace
{
const char* kDescription = R"(Generates, checks and draws world files.
  generate  makes a seeded world and prints its summary
  show      loads a world file, checks it (including landmark coverage) and prints its summary)";

const char* kFooter = R"(Generator parameters (--spec): width, height, topology (bounded|torus), landmarks
(regular|irregular), spacing, irregular_count, obstacles (yes|no), obstacle_density, block_min,
block_max, view_range, occlusion (yes|no), target_min_distance, target_max_distance, home (x:y),
home_heading.
Limits: world files up to 16 MiB, one YAML document of at most 2101000 nodes; width and height
1..100000, at most 1000000 cells, 100000 obstacle blocks (each no larger than the grid, 4000000
block cells in all), 100000 landmarks; heading -360..360; colours of 1 to 255 bytes from '!'..'~'
without ',' (what a route can carry); generated blocks up to 1000 cells a side; seeds below 2^64.
Outputs are written only when every check has passed, all together, or none of them.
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
  if (!w.sources().empty())
  {
    long units = 0;
    double nearest = 0.0, farthest = 0.0;
    for (size_t i = 0; i < w.sources().size(); ++i)
    {
      const auto& f = w.sources()[i];
      double dx, dy;
      w.displacement(w.home().cell.x, w.home().cell.y, f.cell.x, f.cell.y, dx, dy);
      const double d = std::hypot(dx, dy);
      nearest = i == 0 ? d : std::min(nearest, d);
      farthest = std::max(farthest, d);
      units += f.amount;
    }
    out += format("food sources: %zu, %ld units, %.1f to %.1f cells from home\n", w.sources().size(), units, nearest,
                  farthest);
  }
  const auto uncovered = lm_nav::lab::uncoveredCells(w, view_range, true);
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
    lm_nav::cli::CommandLine cl("lm_world", kDescription, kFooter);
    uint64_t seed = 1;
    double view_range = 20.0;
    std::optional<std::string> spec, out, png, palette;
    std::vector<std::string> files_in;
    const std::string range_help = "the range the coverage check (and generate) uses, in (0, 1000], default 20";
    const std::string png_help = "draws the world (north up) to a PNG file";
    const std::string palette_help = "writes the world's camera palette (lm_perception's ~palette)";
    lm_nav::cli::Command generate = cl.root().subcommand("generate", "makes a seeded world and prints its summary");
    generate.seed("seed", "S", seed, "the world's seed (default 1)")
        .text("spec", "key=value,...", spec, "generator parameters (below)")
        .text("out", "FILE.yaml", out, "writes the world file")
        .text("png", "FILE.png", png, png_help)
        .text("palette", "FILE.yaml", palette, palette_help)
        .number("view-range", "R", view_range, 0.0, lm_nav::lab::kMaxViewRange, range_help);
    lm_nav::cli::Command show = cl.root().subcommand("show", "loads a world file, checks it and prints its summary");
    show.positional("FILE.yaml", files_in, "the world file")
        .text("png", "FILE.png", png, png_help)
        .text("palette", "FILE.yaml", palette, palette_help)
        .number("view-range", "R", view_range, 0.0, lm_nav::lab::kMaxViewRange, range_help);
    cl.requireSubcommand("command", "generate or show");
    if (!cl.parse(argc, argv))
      return 0;
    lm_nav::core::World world(1, 1, lm_nav::core::Topology::Bounded);
    // Every output is prepared first and committed together once every check has passed.
    lm_nav::lab::OutputFiles files;
    if (generate.chosen())
    {
      lm_nav::lab::GeneratorParams params;
      params.view_range = view_range;
      if (spec)
        lm_nav::lab::applyGeneratorSpec(params, *spec);
      lm_nav::core::Rng rng(seed);
      world = lm_nav::lab::generateWorld(params, rng);
      if (out)
        files.add(*out, lm_nav::lab::worldToYaml(world));
    }
    else
    {
      if (files_in.size() != 1)
        throw UsageError("show needs exactly one world file");
      world = lm_nav::lab::loadWorld(files_in[0]);
    }
    int status = 0;
    std::string summary = summarise(world, view_range, status);
    if (png)
    {
      files.add(*png, lm_nav::lab::encodePng(lm_nav::lab::renderWorld(world)));
      summary += "picture: " + *png + "\n";
    }
    if (palette)
    {
      files.add(*palette, lm_nav::vision::paletteToYaml(lm_nav::vision::Palette::forWorld(world)));
      summary += "palette: " + *palette + "\n";
    }
    files.commit(summary);
    return status;
  }
  catch (const UsageError& e)
  {
    std::cerr << "lm_world: " << e.what() << "\n(see lm_world --help)\n";
    return 2;
  }
  catch (const std::exception& e)
  {
    std::cerr << "lm_world: " << e.what() << "\n";
    return 2;
  }
}
