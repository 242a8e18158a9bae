// lm_scout: the scout as a ROS node. Reflex over Walk until the target is found, the route packed
// online; the packed route is published on `route` (latched); then, with ~homing, home by the
// reversed route.
#include <ros/ros.h>

#include <memory>

#include "lm_nav/PackedRoute.h"
#include "lm_nav/core/follower.h"
#include "lm_nav/core/scout.h"
#include "lm_nav/ros/conversions.h"
#include "lm_nav/ros/node_main.h"
#include "lm_nav/ros/robot_link.h"

namespace lm_nav
{
class ScoutNode
{
public:
  ScoutNode(ros::NodeHandle nh, ros::NodeHandle pnh) : params_(readTrialParams(pnh))
  {
    seed_ = readSeed(pnh);
    pnh.param<std::string>("target_colour", params_.scout.target_colour, "food");
    pnh.param<std::string>("nest_colour", nest_colour_, "nest");
    if (params_.scout.target_colour.empty() || nest_colour_.empty())
      throw std::invalid_argument("parameters '~target_colour' and '~nest_colour' must not be empty");
    scout_ = std::make_unique<core::Scout>(params_.scout, core::Rng(seed_).fork(core::kScoutControlStream));
    route_pub_ = nh.advertise<PackedRoute>("route", 1, true);
    link_ = std::make_unique<RobotLink>(nh, [this](const core::Observation& obs) { return step(obs); });
    link_->hello();
    ROS_INFO("lm_scout: seed %lu, looking for '%s'", static_cast<unsigned long>(seed_),
             params_.scout.target_colour.c_str());
  }

private:
  RobotLink::Decision step(const core::Observation& obs)
  {
    RobotLink::Decision d;
    if (homing_)
    {
      d = followerStep(*homing_, obs);
      if (homing_->done())
      {
        d.event = "goal";
        ROS_INFO("lm_scout: home after %d steps", steps_);
        link_->stop();
      }
      else if (++steps_ > params_.max_ticks)
      {
        d.event = "gave_up";
        ROS_WARN("lm_scout: not home after %d steps", params_.max_ticks);
        link_->stop();
      }
      return d;
    }
    d.action = scout_->step(obs);
    d.automaton = scout_->activeAutomaton();
    d.state = scout_->activeState();
    if (scout_->done())
    {
      d.event = "goal";
      publishRoute();
      if (params_.homing)
      {
        homing_ = std::make_unique<core::Follower>(scout_->packedRoute().reversedPlan(), nest_colour_, params_.follower,
                                                   core::Rng(seed_).fork(core::kHomingControlStream),
                                                   core::turnRoundTicks(params_.sim.kinematics));
        steps_ = 0;
      }
      else
      {
        link_->stop();
      }
    }
    else if (++steps_ > params_.max_ticks)
    {
      d.event = "gave_up";
      ROS_WARN("lm_scout: the target was not found in %d steps", params_.max_ticks);
      link_->stop();
    }
    return d;
  }

  void publishRoute()
  {
    const core::PackedRoute route = scout_->packedRoute();
    PackedRoute msg = toMsg(route, false, scout_->rawRoute().size(), steps_);
    msg.header.stamp = ros::Time::now();
    route_pub_.publish(msg);
    ROS_INFO("lm_scout: found the target after %d steps; route of %zu records (%zu raw triples)", steps_, route.size(),
             scout_->rawRoute().size());
  }

  core::TrialParams params_;
  uint64_t seed_ = 1;
  std::string nest_colour_;
  std::unique_ptr<core::Scout> scout_;
  std::unique_ptr<core::Follower> homing_;
  std::unique_ptr<RobotLink> link_;
  ros::Publisher route_pub_;
  int steps_ = 0;
};

}  // namespace lm_nav

int main(int argc, char** argv)
{
  return lm_nav::runNode<lm_nav::ScoutNode>(argc, argv, "lm_scout");
}
