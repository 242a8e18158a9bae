// Runs inside experiment.test: subscribes, starts the simulator, waits for both robots' missions to
// end through ROS and compares them, tick for tick and leg by leg (homing and sensor noise on), with
// the headless trial of the same world, parameters and seed; every stamp is its world tick's time.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <tf2_msgs/TFMessage.h>

#include <map>
#include <set>

#include "lm_nav/Command.h"
#include "lm_nav/GetRoute.h"
#include "lm_nav/PackedRoute.h"
#include "lm_nav/RobotStatus.h"
#include "lm_nav/TrialResult.h"
#include "lm_nav/lab/trial.h"
#include "lm_nav/lab/world_io.h"
#include "lm_nav/ros/conversions.h"
#include "lm_nav/ros/params.h"
#include "ros_test_util.h"

namespace
{
/// What one robot did through ROS.
struct Robot
{
  std::vector<lm_nav::Command> commands;  ///< every answer to an observation (tick > 0)
  lm_nav::RobotStatus::ConstPtr last_event;
  bool over = false;       ///< the simulator's status says the mission is over
  bool said_over = false;  ///< the robot's last command (over) is in: status and commands come on
                           ///< connections of their own, in either order
};

using lm_nav::test::waitFor;

std::vector<ros::Subscriber> watch(ros::NodeHandle& nh, const std::string& name, Robot& r)
{
  std::vector<ros::Subscriber> subs;
  subs.push_back(nh.subscribe<lm_nav::Command>("/" + name + "/command", 5000,
                                               [&r](const lm_nav::Command::ConstPtr& m)
                                               {
                                                 if (m->tick > 0)
                                                   r.commands.push_back(*m);
                                                 r.said_over = r.said_over || m->over;
                                               }));
  subs.push_back(nh.subscribe<lm_nav::RobotStatus>("/" + name + "/status", 5000,
                                                   [&r](const lm_nav::RobotStatus::ConstPtr& m)
                                                   {
                                                     if (m->event == lm_nav::Command::EVENT_NONE)
                                                       return;
                                                     r.last_event = m;
                                                     r.over = r.over || m->event == lm_nav::Command::EVENT_HOME ||
                                                              m->event == lm_nav::Command::EVENT_GAVE_UP;
                                                   }));
  return subs;
}

/// The headless legs' traces, in order, with the event each leg ended with.
void expectSameTicks(const std::string& robot, const std::vector<lm_nav::Command>& ros_run,
                     const std::vector<const lm_nav::core::Episode*>& legs)
{
  size_t i = 0;
  for (size_t leg = 0; leg < legs.size(); ++leg)
  {
    const auto& trace = legs[leg]->trace;
    for (size_t k = 0; k < trace.size(); ++k, ++i)
    {
      ASSERT_LT(i, ros_run.size()) << robot << ": the ROS run is shorter than the headless run";
      const lm_nav::Command& c = ros_run[i];
      const auto& t = trace[k];
      ASSERT_EQ(static_cast<int>(c.tick), t.tick) << robot << " leg " << leg << " tick " << k;
      ASSERT_EQ(c.automaton, t.automaton) << robot << " tick " << c.tick;
      ASSERT_EQ(c.state, t.state) << robot << " tick " << c.tick;
      ASSERT_EQ(c.action, lm_nav::toMsg(t.action)) << robot << " tick " << c.tick;
      ASSERT_EQ(c.current_point, t.current_point) << robot << " tick " << c.tick;
      const bool last = k + 1 == trace.size();
      const uint8_t event = last ? lm_nav::toMsg(legs[leg]->end) : uint8_t{lm_nav::Command::EVENT_NONE};
      ASSERT_EQ(c.event, event) << robot << " tick " << c.tick;
    }
  }
  EXPECT_EQ(i, ros_run.size()) << robot << ": the ROS run is longer than the headless run";
}

/// The time of world tick `tick`, computed as the simulator computes it.
ros::Time tickTime(uint64_t tick, double period)
{
  ros::Time t;
  t.fromSec(static_cast<double>(tick) * period);
  return t;
}

/// One world tick per answer: the robot's k-th answer carries the stamp of world tick first + k.
void expectStamps(const std::string& robot, const std::vector<lm_nav::Command>& ros_run, uint64_t first, double period)
{
  for (size_t k = 0; k < ros_run.size(); ++k)
    ASSERT_EQ(ros_run[k].header.stamp, tickTime(first + k, period)) << robot << " answer " << k;
}

TEST(Experiment, RosRunAgreesWithTheHeadlessRunTickForTickWithHomingAndNoise)
{
  ros::NodeHandle nh, pnh("~");
  std::string world_file;
  int seed = 1;
  ASSERT_TRUE(pnh.getParam("world_file", world_file));
  pnh.getParam("seed", seed);
  const lm_nav::core::TrialParams params = lm_nav::readTrialParams(pnh);
  ASSERT_GT(params.sim.sensors.bearing_noise_deg, 0.0) << "the test is meant to run with noise";
  ASSERT_TRUE(params.homing);

  lm_nav::PackedRoute::ConstPtr route;
  auto route_sub = nh.subscribe<lm_nav::PackedRoute>("/scout/route", 1,
                                                     [&route](const lm_nav::PackedRoute::ConstPtr& m) { route = m; });
  Robot scout, follower;
  const auto scout_subs = watch(nh, "scout", scout);
  const auto follower_subs = watch(nh, "follower", follower);
  lm_nav::TrialResult::ConstPtr result;
  auto result_sub = nh.subscribe<lm_nav::TrialResult>(
      "/result", 1, [&result](const lm_nav::TrialResult::ConstPtr& m) { result = m; });
  // Each (frame, stamp) once: a tf2 listener warns TF_REPEATED_DATA about any other.
  std::map<std::string, std::set<ros::Time>> tf_stamps;
  int tf_repeats = 0;
  auto tf_sub = nh.subscribe<tf2_msgs::TFMessage>(
      "/tf", 5000,
      [&](const tf2_msgs::TFMessage::ConstPtr& m)
      {
        for (const auto& t : m->transforms)
          tf_repeats += tf_stamps[t.child_frame_id].insert(t.header.stamp).second ? 0 : 1;
      });
  double period = 0.1;
  ros::param::get("/lm_sim/tick_period", period);

  // The handshake: once every subscription is connected, the simulator is told to start.
  std::vector<const ros::Subscriber*> subs{&route_sub, &result_sub, &tf_sub};
  for (const auto& v : {&scout_subs, &follower_subs})
    for (const auto& sub : *v)
      subs.push_back(&sub);
  ASSERT_EQ(lm_nav::test::startWhenConnected(subs), "");

  const lm_nav::core::World world = lm_nav::lab::loadWorld(world_file);
  const lm_nav::lab::TrialResult headless = lm_nav::lab::runTrial(world, params, static_cast<uint64_t>(seed));
  ASSERT_EQ(headless.followers.size(), 1u);
  const lm_nav::lab::FollowerOutcome& hf = headless.followers[0];
  ASSERT_TRUE(headless.scout_found && hf.success && headless.scout_homed && hf.homed)
      << "pick a seed whose robots all reach their goals";

  ASSERT_TRUE(waitFor([&] { return route != nullptr; }, 60)) << "no route from the scout";
  EXPECT_EQ(static_cast<int>(route->scout_steps), headless.scout_steps);
  EXPECT_EQ(route->raw_points, headless.raw_points);
  EXPECT_EQ(lm_nav::fromMsg(*route).records(), headless.scout.packed.records());

  ASSERT_TRUE(waitFor([&] { return scout.over && follower.over && scout.said_over && follower.said_over; }, 60))
      << "a mission never ended";
  EXPECT_EQ(follower.last_event->event, lm_nav::Command::EVENT_HOME);
  EXPECT_EQ(scout.last_event->event, lm_nav::Command::EVENT_HOME);
  EXPECT_EQ(static_cast<int>(follower.last_event->steps), hf.steps + hf.home_steps);
  EXPECT_TRUE(follower.last_event->at_home) << "the simulator's judge";
  // The scout's own exploration is an episode with no route point; its trace is in ScoutRun.
  lm_nav::core::Episode scout_out;
  scout_out.end = lm_nav::core::MissionEvent::Found;
  scout_out.trace = headless.scout.trace;
  expectSameTicks("scout", scout.commands, {&scout_out, &headless.scout_home});
  expectSameTicks("follower", follower.commands, {&hf.run, &hf.home});

  // Exact sim time: the scout answers from world tick 1, its Found answer at tick 1 + scout_steps;
  // the world then holds at the next tick until the follower (which starts on the route) has
  // spawned, so the follower starts at that very tick in every run.
  expectStamps("scout", scout.commands, 1, period);
  expectStamps("follower", follower.commands, 2 + static_cast<uint64_t>(headless.scout_steps), period);
  ASSERT_TRUE(waitFor([&] { return result != nullptr; }, 10)) << "no result";
  EXPECT_EQ(tf_repeats, 0);
  const size_t scout_steps = static_cast<size_t>(headless.scout_steps);
  const size_t ticks = std::max(1 + scout.commands.size(), 2 + scout_steps + follower.commands.size());
  EXPECT_EQ(result->ticks, ticks);
  // The transforms come on a connection of their own: the last may still be on its way.
  waitFor([&] { return tf_stamps["scout/base_link"].size() >= ticks; }, 10);
  waitFor([&] { return tf_stamps["follower/base_link"].size() >= ticks - scout_steps - 1; }, 10);
  EXPECT_EQ(tf_stamps["scout/base_link"].size(), ticks) << "one transform a tick from the scout's spawning on";
  EXPECT_EQ(tf_stamps["follower/base_link"].size(), ticks - scout_steps - 1);
  EXPECT_EQ(result->csv, lm_nav::lab::trialCsvHeader() + "\n" + lm_nav::lab::trialCsvRows(headless, "trial"));

  // The route store kept the route and gives it back, also marked for homing.
  ASSERT_TRUE(ros::service::waitForService("/get_route", 10000));
  lm_nav::GetRoute srv;
  srv.request.reversed = true;
  ASSERT_TRUE(ros::service::call("/get_route", srv));
  ASSERT_TRUE(srv.response.found) << srv.response.message;
  EXPECT_TRUE(srv.response.route.reversed);
  EXPECT_EQ(lm_nav::fromMsg(srv.response.route).records(), headless.scout.packed.records());
}
}  // namespace

int main(int argc, char** argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "experiment_test");
  return RUN_ALL_TESTS();
}
