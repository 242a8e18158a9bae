// A robot node's side of the simulator lockstep: observation in, command out, nothing else.
#ifndef LM_NAV_ROS_ROBOT_LINK_H
#define LM_NAV_ROS_ROBOT_LINK_H

#include <ros/ros.h>

#include <functional>
#include <string>

#include "lm_nav/Command.h"
#include "lm_nav/Observation.h"
#include "lm_nav/core/follower.h"
#include "lm_nav/core/observation.h"

namespace lm_nav
{
class RobotLink
{
public:
  /// What the controller decides for one observation.
  struct Decision
  {
    core::Action action = core::Action::Stop;
    std::string automaton;
    std::string state;
    int current_point = -1;
    std::string event;  ///< "", "goal" or "gave_up"
  };
  using Step = std::function<Decision(const core::Observation&)>;

  /// Subscribes `observation` and advertises `command` under `nh`; `step` is called once per tick.
  RobotLink(ros::NodeHandle nh, Step step);

  /// Asks the simulator to (re)spawn the robot at home; the first observation follows.
  void hello();
  /// Stops answering (the robot is finished).
  void stop()
  {
    stopped_ = true;
  }

private:
  void onObservation(const Observation::ConstPtr& msg);

  ros::Publisher command_pub_;
  ros::Subscriber observation_sub_;
  Step step_;
  uint32_t answered_ = 0;  ///< the last tick answered; a repeated observation is not answered twice
  bool answered_event_ = false;
  bool spawned_ = false;
  bool stopped_ = false;
};

/// One follower tick as a decision (no event: the caller decides what done() means for it).
RobotLink::Decision followerStep(core::Follower& follower, const core::Observation& obs);

}  // namespace lm_nav

#endif  // LM_NAV_ROS_ROBOT_LINK_H
