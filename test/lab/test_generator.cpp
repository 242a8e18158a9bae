#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "coverage_oracle.h"
#include "lm_nav/core/sensors.h"
#include "lm_nav/lab/generator.h"
#include "lm_nav/lab/world_io.h"
#include "lm_nav_test/error_of.h"

using lm_nav::core::Cell;
using lm_nav::core::World;
using lm_nav::lab::GeneratorParams;

namespace
{
struct Kind
{
  const char* spec;
};

class GeneratedWorlds : public ::testing::TestWithParam<Kind>
{
};

TEST_P(GeneratedWorlds, EveryFreeCellSeesALandmarkAndTheTargetIsReachable)
{
  GeneratorParams p;
  lm_nav::lab::applyGeneratorSpec(p, GetParam().spec);
  for (uint64_t seed = 1; seed <= 20; ++seed)
  {
    lm_nav::core::Rng rng(seed);
    const World w = lm_nav::lab::generateWorld(p, rng);
    EXPECT_EQ(lm_nav::test::bruteForceUncovered(w, p.view_range).size(), 0u) << GetParam().spec << " seed " << seed;
    ASSERT_TRUE(w.target().has_value());
    // The target blocks movement: some 4-neighbour of it must be reachable from home.
    const auto reach = w.reachableFrom(w.home().cell);
    bool touches = false;
    const int d[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (const auto& k : d)
    {
      auto n = w.wrap(Cell{w.target()->cell.x + k[0], w.target()->cell.y + k[1]});
      touches = touches || (n && reach[static_cast<size_t>(n->y) * w.width() + n->x]);
    }
    EXPECT_TRUE(touches) << "seed " << seed;
    double dx, dy;
    w.displacement(w.home().cell.x + 0.5, w.home().cell.y + 0.5, w.target()->cell.x + 0.5, w.target()->cell.y + 0.5, dx,
                   dy);
    EXPECT_GE(std::hypot(dx, dy), p.target_min_distance);
    EXPECT_LE(std::hypot(dx, dy), p.target_max_distance);
    if (p.obstacles)
      EXPECT_GT(w.obstacleCellCount(), 0) << "seed " << seed;
    else
      EXPECT_EQ(w.obstacleCellCount(), 0);
  }
}

INSTANTIATE_TEST_SUITE_P(AllKinds, GeneratedWorlds,
                         ::testing::Values(Kind{"obstacles=no,landmarks=regular"},
                                           Kind{"obstacles=no,landmarks=irregular"},
                                           Kind{"obstacles=yes,landmarks=regular"},
                                           Kind{"obstacles=yes,landmarks=irregular"},
                                           Kind{"obstacles=yes,landmarks=regular,topology=torus"},
                                           Kind{"obstacles=yes,landmarks=irregular,topology=torus"}));

TEST(Generator, RegularLatticeStaysRegular)
{
  GeneratorParams p;
  p.obstacles = true;
  lm_nav::core::Rng rng(4);
  const World w = lm_nav::lab::generateWorld(p, rng);
  ASSERT_EQ(w.landmarks().size(), 25u);
  for (const auto& lm : w.landmarks())
  {
    EXPECT_EQ(lm.cell.x % 20, 10);
    EXPECT_EQ(lm.cell.y % 20, 10);
  }
  // Moving, not only dropping, the shadowing blocks keeps most of the asked-for density.
  EXPECT_GT(w.obstacleCellCount(), 0.05 * 100 * 100);
}

TEST(Generator, IrregularStartsWithTheLatticeCount)
{
  GeneratorParams p;
  p.layout = lm_nav::lab::LandmarkLayout::Irregular;
  lm_nav::core::Rng rng(4);
  EXPECT_GE(lm_nav::lab::generateWorld(p, rng).landmarks().size(), 25u);
  p.irregular_count = 40;
  lm_nav::core::Rng rng2(4);
  EXPECT_GE(lm_nav::lab::generateWorld(p, rng2).landmarks().size(), 40u);
}

TEST(Generator, IrregularCellNearACornerGetsALandmarkWhenEveryRandomTryMisses)
{
  // On these seeds a cell by the edge ((99, 99) and (94, 0)) has no landmark in range and most of
  // the random tries around it fall off the grid: the repair draws from every cell in sight of it.
  GeneratorParams p;
  lm_nav::lab::applyGeneratorSpec(p, "obstacles=yes,landmarks=irregular,topology=bounded");
  for (uint64_t seed : {402u, 589u})
  {
    lm_nav::core::Rng rng(seed), again(seed);
    const World w = lm_nav::lab::generateWorld(p, rng);
    EXPECT_EQ(lm_nav::test::bruteForceUncovered(w, p.view_range).size(), 0u) << "seed " << seed;
    EXPECT_EQ(lm_nav::lab::worldToYaml(w), lm_nav::lab::worldToYaml(lm_nav::lab::generateWorld(p, again)))
        << "seed " << seed;
  }
}

TEST(Generator, SameSeedSameWorldDifferentSeedDifferentWorld)
{
  for (const char* spec : {"obstacles=yes,landmarks=regular", "obstacles=yes,landmarks=irregular"})
  {
    GeneratorParams p;
    lm_nav::lab::applyGeneratorSpec(p, spec);
    lm_nav::core::Rng a(11), b(11), c(12);
    const std::string wa = lm_nav::lab::worldToYaml(lm_nav::lab::generateWorld(p, a));
    EXPECT_EQ(wa, lm_nav::lab::worldToYaml(lm_nav::lab::generateWorld(p, b))) << spec;
    EXPECT_NE(wa, lm_nav::lab::worldToYaml(lm_nav::lab::generateWorld(p, c))) << spec;
  }
}

TEST(Generator, HomeIsHonouredAndClearOfObstacles)
{
  GeneratorParams p;
  p.obstacles = true;
  p.obstacle_density = 0.3;
  p.home = Cell{33, 47};
  lm_nav::core::Rng rng(8);
  const World w = lm_nav::lab::generateWorld(p, rng);
  EXPECT_EQ(w.home().cell, (Cell{33, 47}));
  for (int dy = -p.home_clearance; dy <= p.home_clearance; ++dy)
    for (int dx = -p.home_clearance; dx <= p.home_clearance; ++dx)
      EXPECT_FALSE(w.isObstacle(Cell{33 + dx, 47 + dy}));
}

std::string errorOf(const std::string& spec)
{
  return lm_nav::test::errorOf(
      [&]
      {
        GeneratorParams p;
        lm_nav::lab::applyGeneratorSpec(p, spec);
        lm_nav::core::Rng rng(1);
        lm_nav::lab::generateWorld(p, rng);
      });
}

TEST(Generator, BadParametersAreRefusedByNameAndValue)
{
  EXPECT_EQ(errorOf("width=-4"), "parameter 'width' = -4: must be >= 1");
  EXPECT_EQ(errorOf("height=0"), "parameter 'height' = 0: must be >= 1");
  EXPECT_EQ(errorOf("view_range=0"), "parameter 'view_range' = 0: must be > 0");
  EXPECT_EQ(errorOf("obstacle_density=1.5"), "parameter 'obstacle_density' = 1.5: must be in [0, 1]");
  EXPECT_EQ(errorOf("obstacle_density=-0.1"), "parameter 'obstacle_density' = -0.1: must be in [0, 1]");
  EXPECT_EQ(errorOf("spacing=40"),
            "parameter 'spacing' = 40: impossible coverage: cells between lattice points are farther than "
            "view_range from every landmark (need spacing <= view_range * 1.41)");
  const std::string no_coverage = errorOf("landmarks=irregular,irregular_count=1,max_extra_landmarks=0,view_range=3");
  EXPECT_EQ(no_coverage.rfind("parameter 'max_extra_landmarks' = 0: impossible coverage: cell (", 0), 0u)
      << no_coverage;
  EXPECT_EQ(errorOf("block_min=5,block_max=3"), "parameter 'block_max' = 3: must be >= block_min");
  EXPECT_EQ(errorOf("target_min_distance=50,target_max_distance=10"),
            "parameter 'target_max_distance' = 10: must be >= target_min_distance");
  EXPECT_EQ(errorOf("obstacles=maybe"), "parameter 'obstacles' = 'maybe': expected yes or no");
  EXPECT_EQ(errorOf("topology=sphere"), "parameter 'topology' = 'sphere': expected bounded or torus");
  EXPECT_EQ(errorOf("width=ten"), "parameter 'width' = 'ten': expected an integer");
  EXPECT_EQ(errorOf("colour=red"), "unknown generator parameter 'colour'");
  EXPECT_EQ(errorOf("landmarks=grid"), "parameter 'landmarks' = 'grid': expected regular or irregular");
  EXPECT_EQ(errorOf("home=5"), "parameter 'home' = '5': expected x:y");
  EXPECT_EQ(errorOf("home=a:3"), "parameter 'home' = 'a': expected an integer");
  EXPECT_EQ(errorOf("home=3:4:5"), "parameter 'home' = '4:5': expected an integer");
  EXPECT_EQ(errorOf("home=300:4"), "parameter 'home' = (300, 4): off the grid");
  EXPECT_EQ(errorOf("width=5,width=6"), "parameter 'width' given twice");
  EXPECT_EQ(errorOf("obstacles"), "parameter item 'obstacles': expected key=value");
  EXPECT_EQ(errorOf("target_min_distance=500,target_max_distance=600"),
            "no free cell reachable from home lies between target_min_distance = 500.000000 and "
            "target_max_distance = 600.000000");
}

TEST(Generator, SmallAndNonSquareWorlds)
{
  GeneratorParams p;
  p.width = 30;
  p.height = 12;
  p.spacing = 10;
  p.view_range = 8;
  p.target_min_distance = 3;
  p.target_max_distance = 20;
  for (uint64_t seed = 1; seed <= 5; ++seed)
  {
    lm_nav::core::Rng rng(seed);
    const World w = lm_nav::lab::generateWorld(p, rng);
    EXPECT_EQ(lm_nav::test::bruteForceUncovered(w, p.view_range).size(), 0u);
    EXPECT_EQ(w.landmarks().size(), 3u);
  }
}

TEST(Generator, OneGeneratorForManyWorldsGivesTheWorldsOfFreshOnes)
{
  // Kinds, topologies, sizes and ranges one after the other (the tables change with the range, the
  // buffers with the grid), a refused parameter set in between: each world as generateWorld()
  // gives it.
  const char* specs[] = {
      "obstacles=yes,landmarks=regular",
      "obstacles=yes,landmarks=irregular,topology=torus",
      "obstacles=yes,landmarks=regular,width=40,height=30,spacing=8,view_range=7.5,target_max_distance=30",
      "landmarks=irregular,irregular_count=1,max_extra_landmarks=0,view_range=3",
      "obstacles=yes,landmarks=irregular,width=16,height=14,spacing=8,view_range=9,topology=torus,"
      "target_min_distance=2,target_max_distance=12",
      "obstacles=no,landmarks=regular,occlusion=no",
      "obstacles=yes,landmarks=regular,obstacle_density=0.3",
  };
  lm_nav::lab::WorldGenerator generator;
  size_t refused = 0;
  for (int pass = 0; pass < 2; ++pass)
  {
    for (const char* spec : specs)
    {
      GeneratorParams p;
      lm_nav::lab::applyGeneratorSpec(p, spec);
      for (uint64_t seed = 1; seed <= 3; ++seed)
      {
        lm_nav::core::Rng fresh_rng(seed), kept_rng(seed);
        std::string fresh, kept;
        try
        {
          fresh = lm_nav::lab::worldToYaml(lm_nav::lab::generateWorld(p, fresh_rng));
        }
        catch (const std::exception& e)
        {
          fresh = e.what();
          ++refused;
        }
        try
        {
          kept = lm_nav::lab::worldToYaml(generator.generate(p, kept_rng));
        }
        catch (const std::exception& e)
        {
          kept = e.what();
        }
        EXPECT_EQ(kept, fresh) << spec << " seed " << seed << " pass " << pass;
        EXPECT_EQ(kept_rng.uniformInt(0, 1 << 30), fresh_rng.uniformInt(0, 1 << 30)) << spec << " seed " << seed;
      }
    }
  }
  EXPECT_GT(refused, 0u);  // a refusal does not leave the generator astray
}
}  // namespace
