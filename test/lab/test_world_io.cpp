#include <gtest/gtest.h>

#include <dirent.h>

#include <algorithm>
#include <fstream>
#include <string>
#include <vector>

#include "lm_nav/lab/generator.h"
#include "lm_nav/lab/limits.h"
#include "lm_nav/lab/world_io.h"
#include "lm_nav_test/fixture_files.h"
#include "lm_nav_test/run_tool.h"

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
      lm_nav::lab::loadWorld(f);
      ADD_FAILURE() << f << " loaded without error";
    }
    catch (const lm_nav::lab::WorldFileError& e)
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
    lm_nav::lab::loadWorld("/nonexistent/world.yaml");
    FAIL();
  }
  catch (const lm_nav::lab::WorldFileError& e)
  {
    EXPECT_STREQ(e.what(), "/nonexistent/world.yaml: cannot open the file");
  }
}

std::string errorOfWorld(const std::string& text)
{
  try
  {
    lm_nav::lab::parseWorld(text, "w.yaml");
  }
  catch (const lm_nav::lab::WorldFileError& e)
  {
    return e.what();
  }
  return "";
}

const char* kHead =
    "width: 1000\nheight: 1000\ntopology: bounded\nhome: {cell: [2, 2], heading: 0}\n"
    "target: {colour: food, cell: [15, 15]}\n";

TEST(WorldFile, ListsAndNodesBeyondTheLimitsAreRefusedBeforeTheyAreBuilt)
{
  using lm_nav::lab::kMaxLandmarks;
  using lm_nav::lab::kMaxObstacleBlocks;
  std::string blocks = std::string(kHead) + "landmarks: [{colour: a, cell: [5, 5]}]\nobstacles: [";
  for (int64_t i = 0; i <= kMaxObstacleBlocks; ++i)
    blocks += "[0, 9, 1, 1],";
  EXPECT_EQ(errorOfWorld(blocks + "]\n"), "w.yaml: field 'obstacles': more than 100000 obstacle blocks (the limit)");
  std::string lms = std::string(kHead) + "landmarks:\n";
  for (int64_t i = 0; i <= kMaxLandmarks; ++i)
    lms += "  - {colour: a, cell: [5, 5]}\n";
  EXPECT_EQ(errorOfWorld(lms), "w.yaml: field 'landmarks': more than 100000 landmarks (the limit)");
  // Nodes anywhere count, a list that is not one of the limited ones too.
  std::string nodes = std::string(kHead) + "landmarks: [{colour: a, cell: [5, 5], display: [";
  for (int64_t i = 0; i <= lm_nav::lab::kMaxWorldNodes; ++i)
    nodes += "1,";
  EXPECT_EQ(errorOfWorld(nodes + "1]}]\n"), "w.yaml: holds more than 2101000 YAML nodes (the limit)");
  // At the limits: refused by the next check, the landmarks' and blocks' own.
  std::string at = std::string(kHead) + "landmarks: [{colour: a, cell: [5, 5], display: [";
  for (int64_t i = 0; i < 1000; ++i)
    at += "1,";
  EXPECT_EQ(errorOfWorld(at + "1]}]\n"), "w.yaml: field 'landmarks[0].display': expected [r, g, b]");
}

TEST(WorldFile, AFileOverTheByteLimitIsRefusedUnread)
{
  const std::string text(static_cast<size_t>(lm_nav::lab::kMaxWorldFileBytes) + 1, '#');
  EXPECT_EQ(errorOfWorld(text), "w.yaml: has 16777217 bytes (the limit is 16777216)");
  const std::string path = lm_nav::test::processTempDir() + "big_world.yaml";
  std::ofstream(path) << text;
  try
  {
    lm_nav::lab::loadWorld(path);
    ADD_FAILURE() << "loaded";
  }
  catch (const lm_nav::lab::WorldFileError& e)
  {
    EXPECT_EQ(std::string(e.what()), path + ": has 16777217 bytes (the limit is 16777216)");
  }
  try
  {
    lm_nav::lab::loadWorld(kFixtures);
    ADD_FAILURE() << "a folder loaded";
  }
  catch (const lm_nav::lab::WorldFileError& e)
  {
    EXPECT_EQ(std::string(e.what()), kFixtures + ": is not a regular file");
  }
}

TEST(WorldFile, LoadsAHandWrittenWorld)
{
  const lm_nav::core::World w = lm_nav::lab::loadWorld(kFixtures + "/worlds/valid/small_torus.yaml");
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
    lm_nav::lab::GeneratorParams p;
    lm_nav::lab::applyGeneratorSpec(p, spec);
    p.home_heading_deg = 22.5;
    lm_nav::core::Rng rng(5);
    const lm_nav::core::World w = lm_nav::lab::generateWorld(p, rng);
    const std::string text = lm_nav::lab::worldToYaml(w);
    const lm_nav::core::World back = lm_nav::lab::parseWorld(text, "roundtrip");
    EXPECT_EQ(lm_nav::lab::worldToYaml(back), text);
    EXPECT_EQ(back.landmarks().size(), w.landmarks().size());
    EXPECT_EQ(back.obstacleCellCount(), w.obstacleCellCount());
    EXPECT_EQ(back.target()->cell, w.target()->cell);
    EXPECT_DOUBLE_EQ(back.home().heading_deg, 22.5);
    for (int y = 0; y < w.height(); ++y)
      for (int x = 0; x < w.width(); ++x)
        ASSERT_EQ(back.blocksMovement({x, y}), w.blocksMovement({x, y}));
  }
}

TEST(WorldFile, AColonysWorldHasSourcesAndNoTargetAndGoesBothWays)
{
  const lm_nav::core::World w = lm_nav::lab::loadWorld(kFixtures + "/worlds/valid/colony.yaml");
  EXPECT_FALSE(w.target().has_value());
  ASSERT_EQ(w.sources().size(), 2u);
  EXPECT_EQ(w.sources()[0].cell, (lm_nav::core::Cell{20, 20}));
  EXPECT_EQ(w.sources()[0].amount, 25);
  EXPECT_EQ(w.sources()[1].amount, 3);
  EXPECT_TRUE(w.blocksMovement({25, 5}));
  const std::string text = lm_nav::lab::worldToYaml(w);
  EXPECT_EQ(lm_nav::lab::worldToYaml(lm_nav::lab::parseWorld(text, "again")), text);
  // A generated colony world goes both ways too, and a trial's world writes no sources.
  lm_nav::lab::GeneratorParams p;
  lm_nav::lab::applyGeneratorSpec(p, "home=5:5,target_min_distance=20,target_max_distance=40,sources=4");
  lm_nav::core::Rng rng(3);
  const lm_nav::core::World g = lm_nav::lab::generateWorld(p, rng);
  const std::string generated = lm_nav::lab::worldToYaml(g);
  EXPECT_EQ(lm_nav::lab::worldToYaml(lm_nav::lab::parseWorld(generated, "generated")), generated);
  EXPECT_EQ(lm_nav::lab::parseWorld(generated, "generated").sources().size(), 4u);
  lm_nav::lab::GeneratorParams trial;
  lm_nav::core::Rng rng2(3);
  EXPECT_EQ(lm_nav::lab::worldToYaml(lm_nav::lab::generateWorld(trial, rng2)).find("sources"), std::string::npos);
}

TEST(WorldFile, SaveAndLoad)
{
  lm_nav::lab::GeneratorParams p;
  lm_nav::core::Rng rng(2);
  const lm_nav::core::World w = lm_nav::lab::generateWorld(p, rng);
  const std::string path = lm_nav::test::processTempDir() + "lm_nav_world_io_test.yaml";
  lm_nav::lab::saveWorld(w, path);
  EXPECT_EQ(lm_nav::lab::worldToYaml(lm_nav::lab::loadWorld(path)), lm_nav::lab::worldToYaml(w));
  EXPECT_THROW(lm_nav::lab::saveWorld(w, "/nonexistent/dir/w.yaml"), std::runtime_error);
}

TEST(WorldFile, DefaultWorldShipsAndIsCovered)
{
  const lm_nav::core::World w = lm_nav::lab::loadWorld(std::string(LM_NAV_CONFIG_DIR) + "/worlds/default.yaml");
  EXPECT_EQ(w.width(), 100);
  EXPECT_EQ(w.height(), 100);
  EXPECT_TRUE(w.target().has_value());
  EXPECT_TRUE(lm_nav::lab::uncoveredCells(w, 20.0, true).empty());
}
// The home is placed before the obstacle blocks: a block over the grid's centre (where a world
// starts its home) is fine when the file's home is elsewhere.
TEST(WorldFile, ObstaclesOverTheGridCentreWithTheHomeElsewhere)
{
  const lm_nav::core::World w = lm_nav::lab::loadWorld(kFixtures + "/worlds/valid/obstacles_on_centre.yaml");
  EXPECT_EQ(w.home().cell, (lm_nav::core::Cell{2, 2}));
  EXPECT_TRUE(w.isObstacle(lm_nav::core::Cell{10, 10}));
  EXPECT_EQ(w.obstacleCellCount(), 25);
}

}  // namespace
