// Runs inside launch_ends.test: starts whole launches as a user would (against the test's master),
// with a timeout that turns a launch that never ends into a failure.
#include <gtest/gtest.h>
#include <nav_msgs/Path.h>
#include <ros/master.h>
#include <ros/ros.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <rosgraph_msgs/Clock.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <tf2_msgs/TFMessage.h>
#include <visualization_msgs/MarkerArray.h>

#include <dirent.h>
#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "lm_nav/ColonyDelivery.h"
#include "lm_nav/ColonyResult.h"
#include "lm_nav/Command.h"
#include "lm_nav/Observation.h"
#include "lm_nav/RobotStatus.h"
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

  // A bag without the route's topic: the follower says within seconds which topics it waits on,
  // and gives up after route_give_up seconds; the launch ends, and lm_launch says it failed.
  const int silent =
      run("timeout 90 '" + std::string(LM_NAV_SCRIPTS_DIR) + "/lm_launch' lm_nav replay.launch bag:=" + bag +
          " topic:=no_such_topic route_timeout:=1 route_give_up:=4 > " + dir + "/silent.log 2>&1");
  const std::string silent_log = slurp(dir + "/silent.log");
  EXPECT_NE(silent, 0) << silent_log;
  EXPECT_NE(silent, 124) << "the launch did not end\n" << silent_log;
  EXPECT_NE(silent_log.find("no route on /replayed_route or /follower/route_compact after 1 s of wall time"),
            std::string::npos)
      << silent_log;
  EXPECT_NE(silent_log.find("lm_follower: giving up after 4 s of wall time without a route (~route_give_up)"),
            std::string::npos)
      << silent_log;
}

/// What an earlier launch leaves on the master must not change or hang a later one: every node
/// clears its private parameters (clear_params), in any order of the package's launches.
TEST(LaunchEnds, LaunchesOneAfterAnotherOnOneMasterLeaveNothingBehind)
{
  const std::string dir = tempDir("back_to_back");
  auto launch = [&](const std::string& args, const std::string& log)
  { return run("timeout 120 roslaunch lm_nav " + args + " > " + dir + "/" + log + " 2>&1"); };
  // table3.launch leaves scout_controller/wait_for_trial: true, which hung experiment.launch.
  ASSERT_EQ(launch("table3.launch trials:=1 headless:=false out:=" + dir + "/table3", "table3.log"), 0)
      << slurp(dir + "/table3.log");
  ASSERT_EQ(launch("experiment.launch seed:=1 out:=" + dir + "/after_table3.csv store_directory:=" + dir + "/routes",
                   "experiment.log"),
            0)
      << "124 is the timeout: the launch hung\n"
      << slurp(dir + "/experiment.log");
  // record:=true leaves lm_sim/wait_for: [record], which hung replay.launch.
  ASSERT_EQ(
      launch("experiment.launch seed:=1 record:=true bag:=" + dir + "/all.bag store_directory:=" + dir + "/routes",
             "record.log"),
      0)
      << slurp(dir + "/record.log");
  ASSERT_EQ(launch("experiment.launch seed:=1 store_directory:=" + dir + "/routes", "plain.log"), 0)
      << slurp(dir + "/plain.log");
  // An out:= of one launch is not the next one's: table3.launch must leave it as it was.
  const std::string written = slurp(dir + "/after_table3.csv");
  ASSERT_FALSE(written.empty());
  ASSERT_EQ(launch("table3.launch trials:=1 headless:=false out:=" + dir + "/table3_again", "table3_again.log"), 0)
      << slurp(dir + "/table3_again.log");
  EXPECT_EQ(slurp(dir + "/after_table3.csv"), written);
  // A bad ~out stops its own launch only (lm_launch: roslaunch's own status is 0 either way).
  EXPECT_NE(run("timeout 120 '" + std::string(LM_NAV_SCRIPTS_DIR) +
                "/lm_launch' lm_nav experiment.launch seed:=1 out:=/no_such_folder/x.csv store_directory:=" + dir +
                "/routes > " + dir + "/bad_out.log 2>&1"),
            0);
  EXPECT_NE(slurp(dir + "/bad_out.log").find("parameter '~out' = '/no_such_folder/x.csv'"), std::string::npos)
      << slurp(dir + "/bad_out.log");
  EXPECT_EQ(launch("experiment.launch seed:=1 store_directory:=" + dir + "/routes", "after_bad.log"), 0)
      << slurp(dir + "/after_bad.log");
  // A route's id is its seed and its content: four runs of seed 1 stored one route, and the later
  // runs' store calls were answered as the same route.
  int bags = 0;
  if (DIR* d = opendir((dir + "/routes").c_str()))
  {
    while (dirent* e = readdir(d))
      bags += std::string(e->d_name).find(".bag") != std::string::npos;
    closedir(d);
  }
  EXPECT_EQ(bags, 1);
  EXPECT_NE(slurp(dir + "/plain.log").find("stored (it was already)"), std::string::npos) << slurp(dir + "/plain.log");
}

/// A normal run through lm_launch prints a screen, not roslaunch's summary of every parameter, and
/// says at the end how every node ended.
TEST(LaunchEnds, ANormalRunThroughLmLaunchPrintsAScreen)
{
  const std::string dir = tempDir("screen");
  ASSERT_EQ(run("timeout 120 '" + std::string(LM_NAV_SCRIPTS_DIR) + "/lm_launch' lm_nav experiment.launch seed:=1 " +
                "store_directory:=" + dir + "/routes > " + dir + "/out.log 2>&1"),
            0)
      << slurp(dir + "/out.log");
  const std::string out = slurp(dir + "/out.log");
  EXPECT_EQ(out.find("PARAMETERS"), std::string::npos) << out;
  EXPECT_LT(std::count(out.begin(), out.end(), '\n'), 60) << out;
  EXPECT_NE(out.find("lm_launch: the launch ended; every node ended with status 0"), std::string::npos) << out;
}

/// What lm_launch cannot run it refuses in one line on standard error, without a traceback:
/// status 2 when the launch cannot be read, 1 when a node cannot be started (and it does not wait).
TEST(LaunchEnds, LmLaunchRefusesWhatItCannotRunInOneLine)
{
  const std::string dir = tempDir("lm_launch_refuses");
  std::ofstream(dir + "/bytes.launch") << std::string("\x01\xff<launch\x00 junk", 18);
  std::ofstream(dir + "/no_pkg.launch") << "<launch><node name=\"a\" pkg=\"no_such_package\" type=\"x\"/></launch>";
  std::ofstream(dir + "/find.launch") << "<launch><arg name=\"w\" default=\"$(find no_such_package)/x\"/></launch>";
  const std::string tool = "timeout 60 '" + std::string(LM_NAV_SCRIPTS_DIR) + "/lm_launch' ";
  struct Case
  {
    std::string args;
    int status;
    std::string first_line;
  };
  const Case cases[] = {
      {"", 2, "lm_launch: missing the launch: PACKAGE FILE.launch [ARG:=VALUE ...] or FILE.launch"},
      {"--frob", 2, "lm_launch: unknown option '--frob' (lm_launch takes none but --help)"},
      {"no_such_package x.launch", 2,
       "lm_launch: [x.launch] is neither a launch file in package [no_such_package] nor is [no_such_package] a "
       "launch file name"},
      {"lm_nav experiment.launch no_such_arg:=1", 2,
       "lm_launch: the launch declares no argument 'no_such_arg' (it has: "},
      {dir + "/bytes.launch", 2, "lm_launch: Invalid roslaunch XML syntax: "},
      {dir + "/find.launch", 2, "lm_launch: The following package was not found in "},
      {dir + "/no_pkg.launch", 1, ""},
  };
  for (const Case& c : cases)
  {
    const int rc = run(tool + c.args + " > " + dir + "/out.log 2> " + dir + "/err.log");
    const std::string err = slurp(dir + "/err.log");
    EXPECT_EQ(rc, c.status) << c.args << "\n" << err;
    EXPECT_EQ(err.find("Traceback"), std::string::npos) << c.args << "\n" << err;
    if (c.status == 2)
    {
      EXPECT_EQ(err.compare(0, c.first_line.size(), c.first_line), 0) << c.args << "\n" << err;
      EXPECT_EQ(slurp(dir + "/out.log"), "") << c.args;
    }
    else
    {
      EXPECT_NE(err.find("lm_launch: a could not be started"), std::string::npos) << err;
    }
  }
}

/// A user looks at the graph from the command line: one message of every topic type comes out of
/// rostopic echo, and every service answers rosservice call (the set-up installs the Python
/// message packages they need).
TEST(LaunchEnds, EveryTopicAndServiceWorksFromTheCommandLine)
{
  const std::string dir = tempDir("command_line");
  const std::string log = dir + "/launch.log";
  lm_nav::test::Background launch(
      "roslaunch lm_nav experiment.launch camera:=true wait_for_start:=true exit_when_over:=false step_delay:=0.02 "
      "store_directory:=" +
          dir + "/routes",
      log);
  ASSERT_EQ(run("timeout 60 bash -c 'until rosservice list 2>/dev/null | grep -q /lm_sim/start; do sleep 0.5; done'"),
            0)
      << slurp(log);
  auto call = [&](const std::string& service, const std::string& request, const std::string& expect)
  {
    const std::string out = dir + "/call" + std::to_string(std::hash<std::string>()(service + request)) + ".txt";
    const int rc = run("timeout 30 rosservice call " + service + " \"" + request + "\" > '" + out + "' 2>&1");
    EXPECT_EQ(rc, 0) << service << "\n" << slurp(out);
    EXPECT_NE(slurp(out).find(expect), std::string::npos) << service << "\n" << slurp(out);
  };
  auto echo = [&](const std::string& topic, const std::string& expect, int seconds)
  {
    const std::string out = dir + "/echo" + std::to_string(std::hash<std::string>()(topic)) + ".txt";
    const int rc =
        run("timeout " + std::to_string(seconds) + " rostopic echo -n 1 --noarr " + topic + " > '" + out + "' 2>&1");
    EXPECT_EQ(rc, 0) << topic << " (124 is the timeout)\n" << slurp(out);
    EXPECT_NE(slurp(out).find(expect), std::string::npos) << topic << "\n" << slurp(out);
  };
  call("/lm_sim/start", "{}", "success: True");
  // As roswtf checks it: no subscription of the launch waits on a topic nobody publishes.
  XmlRpc::XmlRpcValue request, response, state;
  request[0] = ros::this_node::getName();
  ASSERT_TRUE(ros::master::execute("getSystemState", request, response, state, false));
  std::set<std::string> published;
  for (int k = 0; k < state[0].size(); ++k)
    published.insert(static_cast<std::string>(state[0][k][0]));
  for (int k = 0; k < state[1].size(); ++k)
  {
    const std::string topic = static_cast<std::string>(state[1][k][0]);
    EXPECT_EQ(published.count(topic), 1u) << topic << " is subscribed and has no publisher";
  }
  // While the trial runs.
  echo("/clock", "clock:", 20);
  echo("/tf", "transforms", 20);
  echo("/scout/odom", "pose:", 20);
  echo("/scout/observation", "tick:", 20);
  echo("/scout/status", "robot: \"scout\"", 20);
  echo("/scout/command", "action:", 20);
  echo("/scout/path", "frame_id: \"map\"", 30);
  echo("/scout/camera/image_raw", "encoding: \"rgb8\"", 20);
  echo("/scout/camera/camera_info", "distortion_model: \"cylindrical\"", 20);
  echo("/scout/camera/landmarks", "tick: 0", 20);
  echo("/map", "info:", 20);
  echo("/landmarks", "markers", 20);
  // Latched, once there is a route and once the trial is over.
  echo("/scout/route", "target_colour: \"food\"", 120);
  echo("/scout/route_compact", "data", 20);
  echo("/result", "scout_found: True", 180);
  call("/get_route", "{id: '', reversed: false}", "found: True");
  call("/store_route", "{route: {id: ''}}", "stored: False");
  call("/lm_sim/load_world", "{world_file: '" + kWorld + "'}", "success: True");
  call("/lm_sim/reset", "{seed: 3}", "success: True");
  echo("/trial", "seed: 3", 20);
  launch.stop();
}

/// Each launch resolves with each of its switches (roslaunch checks substitutions only when it
/// reads the file: a bad one in an optional node fails only for the users who turn it on).
TEST(LaunchEnds, EveryLaunchResolvesWithEachOfItsSwitches)
{
  const std::string dir = tempDir("resolve");
  for (const std::string args :
       {"experiment.launch", "experiment.launch rviz:=true", "experiment.launch camera:=true rviz:=true record:=true",
        "robots.launch", "table3.launch out:=/tmp", "table3.launch out:=/tmp nodelets:=true",
        "replay.launch bag:=/tmp/x.bag", "camera.launch image:=/camera/image", "colony.launch",
        "colony.launch record:=true", "colony.launch rviz:=true record:=true"})
  {
    EXPECT_EQ(run("roslaunch --nodes lm_nav " + args + " > " + dir + "/nodes.txt 2>&1"), 0)
        << args << "\n"
        << slurp(dir + "/nodes.txt");
  }
  ASSERT_EQ(run("roslaunch --args /rviz lm_nav experiment.launch rviz:=true camera:=true > " + dir + "/rviz.txt 2>&1"),
            0);
  EXPECT_NE(slurp(dir + "/rviz.txt").find("config/lm_nav_camera.rviz"), std::string::npos) << slurp(dir + "/rviz.txt");
  ASSERT_EQ(run("roslaunch --args /rviz lm_nav colony.launch rviz:=true > " + dir + "/colony_rviz.txt 2>&1"), 0);
  EXPECT_NE(slurp(dir + "/colony_rviz.txt").find("config/lm_nav_colony.rviz"), std::string::npos)
      << slurp(dir + "/colony_rviz.txt");
}

/// colony.launch ends by itself, and its bag holds every tick's frames and every delivery.
TEST(LaunchEnds, TheColonyEndsAndItsBagHoldsEveryTick)
{
  const std::string dir = tempDir("colony");
  ASSERT_EQ(run("timeout 120 roslaunch lm_nav colony.launch seed:=2 foragers:=3 ticks:=800 "
                "world:=home=5:5,target_min_distance=15,target_max_distance=30,sources=2,source_amount=20 "
                "record:=true bag:=" +
                dir + "/colony.bag store_directory:=" + dir + "/routes > " + dir + "/launch.log 2>&1"),
            0)
      << slurp(dir + "/launch.log");
  rosbag::Bag bag(dir + "/colony.bag", rosbag::bagmode::Read);
  size_t frames = 0;
  for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery("/tf")))
  {
    EXPECT_EQ(m.instantiate<tf2_msgs::TFMessage>()->transforms.size(), 2u * 5u);  // odom and base_link a robot
    ++frames;
  }
  EXPECT_EQ(frames, 800u);
  std::vector<uint32_t> ticks;
  for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery("/colony/deliveries")))
    ticks.push_back(m.instantiate<lm_nav::ColonyDelivery>()->tick);
  size_t results = 0;
  for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery("/colony/result")))
  {
    EXPECT_EQ(m.instantiate<lm_nav::ColonyResult>()->delivery_ticks, ticks);
    ++results;
  }
  EXPECT_EQ(results, 1u);
  EXPECT_FALSE(ticks.empty());

  // The world for rviz: the map and landmarks once, a marker in each robot's frame, and the food
  // again each time a unit is taken (2 sources of 20 units: each a diamond and its label).
  EXPECT_EQ(rosbag::View(bag, rosbag::TopicQuery("/map")).size(), 1u);
  EXPECT_EQ(rosbag::View(bag, rosbag::TopicQuery("/landmarks")).size(), 1u);
  for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery("/colony/robots")))
  {
    const auto robots = m.instantiate<visualization_msgs::MarkerArray>();
    ASSERT_EQ(robots->markers.size(), 2u * 5u);  // a disc and a name a robot
    EXPECT_EQ(robots->markers[0].header.frame_id, "scout_0/base_link");
    EXPECT_EQ(robots->markers[8].header.frame_id, "forager_2/base_link");
  }
  std::vector<int> left;  // the food left, message by message
  for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery("/colony/food")))
  {
    int units = 0;
    for (const visualization_msgs::Marker& marker : m.instantiate<visualization_msgs::MarkerArray>()->markers)
    {
      if (marker.ns == "food_units")
        units += std::stoi(marker.text.substr(marker.text.find(": ") + 2));
    }
    left.push_back(units);
  }
  ASSERT_GE(left.size(), 2u);
  EXPECT_EQ(left.front(), 40);
  for (size_t k = 1; k < left.size(); ++k)
    EXPECT_LT(left[k], left[k - 1]) << k;
  EXPECT_LE(left.back(), 40 - static_cast<int>(ticks.size()));  // every unit delivered was taken
}

/// record:=true holds the whole run: every robot's observations from its first tick, each one's
/// command, and /clock at every tick an observation was stamped with.
TEST(LaunchEnds, RecordHoldsEveryTickOfEveryRobotFromTheFirst)
{
  const std::string dir = tempDir("record_all");
  ASSERT_EQ(run("timeout 120 roslaunch lm_nav experiment.launch seed:=1 record:=true bag:=" + dir +
                "/run.bag store_directory:=" + dir + "/routes > " + dir + "/launch.log 2>&1"),
            0)
      << slurp(dir + "/launch.log");
  rosbag::Bag bag(dir + "/run.bag", rosbag::bagmode::Read);
  std::set<ros::Time> clock;
  for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery("/clock")))
    clock.insert(m.instantiate<rosgraph_msgs::Clock>()->clock);
  for (const std::string robot : {"/scout", "/follower"})
  {
    std::vector<uint32_t> seen, answered;
    std::vector<ros::Time> stamps;
    for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery(robot + "/observation")))
    {
      const auto o = m.instantiate<lm_nav::Observation>();
      seen.push_back(o->tick);
      stamps.push_back(o->header.stamp);
    }
    for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery(robot + "/command")))
    {
      const auto c = m.instantiate<lm_nav::Command>();
      if (c->tick > 0)
        answered.push_back(c->tick);
    }
    ASSERT_GT(seen.size(), 20u) << robot;
    EXPECT_EQ(seen.front(), 1u) << robot << ": the first tick is in the bag";
    for (size_t k = 1; k < seen.size(); ++k)
      ASSERT_TRUE(seen[k] == seen[k - 1] || seen[k] == seen[k - 1] + 1)
          << robot << " misses a tick after " << seen[k - 1];
    EXPECT_EQ(answered, seen) << robot << ": a command for every observation";
    size_t clocked = 0;
    for (const ros::Time& t : stamps)
      clocked += clock.count(t);
    EXPECT_EQ(clocked, stamps.size()) << robot << ": /clock at every observation's tick";
    // The path: its corners, a few times over (every 10 steps and at events), ending where the
    // robot ended.
    nav_msgs::Path::ConstPtr path;
    size_t paths = 0;
    for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery(robot + "/path")))
      path = m.instantiate<nav_msgs::Path>(), ++paths;
    lm_nav::RobotStatus::ConstPtr status;
    for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery(robot + "/status")))
      status = m.instantiate<lm_nav::RobotStatus>();
    ASSERT_TRUE(path && status) << robot;
    EXPECT_LE(paths, seen.size() / 10 + 6) << robot;
    EXPECT_LT(path->poses.size(), seen.size() / 2) << robot << ": corners, not steps";
    EXPECT_DOUBLE_EQ(path->poses.back().pose.position.x, status->x) << robot;
    EXPECT_DOUBLE_EQ(path->poses.back().pose.position.y, status->y) << robot;
  }
  // Every transform is stamped with a tick /clock gave (published after /clock's message of that
  // tick; a listener may still read it first: two connections).
  size_t transforms = 0, clocked = 0;
  for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery("/tf")))
  {
    const auto tf = m.instantiate<tf2_msgs::TFMessage>();
    for (const auto& t : tf->transforms)
      ++transforms, clocked += clock.count(t.header.stamp);
  }
  EXPECT_GT(transforms, 100u);
  EXPECT_EQ(clocked, transforms);
  EXPECT_EQ(rosbag::View(bag, rosbag::TopicQuery("/result")).size(), 1u);
  EXPECT_EQ(rosbag::View(bag, rosbag::TopicQuery("/map")).size(), 1u);
}

/// A publisher of `topic` that the master lists and nobody can connect to: a node that is up
/// but slow to be reached (its address answers nothing).
bool ghost(const std::string& verb, const std::string& topic, const std::string& type)
{
  XmlRpc::XmlRpcValue request, response, payload;
  request[0] = "/ghost";
  request[1] = topic;
  if (verb == "registerPublisher")
    request[2] = type;
  request[verb == "registerPublisher" ? 3 : 2] = "http://127.0.0.1:9/";
  return ros::master::execute(verb, request, response, payload, false);
}

/// A node the simulator waits for (~wait_for) hears every topic it subscribes to from the first
/// tick: the run starts once the node is connected to every publisher of each of them, not as
/// soon as it hears /clock (rosbag record subscribes to /clock, then to each topic after it).
TEST(LaunchEnds, AWaitedNodeHearsEveryTopicItSubscribesToFromTheFirstTick)
{
  const std::string dir = tempDir("wait_for");
  ros::NodeHandle nh;
  ros::Subscriber clock = nh.subscribe<rosgraph_msgs::Clock>(
      "/clock", 10000, [&](const rosgraph_msgs::Clock::ConstPtr&) {});  // a capture: not a function pointer
  std::vector<uint32_t> ticks;
  ros::Subscriber observations = nh.subscribe<lm_nav::Observation>(
      "/scout/observation", 10000, [&](const lm_nav::Observation::ConstPtr& o) { ticks.push_back(o->tick); });
  ros::Subscriber held = nh.subscribe<lm_nav::Command>("/held", 1, [&](const lm_nav::Command::ConstPtr&) {});
  ASSERT_TRUE(ghost("registerPublisher", "/held", "lm_nav/Command"));
  const std::string me = ros::this_node::getName().substr(1);
  lm_nav::test::Background launch(
      "roslaunch lm_nav experiment.launch seed:=1 'wait_for:=[" + me + "]' store_directory:=" + dir + "/routes",
      dir + "/launch.log");
  ASSERT_TRUE(lm_nav::test::waitFor([&] { return clock.getNumPublishers() > 0; }, 60)) << slurp(dir + "/launch.log");
  // The simulator says what it waits for at its first watchdog (~command_timeout, 5 s): time for a
  // whole trial of this seed, had the run started with /clock alone.
  lm_nav::test::waitFor(
      [&] { return slurp(dir + "/launch.log").find("waiting to start (~wait_for") != std::string::npos; }, 20);
  EXPECT_TRUE(launch.running());
  EXPECT_TRUE(ticks.empty()) << "the run started without this node";
  EXPECT_NE(slurp(dir + "/launch.log")
                .find("waiting to start (~wait_for: /" + me + " is not connected to /ghost on /held yet)"),
            std::string::npos)
      << slurp(dir + "/launch.log");
  ASSERT_TRUE(ghost("unregisterPublisher", "/held", ""));
  ASSERT_TRUE(lm_nav::test::waitFor([&] { return ticks.size() >= 5; }, 60)) << slurp(dir + "/launch.log");
  launch.stop();
  EXPECT_EQ(ticks.front(), 1u) << "the first observation heard";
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
  // Each follower's row carries its own scout's figures (scout_steps is the fifth column).
  EXPECT_NE(ros_csv.find("\ntrial,9,route,1," + std::to_string(found1) + ","), std::string::npos) << ros_csv;
  EXPECT_NE(ros_csv.find("\ntrial,9,route,1," + std::to_string(found2) + ","), std::string::npos) << ros_csv;
}

TEST(LaunchEnds, EveryRobotHasItsOwnNamedRowWhateverItDid)
{
  const std::string dir = tempDir("robot_rows");
  int gave_up = 0;
  for (const int seed : {2, 3, 9})
  {
    const std::string csv = dir + "/robots_" + std::to_string(seed) + ".csv";
    ASSERT_EQ(run("timeout 120 roslaunch lm_nav robots.launch seed:=" + std::to_string(seed) + " robots_out:=" + csv +
                  " store_directory:=" + dir + "/routes > " + dir + "/launch.log 2>&1"),
              0)
        << slurp(dir + "/launch.log");
    std::istringstream rows(slurp(csv));
    std::vector<std::string> lines;
    for (std::string line; std::getline(rows, line);)
      lines.push_back(line);
    ASSERT_EQ(lines.size(), 5u) << "a header and one row per robot, seed " << seed << "\n" << slurp(csv);
    EXPECT_EQ(lines[0].rfind("robot,role,scout,spawned,reached,steps,", 0), 0u) << lines[0];
    EXPECT_EQ(lines[1].rfind("scout,scout,,1,", 0), 0u) << lines[1];
    EXPECT_EQ(lines[2].rfind("scout2,scout,,1,", 0), 0u) << lines[2];
    EXPECT_EQ(lines[3].rfind("follower,follower,scout,", 0), 0u) << lines[3];
    EXPECT_EQ(lines[4].rfind("follower2,follower,scout2,", 0), 0u) << lines[4];
    // A scout that found nothing keeps its row, and so does its follower, which never started.
    if (lines[2].rfind("scout2,scout,,1,0,", 0) == 0)
    {
      ++gave_up;
      EXPECT_EQ(lines[4].rfind("follower2,follower,scout2,0,0,0,", 0), 0u) << lines[4];
    }
  }
  RecordProperty("seeds_where_scout2_found_nothing", gave_up);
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
