// A robot node's side of the simulator lockstep: observation in, its mission's step, command out.
#ifndef LM_NAV_ROS_ROBOT_LINK_H
#define LM_NAV_ROS_ROBOT_LINK_H

#include <ros/ros.h>

#include <deque>
#include <functional>
#include <map>
#include <string>

#include "lm_nav/Command.h"
#include "lm_nav/Observation.h"
#include "lm_nav/core/mission.h"
#include "lm_nav/core/observation.h"
#include "lm_nav/core/streams.h"

namespace lm_nav
{
class RobotLink
{
public:
  /// Called once per observation tick; returns the mission's step for it.
  using Step = std::function<core::MissionStep(const core::Observation&)>;

  /// Subscribes `observation` and advertises `command` under `nh`. `name` prefixes the log lines;
  /// `role` and `index` (the controller's ~robot_index) go with each hello, for the simulator to check.
  /// With `landmarks_from` (a topic, e.g. lm_perception's camera/landmarks), the landmarks and
  /// objects of each observation are that topic's message of the same stamp, and an observation is
  /// answered once both have come, in either order; a message of a stamp already answered (late)
  /// or already held (twice) is refused with a warning.
  RobotLink(ros::NodeHandle nh, std::string name, core::Role role, uint32_t index, Step step,
            const std::string& landmarks_from = "");

  /// Asks the simulator to (re)spawn the robot at home, for a new mission; the first observation
  /// follows.
  void hello();
  /// Stops answering (the robot's mission is over); the answer being made tells the simulator so.
  void stop()
  {
    stopped_ = true;
  }
  /// The stamp of the observation being answered (the world tick's time).
  const ros::Time& stamp() const
  {
    return stamp_;
  }

private:
  void onObservation(const Observation::ConstPtr& msg);
  void onLandmarks(const Observation::ConstPtr& msg);
  /// Answers the held observations, in order, as their landmarks come.
  void tryMerge();
  void answer(const Observation& msg);
  /// Landmark messages (and observations) held at most, waiting for their other half (the oldest
  /// goes first).
  static constexpr size_t kMaxHeldLandmarks = 64;
  void logEvent(const core::MissionStep& s) const;

  std::string name_;
  core::Role role_;
  uint32_t index_;
  ros::Publisher command_pub_;
  ros::Subscriber observation_sub_;
  ros::Subscriber landmarks_sub_;
  /// Observations waiting for their landmarks, in order. Live, the next comes only after the
  /// answer; from a bag they come at the recorded pace, faster than a camera's landmarks, and
  /// each must still be answered in turn (one held observation was overwritten by the next).
  std::deque<Observation::ConstPtr> held_;
  std::map<ros::Time, Observation::ConstPtr> landmarks_;  ///< landmarks waiting for their observation
  ros::Time merged_;                                      ///< the stamp last answered with landmarks
  Step step_;
  uint32_t answered_ = 0;  ///< the last tick answered; a repeated observation is not answered twice
  bool answered_event_ = false;
  bool spawned_ = false;
  bool stopped_ = false;
  ros::Time stamp_;
};

}  // namespace lm_nav

#endif  // LM_NAV_ROS_ROBOT_LINK_H
