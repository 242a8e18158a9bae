// REP-103/105 frames of the simulated robots: map -> <robot>/odom -> <robot>/base_link, in metres
// and radians. The grid's cells are ~cell_size metres; the core's poses are in cells and degrees.
#ifndef LM_NAV_ROS_FRAMES_H
#define LM_NAV_ROS_FRAMES_H

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Path.h>
#include <ros/node_handle.h>
#include <tf2/LinearMath/Transform.h>

#include <array>
#include <string>
#include <vector>

#include "lm_nav/core/observation.h"
#include "lm_nav/core/sensors.h"

namespace lm_nav
{
/// The frame ids, as the simulator's parameters ~map_frame, ~odom_frame and ~base_frame give them;
/// a robot's own frames are prefixed with its name.
struct Frames
{
  std::string map = "map";
  std::string odom = "odom";
  std::string base = "base_link";
  double cell_size = 1.0;  ///< metres per grid cell

  std::string odomOf(const std::string& robot) const
  {
    return robot + "/" + odom;
  }
  std::string baseOf(const std::string& robot) const
  {
    return robot + "/" + base;
  }
  /// A core pose (cells, degrees counter-clockwise from +x) as a transform in metres and radians.
  tf2::Transform toTf(const core::Pose& pose) const;
};

/// Reads ~map_frame, ~odom_frame, ~base_frame (plain names: no '/', not empty) and ~cell_size (> 0);
/// throws std::invalid_argument naming a bad one. Wrong types are refused by name and type too.
Frames readFrames(const ros::NodeHandle& pnh);
/// The parameter keys readFrames reads, for the node's list of known keys.
std::vector<std::string> frameParamKeys();

/// A robot's odometry: dead reckoning of the actions it was commanded, as a wheel odometer
/// would count them. A move its bump sensor reports as blocked is not counted; a move or turn that
/// slipped (core::SimParams::slip) is, which is the drift a map -> odom correction takes out. The
/// odom frame starts at the robot's spawning pose: the odometer starts at the origin.
///
/// Its covariance is the slip model's (REP-105 asks odometry to say how far it can be trusted): a
/// counted move of length L slips with probability p, an error of L, so it adds p(1 - p) L^2 along
/// the heading it was made at; a turn of angle a slips to 0 or 2a, adding p a^2 to the yaw's
/// variance. The errors of moves are summed as independent, and a yaw error's effect on later
/// moves is left out (a first-order figure). Without slip the odometry is exact: every variance is 0.
class Odometer
{
public:
  Odometer() = default;
  Odometer(const core::KinematicsParams& kinematics, double cell_size, double slip = 0.0)
    : kinematics_(kinematics), cell_size_(cell_size), slip_(slip)
  {
  }
  /// Back to the origin.
  void reset()
  {
    x_ = y_ = yaw_ = 0.0;
    dx_ = dyaw_ = 0.0;
    var_xx_ = var_xy_ = var_yy_ = var_yaw_ = 0.0;
  }
  /// The pose's covariance (row-major 6 x 6: x, y, z, roll, pitch, yaw), and the last motion's
  /// per tick of `tick_period` seconds, as nav_msgs/Odometry carries them.
  std::array<double, 36> poseCovariance() const;
  std::array<double, 36> twistCovariance(double tick_period) const;
  /// Counts one commanded action; `blocked` is what the bump sensor then reported.
  void count(core::Action action, bool blocked);
  /// The pose in the odom frame, metres and radians.
  tf2::Transform pose() const;
  /// The last counted action's motion in the body frame: metres and radians per tick.
  double lastForward() const
  {
    return dx_;
  }
  double lastTurn() const
  {
    return dyaw_;
  }

private:
  core::KinematicsParams kinematics_;
  double cell_size_ = 1.0;
  double slip_ = 0.0;
  double x_ = 0.0, y_ = 0.0, yaw_ = 0.0;
  double dx_ = 0.0, dyaw_ = 0.0;
  double var_xx_ = 0.0, var_xy_ = 0.0, var_yy_ = 0.0, var_yaw_ = 0.0;
};

/// Adds a robot's pose to the path it has driven, as rviz draws it: a line through the poses. A
/// pose where the last one is (a turn in place, a bump) or on straight from it replaces it
/// instead of being added (the line is the same), so the path holds the corners and, last, the
/// robot's pose: a nav_msgs/Path is sent whole each time, and grew with every step where it now
/// grows with every corner. A step back or a jump (the torus seam) is a corner. Returns true when
/// a pose was added, false when the last one moved.
bool extendPath(nav_msgs::Path& path, const geometry_msgs::PoseStamped& pose);

/// `t` as a message transform / pose.
geometry_msgs::Transform toMsg(const tf2::Transform& t);
geometry_msgs::Pose poseMsg(const tf2::Transform& t);

}  // namespace lm_nav

#endif  // LM_NAV_ROS_FRAMES_H
