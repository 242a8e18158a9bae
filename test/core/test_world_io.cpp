#include <gtest/gtest.h>

#include <dirent.h>

#include <algorithm>
#include <fstream>
#include <string>
#include <vector>

#include "../fixture_files.h"
#include "../tools/run_tool.h"
#include "lm_nav/lab/generator.h"
#include "lm_nav/lab/world_io.h"

namespace
{
const std::string kFixtures = LM_NAV_TEST_FIXTURES;

using lm_nav::test::expectedMessage;
using lm_nav::test::listYaml;

TEST(WorldFile, EveryInvalidFixtureFailsWithItsExactMessage)
{
  const auto files = listYaml(kFixtures + "/worlds/invalid");
  ASSERT_GE(files.size(), 25u) << "fixtures missing in " << kFixtures;
  for (const std::string& f : files)
  {
    const std::string expected = expectedMessage(f);
    ASSERT_FALSE(expected.empty()) << f << " has no '# expect:' first line";
    try
    {
      lm_nav::core::loadWorld(f);
      ADD_FAILURE() << f << " loaded without error";
    }
    catch (const lm_nav::core::WorldFileError& e)
    {
      EXPECT_EQ(std::string(e.what()), f + ": " + expected);
      EXPECT_EQ(e.file(), f);
    }
  }
}

TEST(WorldFile, MissingFileNamesThePath)
{
  try
  {
    lm_nav::core::loadWorld("/nonexistent/world.yaml");
    FAIL();
  }
  catch (const lm_nav::core::WorldFileError& e)
  {
    EXPECT_STREQ(e.what(), "/nonexistent/world.yaml: cannot open the file");
  }
}

TEST(WorldFile, LoadsAHandWrittenWorld)
{
  const lm_nav::core::World w = lm_nav::core::loadWorld(kFixtures + "/worlds/valid/small_torus.yaml");
  EXPECT_EQ(w.width(), 20);
  EXPECT_EQ(w.height(), 10);
  EXPECT_EQ(w.topology(), lm_nav::core::Topology::Torus);
  EXPECT_EQ(w.home().cell, (lm_nav::core::Cell{1, 1}));
  EXPECT_DOUBLE_EQ(w.home().heading_deg, 0.0);
  EXPECT_EQ(w.home().nest_colour, "hive");
  ASSERT_EQ(w.landmarks().size(), 2u);
  EXPECT_EQ(w.landmarks()[0].display.r, 255);
  EXPECT_EQ(w.target()->cell, (lm_nav::core::Cell{15, 8}));
  EXPECT_EQ(w.obstacleCellCount(), 4);  // the block wraps: x 18, 19, 0, 1
  EXPECT_TRUE(w.isObstacle(lm_nav::core::Cell{1, 8}));
}

TEST(WorldFile, RoundTripOfGeneratedWorlds)
{
  for (const char* spec : {"obstacles=yes,landmarks=regular", "obstacles=yes,landmarks=irregular,topology=torus"})
  {
    lm_nav::core::GeneratorParams p;
    lm_nav::core::applyGeneratorSpec(p, spec);
    p.home_heading_deg = 22.5;
    lm_nav::core::Rng rng(5);
    const lm_nav::core::World w = lm_nav::core::generateWorld(p, rng);
    const std::string text = lm_nav::core::worldToYaml(w);
    const lm_nav::core::World back = lm_nav::core::parseWorld(text, "roundtrip");
    EXPECT_EQ(lm_nav::core::worldToYaml(back), text);
    EXPECT_EQ(back.landmarks().size(), w.landmarks().size());
    EXPECT_EQ(back.obstacleCellCount(), w.obstacleCellCount());
    EXPECT_EQ(back.target()->cell, w.target()->cell);
    EXPECT_DOUBLE_EQ(back.home().heading_deg, 22.5);
    for (int y = 0; y < w.height(); ++y)
      for (int x = 0; x < w.width(); ++x)
        ASSERT_EQ(back.blocksMovement({x, y}), w.blocksMovement({x, y}));
  }
}

TEST(WorldFile, SaveAndLoad)
{
  lm_nav::core::GeneratorParams p;
  lm_nav::core::Rng rng(2);
  const lm_nav::core::World w = lm_nav::core::generateWorld(p, rng);
  const std::string path = lm_nav::test::processTempDir() + "lm_nav_world_io_test.yaml";
  lm_nav::core::saveWorld(w, path);
  EXPECT_EQ(lm_nav::core::worldToYaml(lm_nav::core::loadWorld(path)), lm_nav::core::worldToYaml(w));
  EXPECT_THROW(lm_nav::core::saveWorld(w, "/nonexistent/dir/w.yaml"), std::runtime_error);
}

TEST(WorldFile, DefaultWorldShipsAndIsCovered)
{
  const lm_nav::core::World w = lm_nav::core::loadWorld(std::string(LM_NAV_CONFIG_DIR) + "/worlds/default.yaml");
  EXPECT_EQ(w.width(), 100);
  EXPECT_EQ(w.height(), 100);
  EXPECT_TRUE(w.target().has_value());
  EXPECT_TRUE(lm_nav::core::uncoveredCells(w, 20.0, true).empty());
}
// The home is placed before the obstacle blocks: a block over the grid's centre (where a world
// starts its home) is fine when the file's home is elsewhere.
TEST(WorldFile, ObstaclesOverTheGridCentreWithTheHomeElsewhere)
{
  const lm_nav::core::World w = lm_nav::core::loadWorld(kFixtures + "/worlds/valid/obstacles_on_centre.yaml");
  EXPECT_EQ(w.home().cell, (lm_nav::core::Cell{2, 2}));
  EXPECT_TRUE(w.isObstacle(lm_nav::core::Cell{10, 10}));
  EXPECT_EQ(w.obstacleCellCount(), 25);
}

}  // namespace
