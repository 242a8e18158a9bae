// Seeded world generators that guarantee landmark coverage (method section 2).
#ifndef LM_NAV_LAB_GENERATOR_H
#define LM_NAV_LAB_GENERATOR_H

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lm_nav/core/rng.h"
#include "lm_nav/core/sensors.h"
#include "lm_nav/core/world.h"

namespace lm_nav
{
namespace lab
{
enum class LandmarkLayout
{
  Regular,   ///< a lattice, `spacing` apart, offset by spacing / 2
  Irregular  ///< random cells, then more where cells are still uncovered
};
const char* toString(LandmarkLayout l);
std::optional<LandmarkLayout> parseLandmarkLayout(const std::string& s);

struct GeneratorParams
{
  int width = 100;
  int height = 100;
  core::Topology topology = core::Topology::Bounded;
  LandmarkLayout layout = LandmarkLayout::Regular;
  int spacing = 20;               ///< regular lattice spacing (cells)
  int irregular_count = 0;        ///< irregular landmarks placed first; 0 = as many as the lattice has
  int max_extra_landmarks = 200;  ///< irregular: at most this many added for coverage
  bool obstacles = false;
  double obstacle_density = 0.10;  ///< share of the cells the obstacle blocks aim to cover
  int block_min = 2;               ///< obstacle block side, cells
  int block_max = 6;
  double view_range = 20.0;           ///< coverage radius, as the locator's range
  bool occlusion = true;              ///< coverage needs line of sight
  double target_min_distance = 20.0;  ///< target distance from home (cells, straight line)
  double target_max_distance = 60.0;
  std::optional<core::Cell> home;  ///< default: a random cell
  double home_heading_deg = 90.0;
  int home_clearance = 2;  ///< no obstacle within this many cells of home
  std::string target_colour = "food";
  /// Food sources for a colony, in the target's distance band and of its colour, instead of the
  /// target: 0 places the target (a trial's world), up to kMaxFoodSources.
  int sources = 0;
  int source_amount = 20;  ///< units in each source, 1..kMaxFoodAmount

  /// Throws std::invalid_argument naming the parameter and its value.
  void validate() const;
};

/// Generates a world: home, obstacles, landmarks with the coverage guarantee, target reachable from
/// home. Throws std::invalid_argument for bad parameters (including a coverage that cannot be met)
/// and std::runtime_error when no target cell fits.
core::World generateWorld(const GeneratorParams& params, core::Rng& rng);

/// generateWorld() keeping its tables and buffers from one world to the next (the tables of lines
/// of sight depend only on view_range): for batches. The same world as generateWorld() for the
/// same parameters and random state. One per thread.
class WorldGenerator
{
public:
  WorldGenerator();
  ~WorldGenerator();
  WorldGenerator(WorldGenerator&&) noexcept;
  WorldGenerator& operator=(WorldGenerator&&) noexcept;

  /// As generateWorld().
  core::World generate(const GeneratorParams& params, core::Rng& rng);

private:
  struct Scratch;
  void repairCoverage(core::World& w, const GeneratorParams& p, core::Rng& rng);
  std::unique_ptr<Scratch> scratch_;
};

/// Coverage judged with the robots' own sensors: their view range, and whether obstacles and
/// landmarks block sight (occlusion=no, the paper's reading, makes the generator's test by distance
/// alone too). Every caller that generates a world for a trial goes through it.
void useSensors(GeneratorParams& params, const core::SensorParams& sensors);

/// Free cells from which no landmark lies within `view_range` (and, with occlusion, in line of
/// sight), looking in any direction.
std::vector<core::Cell> uncoveredCells(const core::World& world, double view_range, bool occlusion);

/// Sets one generator parameter from text, as command lines and presets give it: width, height,
/// topology (bounded|torus), landmarks (regular|irregular), spacing, irregular_count, obstacles
/// (yes|no), obstacle_density, block_min, block_max, view_range, occlusion (yes|no),
/// target_min_distance, target_max_distance, sources, source_amount, home (x:y), home_heading.
/// Throws std::invalid_argument naming the key and the value.
void setGeneratorParam(GeneratorParams& params, const std::string& key, const std::string& value);

/// Applies a comma-separated list "key=value,key=value" with setGeneratorParam().
void applyGeneratorSpec(GeneratorParams& params, const std::string& spec);

/// Landmark colours: identifiers "lm_00", "lm_01", ... and well-spread display colours.
std::string landmarkColourName(int index);
core::Rgb landmarkDisplayColour(int index);

}  // namespace lab
}  // namespace lm_nav

#endif  // LM_NAV_LAB_GENERATOR_H
