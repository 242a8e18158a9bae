// Runs inside experiment.test: waits for the ROS trial to end and compares it with the headless
// trial of the same world and seed.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include "lm_nav/Command.h"
#include "lm_nav/GetRoute.h"
#include "lm_nav/PackedRoute.h"
#include "lm_nav/RobotStatus.h"
#include "lm_nav/core/trial.h"
#include "lm_nav/core/world_io.h"
#include "lm_nav/ros/conversions.h"

namespace
{
struct Watch
{
  lm_nav::PackedRoute::ConstPtr route;
  lm_nav::RobotStatus::ConstPtr follower;
  std::vector<lm_nav::Command> follower_commands;
};

template <typename Pred>
bool waitFor(Pred done, double seconds)
{
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
  while (ros::ok() && !done() && ros::WallTime::now() < end)
  {
    ros::spinOnce();
    ros::WallDuration(0.005).sleep();
  }
  return done();
}

TEST(Experiment, RosRunAgreesWithTheHeadlessRun)
{
  ros::NodeHandle nh, pnh("~");
  std::string world_file;
  int seed = 1;
  ASSERT_TRUE(pnh.getParam("world_file", world_file));
  pnh.getParam("seed", seed);

  Watch w;
  auto route_sub = nh.subscribe<lm_nav::PackedRoute>("/scout/route", 1,
                                                     [&w](const lm_nav::PackedRoute::ConstPtr& m) { w.route = m; });
  auto status_sub = nh.subscribe<lm_nav::RobotStatus>("/follower/status", 100,
                                                      [&w](const lm_nav::RobotStatus::ConstPtr& m)
                                                      {
                                                        if (!m->event.empty())
                                                          w.follower = m;
                                                      });
  auto command_sub = nh.subscribe<lm_nav::Command>(
      "/follower/command", 2000, [&w](const lm_nav::Command::ConstPtr& m) { w.follower_commands.push_back(*m); });

  const lm_nav::core::World world = lm_nav::core::loadWorld(world_file);
  lm_nav::core::TrialParams params;
  params.homing = false;
  const lm_nav::core::TrialResult headless = lm_nav::core::runTrial(world, params, static_cast<uint64_t>(seed));
  ASSERT_TRUE(headless.scout_found) << "pick a seed whose scout finds the target";

  ASSERT_TRUE(waitFor([&] { return w.route != nullptr; }, 60)) << "no route from the scout";
  EXPECT_EQ(static_cast<int>(w.route->scout_steps), headless.scout_steps);
  EXPECT_EQ(w.route->raw_points, headless.raw_points);
  EXPECT_EQ(lm_nav::fromMsg(*w.route).records(), headless.scout.packed.records());

  ASSERT_TRUE(waitFor([&] { return w.follower != nullptr; }, 60)) << "the follower never finished";
  EXPECT_EQ(w.follower->event, headless.success ? "goal" : "gave_up");
  EXPECT_EQ(static_cast<int>(w.follower->steps), headless.follower_steps);
  EXPECT_EQ(w.follower->at_target, headless.success) << "the simulator's judge";
  // The same automata chose the same actions, tick for tick.
  std::vector<lm_nav::Command> moves;
  for (const auto& c : w.follower_commands)
  {
    if (c.tick > 0)
      moves.push_back(c);
  }
  ASSERT_EQ(moves.size(), headless.follower.trace.size());
  for (size_t i = 0; i < moves.size(); ++i)
  {
    ASSERT_EQ(moves[i].automaton, headless.follower.trace[i].automaton) << "tick " << moves[i].tick;
    ASSERT_EQ(moves[i].action, lm_nav::core::toString(headless.follower.trace[i].action)) << "tick " << moves[i].tick;
  }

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
