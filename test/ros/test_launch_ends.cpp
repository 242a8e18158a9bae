// Runs inside launch_ends.test: starts whole launches as a user would (against the test's master),
// with a timeout that turns a launch that never ends into a failure.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <dirent.h>
#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "ros_test_util.h"

namespace
{
using lm_nav::test::KeptRunning;
using lm_nav::test::run;
using lm_nav::test::runUntilLogged;
using lm_nav::test::slurp;

std::string tempDir(const std::string& name)
{
  const std::string dir = ::testing::TempDir() + "lm_nav_" + name + "_" + std::to_string(getpid());
  run("rm -rf '" + dir + "'");
  mkdir(dir.c_str(), 0755);
  return dir;
}

const std::string kBin = LM_NAV_BIN_DIR;
const std::string kWorld = std::string(LM_NAV_CONFIG_DIR) + "/worlds/default.yaml";

TEST(LaunchEnds, ExperimentEndsAndWritesTheHeadlessTrialsCsv)
{
  const std::string dir = tempDir("experiment_ends");
  const int rc = run("timeout 120 roslaunch lm_nav experiment.launch seed:=1 out:=" + dir +
                     "/ros.csv store_directory:=" + dir + "/routes > " + dir + "/launch.log 2>&1");
  ASSERT_EQ(rc, 0) << "124 is the timeout: the launch did not end\n" << slurp(dir + "/launch.log");
  ASSERT_LE(run("'" + kBin + "/lm_trial' --world '" + kWorld + "' --seed 1 --csv " + dir + "/headless.csv > /dev/null"),
            1);
  const std::string ros_csv = slurp(dir + "/ros.csv");
  EXPECT_NE(ros_csv.find("\ntrial,1,route,1,"), std::string::npos) << ros_csv;
  EXPECT_EQ(ros_csv, slurp(dir + "/headless.csv"));

  // The store kept the route; a fresh follower repeats it from the bag and that launch ends too.
  DIR* d = opendir((dir + "/routes").c_str());
  ASSERT_NE(d, nullptr);
  std::string bag;
  while (dirent* e = readdir(d))
  {
    const std::string name = e->d_name;
    if (name.size() > 4 && name.compare(name.size() - 4, 4, ".bag") == 0)
      bag = dir + "/routes/" + name;
  }
  closedir(d);
  ASSERT_FALSE(bag.empty()) << "the store wrote no route";
  const int replay = run("timeout 120 roslaunch lm_nav replay.launch bag:=" + bag + " homing:=true out:=" + dir +
                         "/replay.csv > " + dir + "/replay.log 2>&1");
  ASSERT_EQ(replay, 0) << slurp(dir + "/replay.log");
  const std::string replay_csv = slurp(dir + "/replay.csv");
  EXPECT_NE(replay_csv.find("\ntrial,1,route,0,0,0,0,"), std::string::npos) << replay_csv;

  // A bag without the route's topic: the follower says within seconds which topics it waits on.
  const KeptRunning silent =
      runUntilLogged("roslaunch lm_nav replay.launch bag:=" + bag + " topic:=no_such_topic route_timeout:=1",
                     dir + "/silent.log", {"no route on /replayed_route or /follower/route_compact after 1 s"}, 60);
  EXPECT_TRUE(silent.all_logged) << silent.log;
  EXPECT_TRUE(silent.still_running) << "the follower must keep waiting\n" << silent.log;
}

/// The number after `before` in `text` (the first occurrence), or -1.
long numberAfter(const std::string& text, const std::string& before)
{
  const size_t at = text.find(before);
  return at == std::string::npos ? -1 : std::atol(text.c_str() + at + before.size());
}

TEST(LaunchEnds, TwoScoutsAndTwoFollowersShareOneWorld)
{
  const std::string dir = tempDir("robots");
  const int rc = run("timeout 120 roslaunch lm_nav robots.launch seed:=9 out:=" + dir +
                     "/ros.csv store_directory:=" + dir + "/routes > " + dir + "/launch.log 2>&1");
  const std::string log = slurp(dir + "/launch.log");
  ASSERT_EQ(rc, 0) << "124 is the timeout: the launch did not end\n" << log;
  // Both scouts' routes acknowledged by the store, under ids of their own, in two files.
  EXPECT_NE(log.find("lm_scout: route '/scout/scout_controller/seed_9/"), std::string::npos) << log;
  EXPECT_NE(log.find("lm_scout: route '/scout2/scout_controller/seed_9/"), std::string::npos) << log;
  EXPECT_EQ(slurp(dir + "/routes/route_0001.bag").empty(), false);
  EXPECT_EQ(slurp(dir + "/routes/route_0002.bag").empty(), false);
  // One tick counter: both scouts start at tick 1, and each follower joins the tick after its own
  // scout's find (a scout's find at step N is world tick N + 1).
  EXPECT_EQ(numberAfter(log, "lm_sim: scout spawned at home (8, 10) at tick "), 1) << log;
  EXPECT_EQ(numberAfter(log, "lm_sim: scout2 spawned at home (8, 10) at tick "), 1) << log;
  const long found1 = numberAfter(log, "lm_sim: scout: event 'found' after ");
  const long found2 = numberAfter(log, "lm_sim: scout2: event 'found' after ");
  ASSERT_GT(found1, 0) << log;
  ASSERT_GT(found2, 0) << log;
  ASSERT_NE(found1, found2) << "the scouts walked alike: their streams are not their own";
  EXPECT_EQ(numberAfter(log, "lm_sim: follower spawned at home (8, 10) at tick "), found1 + 2) << log;
  EXPECT_EQ(numberAfter(log, "lm_sim: follower2 spawned at home (8, 10) at tick "), found2 + 2) << log;
  // Each stored route's length in records is what one follower followed.
  size_t at = 0;
  for (int k = 0; k < 2; ++k)
  {
    at = log.find("lm_route_store: stored '", at + 1);
    ASSERT_NE(at, std::string::npos) << k << "\n" << log;
    const long records = numberAfter(log.substr(at), "' (");
    ASSERT_GT(records, 0) << log;
    EXPECT_NE(log.find("following a route of " + std::to_string(records) + " records"), std::string::npos) << log;
  }
  const std::string ros_csv = slurp(dir + "/ros.csv");
  EXPECT_NE(ros_csv.find("\ntrial,9,route,1,"), std::string::npos) << ros_csv;
  EXPECT_EQ(std::count(ros_csv.begin(), ros_csv.end(), '\n'), 3) << "a header and one row per follower\n" << ros_csv;
}

TEST(LaunchEnds, RosrunFindsTheToolsWithoutAFileSystemLoop)
{
  const std::string dir = tempDir("rosrun");
  ASSERT_EQ(run("rosrun lm_nav lm_trial --help > " + dir + "/out.log 2> " + dir + "/err.log"), 0)
      << slurp(dir + "/err.log");
  EXPECT_NE(slurp(dir + "/out.log").find("usage: lm_trial"), std::string::npos);
  EXPECT_EQ(slurp(dir + "/err.log"), "") << "rosrun walks the package: nothing in it may lead back into itself";
}

TEST(LaunchEnds, AControllerSetUpForAnotherRobotIsRefusedByName)
{
  const std::string dir = tempDir("wrong_robots");
  // The simulator keeps running: a refused message is logged, not fatal.
  const KeptRunning r = runUntilLogged(
      "roslaunch '" + std::string(LM_NAV_TEST_DIR) + "/config/wrong_robots.launch'", dir + "/launch.log",
      {"lm_sim: scout: hello refused (the robot stays unspawned): its controller's ~robot_index is 2, and it is "
       "scout 0 in ~robots (counted from 0 among the scouts, in list order): set that controller's ~robot_index to 0",
       "lm_sim: follower: hello refused (the robot stays unspawned): it is a follower in ~robots, and its controller "
       "is a scout"},
      60);
  const std::string& log = r.log;
  EXPECT_TRUE(r.all_logged) << log;
  EXPECT_TRUE(r.still_running) << log;
  EXPECT_EQ(log.find("spawned at home"), std::string::npos) << log;
}

TEST(LaunchEnds, AFailedNodeEndsTheLaunchAndLmLaunchSaysSo)
{
  const std::string dir = tempDir("failed_node");
  // A bad parameter stops the nodes at start; the launch must end, and not with status 0.
  const int rc = run("timeout 120 '" + std::string(LM_NAV_SCRIPTS_DIR) +
                     "/lm_launch' lm_nav experiment.launch extra_params:=" + std::string(LM_NAV_TEST_DIR) +
                     "/config/bad_cut.yaml > " + dir + "/launch.log 2>&1");
  const std::string log = slurp(dir + "/launch.log");
  EXPECT_EQ(rc, 1) << log;
  EXPECT_NE(log.find("parameter '~cut' = 'sideways'"), std::string::npos) << log;
  EXPECT_NE(log.find("ended with status 1"), std::string::npos) << log;
}
}  // namespace

int main(int argc, char** argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "launch_ends_test");
  return RUN_ALL_TESTS();
}
