#include "lm_nav/ros/robot_link.h"

#include "lm_nav/ros/conversions.h"

namespace lm_nav
{
RobotLink::RobotLink(ros::NodeHandle nh, Step step) : step_(std::move(step))
{
  // Latched: the simulator gets the hello even when it subscribes after it was sent.
  command_pub_ = nh.advertise<Command>("command", 1000, true);
  observation_sub_ = nh.subscribe("observation", 10, &RobotLink::onObservation, this);
}

void RobotLink::hello()
{
  Command c;
  c.header.stamp = ros::Time::now();
  c.tick = 0;
  c.action = core::toString(core::Action::Stop);
  c.current_point = -1;
  answered_ = 0;
  spawned_ = true;
  command_pub_.publish(c);
}

void RobotLink::onObservation(const Observation::ConstPtr& msg)
{
  // Before our hello, a latched observation is the previous run's: not ours to answer.
  if (!spawned_ || stopped_)
    return;
  // Each tick is answered once, except that after an event the simulator sends the same tick again
  // (it did not move the robot) for whatever the robot does next.
  if (answered_ != 0 && (msg->tick < answered_ || (msg->tick == answered_ && !answered_event_)))
    return;
  core::Observation obs;
  try
  {
    obs = fromMsg(*msg);
  }
  catch (const MessageError& e)
  {
    ROS_ERROR("observation %u rejected: %s", msg->tick, e.what());
    return;
  }
  const Decision d = step_(obs);
  Command c;
  c.header.stamp = ros::Time::now();
  c.tick = msg->tick;
  c.action = core::toString(d.action);
  c.automaton = d.automaton;
  c.state = d.state;
  c.current_point = d.current_point;
  c.event = d.event;
  answered_ = msg->tick;
  answered_event_ = !d.event.empty();
  command_pub_.publish(c);
}

RobotLink::Decision followerStep(core::Follower& follower, const core::Observation& obs)
{
  RobotLink::Decision d;
  d.action = follower.step(obs);
  d.automaton = follower.activeAutomaton();
  d.state = follower.activeState();
  d.current_point = follower.currentPoint();
  return d;
}

}  // namespace lm_nav
