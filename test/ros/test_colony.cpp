// Runs inside colony.test: the ROS colony's deliveries and figures against the headless colony of
// the same seed and parameters, and every robot's frames in tf.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <string>
#include <vector>

#include "lm_nav/ColonyDelivery.h"
#include "lm_nav/ColonyResult.h"
#include "lm_nav/lab/colony.h"
#include "lm_nav/lab/colony_study.h"

namespace
{
TEST(Colony, ThroughRosEqualsHeadlessTickForTick)
{
  ros::NodeHandle nh, pnh("~");
  tf2_ros::Buffer tf(ros::Duration(60.0));
  tf2_ros::TransformListener listener(tf);
  std::vector<lm_nav::ColonyDelivery> deliveries;
  lm_nav::ColonyResult::ConstPtr result;
  ros::Subscriber d = nh.subscribe<lm_nav::ColonyDelivery>(
      "/colony/deliveries", 1000, [&](const lm_nav::ColonyDelivery::ConstPtr& m) { deliveries.push_back(*m); });
  ros::Subscriber r = nh.subscribe<lm_nav::ColonyResult>("/colony/result", 1,
                                                         [&](const lm_nav::ColonyResult::ConstPtr& m) { result = m; });
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(100);
  while (!result && ros::ok() && ros::WallTime::now() < end)
  {
    ros::spinOnce();
    ros::WallDuration(0.01).sleep();
  }
  ASSERT_TRUE(result) << "no colony/result";
  for (int k = 0; k < 50; ++k)  // the last deliveries and frames still on their way
  {
    ros::spinOnce();
    ros::WallDuration(0.01).sleep();
  }

  lm_nav::lab::ColonyStudyParams study;
  std::string world, tick_text;
  int seed = 0, scouts = 0, foragers = 0, ticks = 0;
  ASSERT_TRUE(pnh.getParam("world", world) && pnh.getParam("seed", seed) && pnh.getParam("scouts", scouts) &&
              pnh.getParam("foragers", foragers) && pnh.getParam("ticks", ticks));
  lm_nav::lab::applyGeneratorSpec(study.world, world);
  lm_nav::lab::ColonyRunSpec spec;
  spec.seed = static_cast<uint64_t>(seed);
  lm_nav::lab::WorldGenerator generator;
  const lm_nav::core::World w = lm_nav::lab::colonyWorld(study, spec, generator);
  lm_nav::lab::ColonyParams cp;
  cp.scouts = scouts;
  cp.foragers = foragers;
  cp.ticks = ticks;
  ASSERT_TRUE(pnh.getParam("loss", cp.link.loss) && pnh.getParam("link_rate", cp.link_rate));
  const lm_nav::lab::ColonyResult headless = lm_nav::lab::runColony(
      w, lm_nav::lab::colonyRobots(lm_nav::core::TrialParams()), cp, lm_nav::lab::ColonyStrategy::Shared, spec.seed);

  ASSERT_GT(headless.delivered(), 10) << "a run that delivers food";
  ASSERT_GT(headless.forage_trips, 0);
  std::vector<uint32_t> expected(headless.delivery_ticks.begin(), headless.delivery_ticks.end());
  EXPECT_EQ(result->delivery_ticks, expected);
  EXPECT_EQ(result->ticks, static_cast<uint32_t>(ticks));
  EXPECT_EQ(result->robots, 8u);
  EXPECT_EQ(result->scout_trips, static_cast<uint32_t>(headless.scout_trips));
  EXPECT_EQ(result->forage_trips, static_cast<uint32_t>(headless.forage_trips));
  EXPECT_EQ(result->failed_trips, static_cast<uint32_t>(headless.failed_trips));
  EXPECT_EQ(result->lost, static_cast<uint32_t>(headless.lost));
  EXPECT_EQ(result->routes_stored, static_cast<uint32_t>(headless.routes_stored));
  EXPECT_EQ(result->routes_retired, static_cast<uint32_t>(headless.routes_retired));
  EXPECT_EQ(result->door_waits, static_cast<uint32_t>(headless.door_waits));
  EXPECT_EQ(result->store_waits, 0u);
  EXPECT_EQ(result->corrupt_followed, 0u);
  // The lossy, timed link as headless (and doing something: frames damaged, scouts kept in).
  EXPECT_EQ(result->link_transfers, static_cast<uint64_t>(headless.link_transfers));
  EXPECT_EQ(result->link_delivered, static_cast<uint64_t>(headless.link_delivered));
  EXPECT_EQ(result->link_frames_sent, static_cast<uint64_t>(headless.link_frames_sent));
  EXPECT_EQ(result->link_damaged, static_cast<uint64_t>(headless.link_damaged));
  EXPECT_EQ(result->link_damaged_refused, result->link_damaged);
  EXPECT_EQ(result->link_busy_ticks, static_cast<uint64_t>(headless.link_busy_ticks));
  EXPECT_EQ(result->routes_given_up, static_cast<uint32_t>(headless.routes_given_up));
  EXPECT_GT(headless.link_damaged, 0);
  EXPECT_GT(headless.link_busy_ticks, 0);

  // Every delivery on its topic, tick and robot as headless.
  ASSERT_EQ(deliveries.size(), headless.delivery_ticks.size());
  for (size_t k = 0; k < deliveries.size(); ++k)
  {
    EXPECT_EQ(deliveries[k].tick, static_cast<uint32_t>(headless.delivery_ticks[k])) << k;
    const int who = headless.delivery_robots[k];
    EXPECT_EQ(deliveries[k].robot,
              who < scouts ? "scout_" + std::to_string(who) : "forager_" + std::to_string(who - scouts))
        << k;
  }
  for (const std::string robot : {"scout_0", "scout_1", "forager_0", "forager_5"})
  {
    std::string why;
    EXPECT_TRUE(tf.canTransform("map", robot + "/base_link", ros::Time(0), &why)) << robot << ": " << why;
  }
}
}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "lm_nav_colony_test");
  return RUN_ALL_TESTS();
}
