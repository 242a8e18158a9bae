// Runs inside launch_ends.test: starts whole launches as a user would (against the test's master),
// with a timeout that turns a launch that never ends into a failure.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <dirent.h>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace
{
int run(const std::string& cmd)
{
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string slurp(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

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
  const int silent = run("timeout 6 roslaunch lm_nav replay.launch bag:=" + bag +
                         " topic:=no_such_topic route_timeout:=1 > " + dir + "/silent.log 2>&1");
  const std::string silent_log = slurp(dir + "/silent.log");
  EXPECT_EQ(silent, 124) << "the follower must keep waiting\n" << silent_log;
  EXPECT_NE(silent_log.find("no route on /replayed_route or /follower/route_compact after 1 s"), std::string::npos)
      << silent_log;
}

TEST(LaunchEnds, RosrunFindsTheToolsWithoutAFileSystemLoop)
{
  const std::string dir = tempDir("rosrun");
  ASSERT_EQ(run("rosrun lm_nav lm_trial --help > " + dir + "/out.log 2> " + dir + "/err.log"), 0)
      << slurp(dir + "/err.log");
  EXPECT_NE(slurp(dir + "/out.log").find("usage: lm_trial"), std::string::npos);
  EXPECT_EQ(slurp(dir + "/err.log"), "") << "rosrun walks the package: nothing in it may lead back into itself";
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
