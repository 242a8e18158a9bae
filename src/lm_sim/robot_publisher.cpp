#include "robot_publisher.h"

#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <tf2_msgs/TFMessage.h>

#include <boost/make_shared.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "lm_nav/RobotStatus.h"
#include "lm_nav/ros/conversions.h"
#include "lm_nav/ros/names.h"
#include "lm_nav/ros/perception.h"

namespace lm_nav
{
namespace
{
constexpr uint32_t kPathEvery = 10;  ///< steps between two sendings of a robot's path, at least
}  // namespace

RobotPublisher::RobotPublisher(ros::NodeHandle rnh, const std::string& name, const SimOptions& options)
  : name_(name), frames_(options.frames), trial_(options.trial), options_(options)
{
  // Latched both ways: whichever node starts first, the other gets the last message.
  // Deep queues: a recorder must not lose ticks when a trial runs at full speed.
  observation_pub_ = rnh.advertise<Observation>(names::kObservation, names::kLockstepQueue, true);
  status_pub_ = rnh.advertise<RobotStatus>(names::kStatus, names::kLockstepQueue, true);
  path_pub_ = rnh.advertise<nav_msgs::Path>(names::kPath, 1, true);
  odom_pub_ = rnh.advertise<nav_msgs::Odometry>(names::kOdom, names::kLockstepQueue);
  // Latched as the observations: a perception that connects after the first frame (the gate opens
  // on any subscriber, a recorder's too) still gets it.
  if (options_.publish_images)
    camera_pub_ =
        image_transport::ImageTransport(rnh).advertiseCamera(names::kCameraImage, names::kLockstepQueue, true);
  path_.header.frame_id = frames_.map;
  odometer_ = Odometer(trial_.sim.kinematics, frames_.cell_size, trial_.sim.slip);
}

void RobotPublisher::reset()
{
  path_.poses.clear();
  path_unsent_ = false;
  path_sent_at_ = 0;
  odometer_.reset();
}

void RobotPublisher::publish(const RobotTick& t, const ros::Publisher& tf)
{
  const ros::Time now = t.observation->header.stamp;
  // The odometer counts the action just carried out as the robot's bump sensor saw it.
  odometer_.count(t.carried_out, t.bump);
  const tf2::Transform truth = frames_.toTf(t.pose);
  // Published by pointer, as every per-tick message of the lockstep: a message given by value is
  // serialised and wakes roscpp's network thread even when no subscriber is across a socket, and
  // that thread then contends with this one for roscpp's topic lock (a fifth of a nodelet tick).
  const auto msg_status = boost::make_shared<RobotStatus>();
  RobotStatus& status = *msg_status;
  status.header.stamp = now;
  status.header.frame_id = frames_.map;
  status.robot = name_;
  status.tick = t.observation->tick;
  status.x = truth.getOrigin().x();
  status.y = truth.getOrigin().y();
  status.yaw = std::remainder(t.pose.heading_deg * M_PI / 180.0, 2.0 * M_PI);
  status.steps = t.steps;
  status.event = toMsg(t.event);
  status.at_target = t.at_target;
  status.at_home = t.at_home;
  status_pub_.publish(msg_status);
  publishFrames(truth, now, tf);

  geometry_msgs::PoseStamped ps;
  ps.header.stamp = now;
  ps.header.frame_id = frames_.map;
  ps.pose = poseMsg(truth);
  path_.header.stamp = now;
  // The path holds its corners (extendPath) and goes out every 10 steps and at events: sent whole
  // each time, it is then a small share of a bag (it was most of it). A robot whose mission is
  // over is still published each tick (its pose, for tf and rviz); its path, which no longer
  // changes, once more.
  extendPath(path_, ps);
  path_unsent_ = path_unsent_ || t.active;
  // (The event stays the last command's until the next one: a finished robot's is its last.)
  const bool event = t.active && t.event != core::MissionEvent::None;
  const bool due = t.steps >= path_sent_at_ + kPathEvery || t.done;
  if ((path_unsent_ && due) || event)
  {
    path_pub_.publish(boost::make_shared<nav_msgs::Path>(path_));
    path_unsent_ = false;
    path_sent_at_ = t.steps;
  }
  if (!t.active)
    return;
  // The frame first: lm_perception reads it while the observation is on its way. The camera is at
  // the robot's centre, in its base frame.
  if (options_.publish_images)
  {
    image_->header = t.observation->header;
    camera_pub_.publish(
        image_, boost::make_shared<sensor_msgs::CameraInfo>(cameraInfoMsg(trial_.sim.camera, t.observation->header)));
  }
  observation_pub_.publish(t.observation);
}

/// map -> odom (the truth's correction of the odometry) and odom -> base_link (the odometry), one
/// pair a tick, and the odometry as nav_msgs/Odometry.
void RobotPublisher::publishFrames(const tf2::Transform& truth, const ros::Time& now, const ros::Publisher& tf)
{
  const tf2::Transform odom = odometer_.pose();
  const auto msg = boost::make_shared<tf2_msgs::TFMessage>();
  std::vector<geometry_msgs::TransformStamped>& tfs = msg->transforms;
  tfs.resize(2);
  tfs[0].header.stamp = now;
  tfs[0].header.frame_id = frames_.map;
  tfs[0].child_frame_id = frames_.odomOf(name_);
  tfs[0].transform = toMsg(truth * odom.inverse());
  tfs[1].header.stamp = now;
  tfs[1].header.frame_id = frames_.odomOf(name_);
  tfs[1].child_frame_id = frames_.baseOf(name_);
  tfs[1].transform = toMsg(odom);
  tf.publish(msg);

  nav_msgs::Odometry o;
  o.header.stamp = now;
  o.header.frame_id = tfs[1].header.frame_id;
  o.child_frame_id = tfs[1].child_frame_id;
  o.pose.pose = poseMsg(odom);
  o.twist.twist.linear.x = odometer_.lastForward() / options_.tick_period;
  o.twist.twist.angular.z = odometer_.lastTurn() / options_.tick_period;
  const auto pose_cov = odometer_.poseCovariance();
  const auto twist_cov = odometer_.twistCovariance(options_.tick_period);
  std::copy(pose_cov.begin(), pose_cov.end(), o.pose.covariance.begin());
  std::copy(twist_cov.begin(), twist_cov.end(), o.twist.covariance.begin());
  odom_pub_.publish(o);
}

}  // namespace lm_nav
