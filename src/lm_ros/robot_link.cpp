#include "lm_nav/ros/robot_link.h"

#include <boost/make_shared.hpp>

#include "lm_nav/ros/conversions.h"
#include "lm_nav/ros/names.h"

namespace lm_nav
{
RobotLink::RobotLink(ros::NodeHandle nh, std::string name, core::Role role, uint32_t index, Step step,
                     const std::string& landmarks_from)
  : name_(std::move(name)), role_(role), index_(index), step_(std::move(step))
{
  // Latched: the simulator gets the hello even when it subscribes after it was sent.
  command_pub_ = nh.advertise<Command>(names::kCommand, names::kLockstepQueue, true);
  observation_sub_ = nh.subscribe(names::kObservation, names::kObservationInQueue, &RobotLink::onObservation, this);
  if (!landmarks_from.empty())
    landmarks_sub_ = nh.subscribe(landmarks_from, names::kLockstepQueue, &RobotLink::onLandmarks, this);
}

void RobotLink::hello()
{
  // Published as a shared pointer: a simulator in the same process gets it without a copy.
  const auto c = boost::make_shared<Command>();
  c->header.stamp = stamp_;
  c->tick = 0;
  c->action = Command::STOP;
  c->current_point = -1;
  c->event = Command::EVENT_NONE;
  c->role = role_ == core::Role::Scout ? Command::ROLE_SCOUT : Command::ROLE_FOLLOWER;
  c->robot_index = index_;
  answered_ = 0;
  answered_event_ = false;
  held_.clear();
  spawned_ = true;
  stopped_ = false;
  command_pub_.publish(c);
}

void RobotLink::logEvent(const core::MissionStep& s) const
{
  switch (s.event)
  {
    case core::MissionEvent::None:
      return;
    case core::MissionEvent::Found:
      ROS_INFO("%s: found the target after %d steps", name_.c_str(), s.leg_steps);
      return;
    case core::MissionEvent::Home:
      ROS_INFO("%s: home after %d steps", name_.c_str(), s.leg_steps);
      return;
    case core::MissionEvent::GaveUp:
      ROS_WARN("%s: %s not reached in %d steps", name_.c_str(), s.leg == core::Leg::Homing ? "home" : "the target",
               s.leg_steps);
      return;
  }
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
  if (!landmarks_sub_)
  {
    answer(*msg);
    return;
  }
  // The same tick again (after an event) takes the place of the one held for it, as before.
  if (!held_.empty() && held_.back()->header.stamp == msg->header.stamp)
    held_.back() = msg;
  else
    held_.push_back(msg);
  if (held_.size() > kMaxHeldLandmarks)
  {
    ROS_WARN("%s: observation %u dropped: its landmarks did not come", name_.c_str(), held_.front()->tick);
    held_.pop_front();
  }
  tryMerge();
}

void RobotLink::onLandmarks(const Observation::ConstPtr& msg)
{
  const ros::Time& t = msg->header.stamp;
  if (!merged_.isZero() && t <= merged_)
  {
    ROS_WARN("%s: landmarks stamped %.3f refused: that tick is answered already (a late frame)", name_.c_str(),
             t.toSec());
    return;
  }
  if (!landmarks_.emplace(t, msg).second)
  {
    ROS_WARN("%s: landmarks stamped %.3f refused: a second message for that stamp", name_.c_str(), t.toSec());
    return;
  }
  if (landmarks_.size() > kMaxHeldLandmarks)
  {
    ROS_WARN("%s: landmarks stamped %.3f dropped: no observation of that stamp came", name_.c_str(),
             landmarks_.begin()->first.toSec());
    landmarks_.erase(landmarks_.begin());
  }
  tryMerge();
}

void RobotLink::tryMerge()
{
  while (!held_.empty())
  {
    const auto it = landmarks_.find(held_.front()->header.stamp);
    if (it == landmarks_.end())
      return;
    Observation merged = *held_.front();
    merged.landmarks = it->second->landmarks;
    merged.objects = it->second->objects;
    merged_ = held_.front()->header.stamp;
    landmarks_.erase(landmarks_.begin(), std::next(it));
    held_.pop_front();
    answer(merged);
  }
}

void RobotLink::answer(const Observation& msg)
{
  core::Observation obs;
  try
  {
    obs = fromMsg(msg);
  }
  catch (const MessageError& e)
  {
    ROS_ERROR("%s: observation %u rejected: %s", name_.c_str(), msg.tick, e.what());
    return;
  }
  stamp_ = msg.header.stamp;
  const core::MissionStep s = step_(obs);
  logEvent(s);
  const auto c = boost::make_shared<Command>(commandMsg(s, msg.tick));
  // The answer belongs to the observation's tick: the simulator's clock, not this node's.
  c->header.stamp = stamp_;
  c->over = stopped_;
  answered_ = msg.tick;
  answered_event_ = s.event != core::MissionEvent::None;
  command_pub_.publish(c);
}

}  // namespace lm_nav
