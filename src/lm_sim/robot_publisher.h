// What lm_sim sends about one robot each tick: its observation (and camera frame), its status, its
// path, its odometry and its frames in tf. The simulator decides when (the lockstep); this says how.
#ifndef LM_NAV_SIM_ROBOT_PUBLISHER_H
#define LM_NAV_SIM_ROBOT_PUBLISHER_H

#include <image_transport/image_transport.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>

#include <cstdint>
#include <string>

#include "lm_nav/Observation.h"
#include "lm_nav/core/mission.h"
#include "lm_nav/core/observation.h"
#include "lm_nav/core/trial_params.h"
#include "lm_nav/core/world.h"
#include "lm_nav/ros/frames.h"
#include "sim_params.h"

namespace lm_nav
{
/// One tick of a robot as the simulator has it, for its topics.
struct RobotTick
{
  Observation::Ptr observation;                   ///< stamped, in the robot's base frame
  core::Pose pose;                                ///< the true pose
  core::Action carried_out = core::Action::Stop;  ///< the action carried out since the last tick, or Stop
  bool bump = false;                              ///< the observation's bump flag
  uint32_t steps = 0;
  core::MissionEvent event = core::MissionEvent::None;  ///< the robot's last command's
  bool active = false;                                  ///< it has this tick's observation to answer
  bool done = false;                                    ///< its mission is over
  bool at_target = false;
  bool at_home = false;
};

class RobotPublisher
{
public:
  /// Advertises the robot's topics under `rnh` (its name's namespace).
  RobotPublisher(ros::NodeHandle rnh, const std::string& name, const SimOptions& options);

  /// A new trial: the path and the odometry start afresh.
  void reset();
  /// Status, tf and odometry, the path when due; then, for an active robot, the camera frame and
  /// the observation. `tf` is the simulator's one /tf publisher.
  void publish(const RobotTick& t, const ros::Publisher& tf);

  /// Where the camera's locator puts the frame it read the observation from (with ~publish_images).
  sensor_msgs::ImagePtr& image()
  {
    return image_;
  }
  /// Whether the robot's node listens: its observations, and with a camera its frames.
  uint32_t observationSubscribers() const
  {
    return observation_pub_.getNumSubscribers();
  }
  uint32_t cameraSubscribers() const
  {
    return camera_pub_.getNumSubscribers();
  }

private:
  void publishFrames(const tf2::Transform& truth, const ros::Time& now, const ros::Publisher& tf);

  std::string name_;
  const Frames& frames_;
  const core::TrialParams& trial_;
  const SimOptions& options_;
  ros::Publisher observation_pub_;
  ros::Publisher status_pub_;
  ros::Publisher path_pub_;
  ros::Publisher odom_pub_;
  image_transport::CameraPublisher camera_pub_;  ///< with ~publish_images
  /// The camera's last frame, the observation's: a new message each tick (published by pointer).
  sensor_msgs::ImagePtr image_;
  nav_msgs::Path path_;
  bool path_unsent_ = false;   ///< moved since the path last went out
  uint32_t path_sent_at_ = 0;  ///< the step the path last went out at
  Odometer odometer_;
};

}  // namespace lm_nav

#endif  // LM_NAV_SIM_ROBOT_PUBLISHER_H
