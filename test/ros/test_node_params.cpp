// Runs inside node_params.test: starts each node with a bad private parameter, as roslaunch would,
// and checks that it stops at once with status 1 and a message naming the parameter and value.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "lm_nav/ros/params.h"

namespace
{
struct NodeRun
{
  int status = -1;
  std::string err;
};

NodeRun startNode(const std::string& exe, const std::string& name)
{
  const std::string err = ::testing::TempDir() + "lm_nav_node_" + std::to_string(getpid()) + "_" + name + ".err";
  // The timeout turns a node that wrongly starts spinning into a failure instead of a hang.
  const std::string cmd =
      "timeout 20 '" + std::string(LM_NAV_BIN_DIR) + "/" + exe + "' __name:=" + name + " > /dev/null 2> '" + err + "'";
  const int rc = std::system(cmd.c_str());
  NodeRun r;
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  std::ifstream in(err);
  std::stringstream ss;
  ss << in.rdbuf();
  r.err = ss.str();
  return r;
}

TEST(NodeParams, SimRefusesANegativeTickPeriod)
{
  ros::param::set("/bad_sim/world_file", std::string(LM_NAV_CONFIG_DIR) + "/worlds/default.yaml");
  ros::param::set("/bad_sim/tick_period", -1.0);
  const NodeRun r = startNode("lm_sim", "bad_sim");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("parameter '~tick_period' = -1"), std::string::npos) << r.err;
}

TEST(NodeParams, SimRefusesANonPositiveCellSize)
{
  ros::param::set("/bad_cell/world_file", std::string(LM_NAV_CONFIG_DIR) + "/worlds/default.yaml");
  ros::param::set("/bad_cell/cell_size", 0.0);
  const NodeRun r = startNode("lm_sim", "bad_cell");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("parameter '~cell_size' = 0: must be > 0"), std::string::npos) << r.err;
}

TEST(NodeParams, SimRefusesAFrameIdWithASlashOrOfTheWrongType)
{
  ros::param::set("/bad_frame/world_file", std::string(LM_NAV_CONFIG_DIR) + "/worlds/default.yaml");
  ros::param::set("/bad_frame/odom_frame", std::string("a/odom"));
  NodeRun r = startNode("lm_sim", "bad_frame");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("parameter '~odom_frame' = 'a/odom': expected a plain frame id (no '/')"), std::string::npos)
      << r.err;
  ros::param::set("/bad_frame/odom_frame", 3);
  r = startNode("lm_sim", "bad_frame");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("parameter '~odom_frame': expected a string"), std::string::npos) << r.err;
}

TEST(NodeParams, SimRefusesABadWorldFile)
{
  ros::param::set("/bad_world/world_file", std::string(LM_NAV_CONFIG_DIR) + "/no_such_world.yaml");
  const NodeRun r = startNode("lm_sim", "bad_world");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("no_such_world.yaml: cannot open the file"), std::string::npos) << r.err;
}

TEST(NodeParams, SimRefusesAnOutFileItCouldNotWriteAtTheEnd)
{
  ros::param::set("/bad_out/world_file", std::string(LM_NAV_CONFIG_DIR) + "/worlds/default.yaml");
  ros::param::set("/bad_out/out", std::string("/no_such_folder/trial.csv"));
  NodeRun r = startNode("lm_sim", "bad_out");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("parameter '~out' = '/no_such_folder/trial.csv': the folder '/no_such_folder' does not exist"),
            std::string::npos)
      << r.err;
  ros::param::set("/bad_out/out", ::testing::TempDir());
  r = startNode("lm_sim", "bad_out");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("parameter '~out' = '" + ::testing::TempDir() + "': is a folder, not a file"), std::string::npos)
      << r.err;
}

TEST(NodeParams, BatchRefusesAnOutFolderInAMissingFolderBeforeItsTrials)
{
  ros::param::set("/bad_batch/paper", std::string(LM_NAV_CONFIG_DIR) + "/../test/fixtures/no_paper.csv");
  ros::param::set("/bad_batch/out", std::string("/no_such_folder/batch"));
  const NodeRun r = startNode("lm_batch", "bad_batch");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("parameter '~out' = '/no_such_folder/batch': the folder '/no_such_folder' does not exist"),
            std::string::npos)
      << r.err;
}

TEST(NodeParams, ScoutRefusesAnUnknownCut)
{
  ros::param::set("/bad_scout/cut", std::string("sideways"));
  const NodeRun r = startNode("lm_scout", "bad_scout");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("parameter '~cut' = 'sideways': expected furthest or nearest"), std::string::npos) << r.err;
}

TEST(NodeParams, RobotsRefuseAColourNoRouteCanCarry)
{
  ros::param::set("/bad_colour_scout/target_colour", std::string("dark red"));
  NodeRun r = startNode("lm_scout", "bad_colour_scout");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("parameter '~target_colour': colour 'dark red' has byte 0x20 at 4 (only '!'..'~' except ',' "
                       "are allowed)"),
            std::string::npos)
      << r.err;
  ros::param::set("/bad_colour_follower/nest_colour", std::string(""));
  r = startNode("lm_follower", "bad_colour_follower");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("parameter '~nest_colour': colour '' is empty"), std::string::npos) << r.err;
}

TEST(NodeParams, FollowerRefusesAnUnknownRouteSource)
{
  ros::param::set("/bad_follower/route_source", std::string("pigeon"));
  const NodeRun r = startNode("lm_follower", "bad_follower");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("parameter '~route_source' = 'pigeon': expected topic or store"), std::string::npos) << r.err;
}

TEST(NodeParams, StoreRefusesATopicItDoesNotListenOn)
{
  ros::param::set("/bad_store/directory", ::testing::TempDir() + "lm_nav_bad_store_" + std::to_string(getpid()));
  ros::param::set("/bad_store/listen", std::vector<std::string>{"routes", "pigeons"});
  const NodeRun r = startNode("lm_route_store", "bad_store");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("parameter '~listen' item 1 = 'pigeons': expected routes or routes_compact"), std::string::npos)
      << r.err;
}

TEST(NodeParams, ColonyRefusesEachBadParameterByName)
{
  ros::param::set("/bad_colony/policy", std::string("oldest"));
  NodeRun r = startNode("lm_colony_sim", "bad_colony");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("parameter '~policy' = 'oldest': expected newest, shortest or least_used"), std::string::npos)
      << r.err;
  ros::param::set("/bad_colony2/world", std::string("sources=0"));
  r = startNode("lm_colony_sim", "bad_colony2");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("parameter '~world' = 0: must have sources >= 1"), std::string::npos) << r.err;
  ros::param::set("/bad_colony3/ticks", 0);
  r = startNode("lm_colony_sim", "bad_colony3");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("parameter 'ticks' = 0: must be in 1..1000000 (the limit)"), std::string::npos) << r.err;
  ros::param::set("/bad_colony5/link_rate", -1);
  r = startNode("lm_colony_sim", "bad_colony5");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("parameter 'link_rate' = -1: must be in 0..1000 (0: a transfer takes no time)"),
            std::string::npos)
      << r.err;
  ros::param::set("/bad_colony4/foragers", std::string("eight"));
  r = startNode("lm_colony_sim", "bad_colony4");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("parameter '~foragers': expected an integer, got a string"), std::string::npos) << r.err;
}

TEST(NodeParams, FollowerRefusesInconsistentRanges)
{
  ros::param::set("/bad_ranges/walk_run_min", 9);
  ros::param::set("/bad_ranges/walk_run_max", 3);
  const NodeRun r = startNode("lm_follower", "bad_ranges");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("parameter 'walk_run_max' = 3: must be >= walk_run_min (9)"), std::string::npos) << r.err;
}
TEST(NodeParams, ScoutRefusesAParameterOfTheWrongType)
{
  ros::param::set("/typed_scout/homing", std::string("maybe"));
  NodeRun r = startNode("lm_scout", "typed_scout");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("parameter '~homing': expected a boolean, got a string"), std::string::npos) << r.err;
  ros::param::set("/typed_follower/max_ticks", 12.5);
  r = startNode("lm_follower", "typed_follower");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("parameter '~max_ticks': expected an integer, got a number"), std::string::npos) << r.err;
}

TEST(NodeParams, ANodesOwnParameterOfTheWrongTypeIsRefusedNotReplacedByItsDefault)
{
  // Each node's own keys go through the same typed readers as the trial's: a string where a
  // boolean or a number is wanted stops the node, where a plain NodeHandle::param took the default.
  ros::param::set("/typed_sim/world_file", std::string(LM_NAV_CONFIG_DIR) + "/worlds/default.yaml");
  ros::param::set("/typed_sim/exit_when_over", std::string("no"));
  NodeRun r = startNode("lm_sim", "typed_sim");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("parameter '~exit_when_over': expected a boolean, got a string"), std::string::npos) << r.err;
  ros::param::set("/typed_wait/route_timeout", std::string("5"));
  r = startNode("lm_follower", "typed_wait");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("parameter '~route_timeout': expected a number, got a string"), std::string::npos) << r.err;
  ros::param::set("/typed_store/directory", 7);
  r = startNode("lm_route_store", "typed_store");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("parameter '~directory': expected a string, got an integer"), std::string::npos) << r.err;
}

TEST(NodeParams, FollowerRefusesAFractionalSeed)
{
  ros::param::set("/seed_follower/seed", 1.5);
  const NodeRun r = startNode("lm_follower", "seed_follower");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("parameter '~seed': expected an integer"), std::string::npos) << r.err;
}
TEST(NodeParams, ASeedBeyondAnXmlRpcIntegerComesAsItsDigits)
{
  const ros::NodeHandle pnh("/seed_text");
  EXPECT_EQ(lm_nav::readSeed(pnh), 1u);  // not set
  ros::param::set("/seed_text/seed", 7);
  EXPECT_EQ(lm_nav::readSeed(pnh), 7u);
  ros::param::set("/seed_text/seed", std::string("18446744073709551615"));
  EXPECT_EQ(lm_nav::readSeed(pnh), 18446744073709551615ull);
  ros::param::set("/seed_text/world_seed", std::string("4294967296"));
  EXPECT_EQ(lm_nav::readSeed(pnh, "world_seed"), 4294967296ull);
  for (const std::string bad : {"18446744073709551616", "-1", "0x10", " 5", "5 ", "", "1e3"})
  {
    ros::param::set("/seed_text/seed", bad);
    try
    {
      lm_nav::readSeed(pnh);
      ADD_FAILURE() << "'" << bad << "' was taken";
    }
    catch (const std::invalid_argument& e)
    {
      EXPECT_EQ(std::string(e.what()),
                "parameter '~seed' = '" + bad + "': expected a decimal integer in 0..18446744073709551615");
    }
  }
  // A node given a bad one stops at start, naming it.
  ros::param::set("/text_seed_follower/seed", std::string("twelve"));
  const NodeRun r = startNode("lm_follower", "text_seed_follower");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("parameter '~seed' = 'twelve': expected a decimal integer"), std::string::npos) << r.err;
}

TEST(NodeParams, UnknownPrivateKeysAreWarnedAboutByName)
{
  ros::param::set("/unknown_scout/cutt", std::string("nearest"));
  ros::param::set("/unknown_scout/deep/colour", std::string("red"));
  ros::param::set("/unknown_scout/homing", std::string("maybe"));  // stops it once the warnings are out
  const NodeRun r = startNode("lm_scout", "unknown_scout");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("/unknown_scout: unknown parameter '~cutt' ignored"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("/unknown_scout: unknown parameter '~deep' ignored"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("'~homing' ignored"), std::string::npos) << r.err;
}

TEST(NodeParams, SimRefusesRobotsGivenAsAString)
{
  ros::param::set("/string_robots/world_file", std::string(LM_NAV_CONFIG_DIR) + "/worlds/default.yaml");
  ros::param::set("/string_robots/robots", std::string("[scout]"));
  const NodeRun r = startNode("lm_sim", "string_robots");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("parameter '~robots': expected a list of names"), std::string::npos) << r.err;
}

/// Starts lm_sim with ~robots = `robots` and expects it to stop naming item `message`.
void expectRobotsRefused(const std::string& node, const std::vector<std::string>& robots, const std::string& message)
{
  ros::param::set("/" + node + "/world_file", std::string(LM_NAV_CONFIG_DIR) + "/worlds/default.yaml");
  ros::param::set("/" + node + "/robots", robots);
  const NodeRun r = startNode("lm_sim", node);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
}

TEST(NodeParams, SimRefusesAnUnknownRole)
{
  expectRobotsRefused("bad_role", {"scout", "pilot:captain"},
                      "parameter '~robots' item 1 = 'pilot:captain': role 'captain' is neither 'scout' nor 'follower'");
}

TEST(NodeParams, SimRefusesAFollowerOfNoListedScout)
{
  expectRobotsRefused("unlisted_scout", {"scout", "f:follower:scout9"},
                      "parameter '~robots' item 1 = 'f:follower:scout9': 'scout9' is not a scout in the list");
}

TEST(NodeParams, SimRefusesAFollowerThatDoesNotNameOneOfTwoScouts)
{
  expectRobotsRefused("two_scouts", {"scout", "scout2:scout", "follower"},
                      "parameter '~robots' item 2 = 'follower': there are 2 scouts: name the one it follows "
                      "(name:follower:scout)");
}

TEST(NodeParams, SimRefusesARobotListedTwice)
{
  expectRobotsRefused("twice", {"scout", "scout:follower"},
                      "parameter '~robots' item 1 = 'scout:follower': robot 'scout' is listed twice");
}

TEST(NodeParams, SimRefusesAnEntryOfFourParts)
{
  expectRobotsRefused("four_parts", {"a:follower:scout:x", "scout"},
                      "parameter '~robots' item 0 = 'a:follower:scout:x': expected name, name:role or "
                      "name:follower:scout");
}
TEST(NodeParams, PerceptionNeedsExactlyOnePaletteSource)
{
  const NodeRun none = startNode("lm_perception", "no_palette");
  EXPECT_EQ(none.status, 1);
  EXPECT_NE(none.err.find("set one of '~palette' (a palette file) and '~world_file' (a world, whose palette the "
                          "simulator draws)"),
            std::string::npos)
      << none.err;
  ros::param::set("/two_palettes/palette", std::string(LM_NAV_CONFIG_DIR) + "/palettes/example_camera.yaml");
  ros::param::set("/two_palettes/world_file", std::string(LM_NAV_CONFIG_DIR) + "/worlds/default.yaml");
  const NodeRun two = startNode("lm_perception", "two_palettes");
  EXPECT_EQ(two.status, 1);
  EXPECT_NE(two.err.find("set one of '~palette'"), std::string::npos) << two.err;
}

TEST(NodeParams, PerceptionRefusesABadPaletteFileNamingItsField)
{
  const std::string file = ::testing::TempDir() + "lm_nav_bad_palette_" + std::to_string(getpid()) + ".yaml";
  std::ofstream(file) << "landmarks: [{name: 'lm,a', rgb: [255, 0, 0]}]\nobjects: []\n";
  ros::param::set("/bad_palette/palette", file);
  const NodeRun r = startNode("lm_perception", "bad_palette");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("parameter '~palette': " + file +
                       ": field 'landmarks[0].name': colour 'lm,a' has byte 0x2c at 2 (only '!'..'~' except ',' are "
                       "allowed)"),
            std::string::npos)
      << r.err;
  ros::param::set("/bad_width/world_file", std::string(LM_NAV_CONFIG_DIR) + "/worlds/default.yaml");
  ros::param::set("/bad_width/image_width", 0);
  const NodeRun w = startNode("lm_perception", "bad_width");
  EXPECT_EQ(w.status, 1);
  EXPECT_NE(w.err.find("image_width"), std::string::npos) << w.err;
}

TEST(NodeParams, SimRefusesImagesWithoutTheCameraAndRobotsWithoutLandmarks)
{
  ros::param::set("/images_sim/world_file", std::string(LM_NAV_CONFIG_DIR) + "/worlds/default.yaml");
  ros::param::set("/images_sim/publish_images", true);
  const NodeRun r = startNode("lm_sim", "images_sim");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("parameter '~publish_images': needs sensing: camera"), std::string::npos) << r.err;
  ros::param::set("/blind_sim/world_file", std::string(LM_NAV_CONFIG_DIR) + "/worlds/default.yaml");
  ros::param::set("/blind_sim/publish_landmarks", false);
  const NodeRun b = startNode("lm_sim", "blind_sim");
  EXPECT_EQ(b.status, 1);
  EXPECT_NE(b.err.find("parameter '~publish_landmarks' = false: needs ~publish_images"), std::string::npos) << b.err;
  ros::param::set("/bad_source/landmarks_from", 3);
  const NodeRun s = startNode("lm_scout", "bad_source");
  EXPECT_EQ(s.status, 1);
  EXPECT_NE(s.err.find("parameter '~landmarks_from': expected a topic name (a string)"), std::string::npos) << s.err;
}

// A nodelet with a bad parameter is not loaded: its loader ends with an error (so a required loader
// ends the launch) and the manager, which keeps running, logs why.
TEST(NodeParams, ANodeletWithABadParameterIsRefusedByItsManager)
{
  const std::string log = ::testing::TempDir() + "lm_nav_manager_" + std::to_string(getpid()) + ".err";
  ASSERT_EQ(
      std::system(("(timeout 30 rosrun nodelet nodelet manager __name:=params_manager > /dev/null 2> '" + log + "' &)")
                      .c_str()),
      0);
  ros::param::set("/bad_nodelet/seed", -3);
  // The loader waits for the manager's load service by itself.
  const int rc = std::system(
      "timeout 20 rosrun nodelet nodelet load lm_nav/Scout /params_manager __name:=bad_nodelet "
      "> /dev/null 2>&1");
  std::system("rosnode kill /params_manager > /dev/null 2>&1");
  EXPECT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) != 0 && WEXITSTATUS(rc) != 124) << rc;
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_NE(ss.str().find("/bad_nodelet: parameter '~seed' = -3: must be >= 0"), std::string::npos) << ss.str();
}
}  // namespace

int main(int argc, char** argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "node_params_test");
  ros::NodeHandle nh;  // connects to the master, so the parameters can be set
  return RUN_ALL_TESTS();
}
