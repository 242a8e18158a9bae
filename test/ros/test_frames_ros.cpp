// Runs inside frames.test: a trial with slip, watched through tf2 as a ROS user would. At every tick
// of each robot, tf2's map -> <robot>/base_link is the simulator's true pose (RobotStatus), the
// Odometry message is tf2's <robot>/odom -> <robot>/base_link, and map -> <robot>/odom, constant
// without motion noise, drifts under slip. No robot node subscribes to the truth.
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <tf2/utils.h>
#include <tf2_msgs/TFMessage.h>
#include <tf2_ros/buffer.h>

#include <map>
#include <vector>

#include "lm_nav/Command.h"
#include "lm_nav/RobotStatus.h"
#include "ros_test_util.h"

namespace
{
using lm_nav::test::waitFor;

struct Watched
{
  std::map<ros::Time, lm_nav::RobotStatus> status;
  std::map<ros::Time, nav_msgs::Odometry> odom;
  bool over = false;
  std::vector<ros::Subscriber> subs;
};

void watch(ros::NodeHandle& nh, const std::string& robot, Watched& w)
{
  w.subs.push_back(nh.subscribe<lm_nav::RobotStatus>("/" + robot + "/status", 10000,
                                                     [&w](const lm_nav::RobotStatus::ConstPtr& m)
                                                     {
                                                       w.status[m->header.stamp] = *m;
                                                       w.over = w.over || m->event == lm_nav::Command::EVENT_HOME ||
                                                                m->event == lm_nav::Command::EVENT_GAVE_UP;
                                                     }));
  w.subs.push_back(nh.subscribe<nav_msgs::Odometry>(
      "/" + robot + "/odom", 10000, [&w](const nav_msgs::Odometry::ConstPtr& m) { w.odom[m->header.stamp] = *m; }));
}

/// The largest distance of map -> <robot>/odom from where it started; checks the frames tick by tick.
double checkFrames(const tf2_ros::Buffer& tf, const std::string& robot, const Watched& w)
{
  EXPECT_GT(w.status.size(), 20u) << robot;
  EXPECT_EQ(w.status.size(), w.odom.size()) << robot << ": one status and one odometry a tick";
  double drift = 0.0;
  tf2::Vector3 first(0, 0, 0);
  bool have_first = false;
  for (const auto& [stamp, s] : w.status)
  {
    EXPECT_EQ(s.header.frame_id, "map");
    const auto base = tf.lookupTransform("map", robot + "/base_link", stamp);
    EXPECT_NEAR(base.transform.translation.x, s.x, 1e-6) << robot << " at " << stamp;
    EXPECT_NEAR(base.transform.translation.y, s.y, 1e-6) << robot << " at " << stamp;
    EXPECT_NEAR(std::remainder(tf2::getYaw(base.transform.rotation) - s.yaw, 2 * M_PI), 0.0, 1e-6) << robot;

    const auto it = w.odom.find(stamp);
    if (it == w.odom.end())
    {
      ADD_FAILURE() << robot << ": no odometry at " << stamp;
      continue;
    }
    const nav_msgs::Odometry& o = it->second;
    EXPECT_EQ(o.header.frame_id, robot + "/odom");
    EXPECT_EQ(o.child_frame_id, robot + "/base_link");
    const auto odom = tf.lookupTransform(robot + "/odom", robot + "/base_link", stamp);
    EXPECT_NEAR(odom.transform.translation.x, o.pose.pose.position.x, 1e-9) << robot << " at " << stamp;
    EXPECT_NEAR(odom.transform.translation.y, o.pose.pose.position.y, 1e-9) << robot << " at " << stamp;

    const auto c = tf.lookupTransform("map", robot + "/odom", stamp).transform;
    const tf2::Transform correction(tf2::Quaternion(c.rotation.x, c.rotation.y, c.rotation.z, c.rotation.w),
                                    tf2::Vector3(c.translation.x, c.translation.y, c.translation.z));
    if (!have_first)
    {
      first = correction.getOrigin();
      have_first = true;
    }
    drift = std::max(drift, (correction.getOrigin() - first).length());
  }
  return drift;
}

TEST(Frames, TfGivesTheTruePoseAndTheOdometryDriftsUnderSlip)
{
  ros::NodeHandle nh;
  // A listener's own queue (100) may drop transforms of a trial at full speed, and tf2 would then
  // interpolate; this one takes every tick, and counts that each frame comes once a tick.
  tf2_ros::Buffer tf(ros::Duration(100000));
  std::map<std::string, size_t> tf_count;
  auto tf_sub = nh.subscribe<tf2_msgs::TFMessage>("/tf", 20000,
                                                  [&](const tf2_msgs::TFMessage::ConstPtr& m)
                                                  {
                                                    for (const auto& t : m->transforms)
                                                    {
                                                      tf.setTransform(t, "lm_sim");
                                                      ++tf_count[t.child_frame_id];
                                                    }
                                                  });
  Watched scout, follower;
  watch(nh, "scout", scout);
  watch(nh, "follower", follower);
  std::vector<const ros::Subscriber*> subs{&tf_sub};
  for (const auto* w : {&scout, &follower})
    for (const auto& sub : w->subs)
      subs.push_back(&sub);
  ASSERT_EQ(lm_nav::test::startWhenConnected(subs), "");
  ASSERT_TRUE(waitFor([&] { return scout.over && follower.over; }, 60)) << "a mission never ended";
  // The odometry and the transforms of the last tick come on their own connections.
  waitFor(
      [&]
      {
        return scout.odom.size() >= scout.status.size() && follower.odom.size() >= follower.status.size() &&
               tf_count["follower/base_link"] >= follower.status.size();
      },
      10);
  for (const std::string robot : {"scout", "follower"})
  {
    const size_t ticks = (robot == "scout" ? scout : follower).status.size();
    EXPECT_EQ(tf_count[robot + "/odom"], ticks) << "map -> " << robot << "/odom once a tick";
    EXPECT_EQ(tf_count[robot + "/base_link"], ticks) << robot << "/odom -> " << robot << "/base_link once a tick";
  }

  const double scout_drift = checkFrames(tf, "scout", scout);
  const double follower_drift = checkFrames(tf, "follower", follower);
  EXPECT_GT(scout_drift, 1.0) << "slip 0.1 over the scout's walk must show as odometry drift";
  EXPECT_GT(follower_drift, 0.5);

  // Only the simulator knows the truth: no robot node listens to tf or to a status.
  XmlRpc::XmlRpcValue req, res, payload;
  req[0] = ros::this_node::getName();
  ASSERT_TRUE(ros::master::execute("getSystemState", req, res, payload, true));
  const XmlRpc::XmlRpcValue& subscribed = payload[1];
  for (int i = 0; i < subscribed.size(); ++i)
  {
    const std::string topic = subscribed[i][0];
    for (int k = 0; k < subscribed[i][1].size(); ++k)
    {
      const std::string node = subscribed[i][1][k];
      const bool robot = node.find("_controller") != std::string::npos;
      const bool truth = topic == "/tf" || topic.find("/status") != std::string::npos || topic == "/map";
      EXPECT_FALSE(robot && truth) << node << " subscribes to " << topic;
    }
  }
}
}  // namespace

int main(int argc, char** argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "frames_test");
  return RUN_ALL_TESTS();
}
