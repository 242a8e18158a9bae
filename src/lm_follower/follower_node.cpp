// lm_follower: the follower as a ROS node. It takes a packed route from the `route` topic or from
// the route store, repeats it to the target and, with ~homing, goes home by the reversed route.
#include <ros/ros.h>

#include <memory>

#include "lm_nav/GetRoute.h"
#include "lm_nav/PackedRoute.h"
#include "lm_nav/core/follower.h"
#include "lm_nav/core/scout.h"
#include "lm_nav/ros/conversions.h"
#include "lm_nav/ros/node_main.h"
#include "lm_nav/ros/robot_link.h"

namespace lm_nav
{
class FollowerNode
{
public:
  FollowerNode(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), params_(readTrialParams(pnh))
  {
    seed_ = readSeed(pnh);
    pnh.param<std::string>("nest_colour", nest_colour_, "nest");
    std::string source;
    pnh.param<std::string>("route_source", source, "topic");
    link_ = std::make_unique<RobotLink>(nh, [this](const core::Observation& obs) { return step(obs); });
    if (source == "topic")
    {
      route_sub_ = nh.subscribe("route", 1, &FollowerNode::onRoute, this);
      ROS_INFO("lm_follower: waiting for a route on %s", route_sub_.getTopic().c_str());
    }
    else if (source == "store")
    {
      std::string id;
      pnh.param<std::string>("route_id", id, "");
      fetch(id);
    }
    else
    {
      throw std::invalid_argument("parameter '~route_source' = '" + source + "': expected topic or store");
    }
  }

private:
  void fetch(const std::string& id)
  {
    const std::string service = "get_route";
    ROS_INFO("lm_follower: asking %s for route '%s'", nh_.resolveName(service).c_str(), id.c_str());
    ros::service::waitForService(nh_.resolveName(service));
    GetRoute srv;
    srv.request.id = id;
    if (!ros::service::call(nh_.resolveName(service), srv) || !srv.response.found)
      throw std::runtime_error("no route '" + id + "' from the store: " + srv.response.message);
    start(srv.response.route);
  }

  void onRoute(const PackedRoute::ConstPtr& msg)
  {
    if (follower_)
    {
      ROS_INFO("lm_follower: already following a route; the new one is ignored");
      return;
    }
    start(*msg);
  }

  void start(const PackedRoute& msg)
  {
    try
    {
      plan_ = planOf(msg);
      route_ = fromMsg(msg);
    }
    catch (const MessageError& e)
    {
      ROS_ERROR("lm_follower: route '%s' rejected: %s", msg.id.c_str(), e.what());
      return;
    }
    budget_ = params_.full_budget ? params_.max_ticks : params_.max_ticks - static_cast<int>(msg.scout_steps);
    follower_ = std::make_unique<core::Follower>(plan_, route_.targetColour(), params_.follower,
                                                 core::Rng(seed_).fork(core::kFollowerControlStream));
    ROS_INFO("lm_follower: following a route of %zu records to '%s' (budget %d steps)", plan_.size(),
             route_.targetColour().c_str(), budget_);
    steps_ = 0;
    link_->hello();
  }

  RobotLink::Decision step(const core::Observation& obs)
  {
    RobotLink::Decision d = followerStep(*follower_, obs);
    if (follower_->done())
    {
      d.event = "goal";
      ROS_INFO("lm_follower: %s after %d steps", homing_ ? "home" : "reached the target", steps_);
      if (!homing_ && params_.homing)
      {
        // The same seeds as a headless trial's follower homing.
        follower_ = std::make_unique<core::Follower>(route_.reversedPlan(), nest_colour_, params_.follower,
                                                     core::Rng(seed_ ^ 0x5bd1e995ULL).fork(core::kHomingControlStream),
                                                     core::turnRoundTicks(params_.sim.kinematics));
        homing_ = true;
        budget_ = params_.max_ticks;
        steps_ = 0;
      }
      else
      {
        link_->stop();
      }
    }
    else if (++steps_ > budget_)
    {
      d.event = "gave_up";
      ROS_WARN("lm_follower: %s not reached in %d steps", homing_ ? "home" : "the target", budget_);
      link_->stop();
    }
    return d;
  }

  ros::NodeHandle nh_;
  core::TrialParams params_;
  uint64_t seed_ = 1;
  std::string nest_colour_;
  ros::Subscriber route_sub_;
  std::unique_ptr<RobotLink> link_;
  std::unique_ptr<core::Follower> follower_;
  std::vector<core::PlanStep> plan_;
  core::PackedRoute route_;
  bool homing_ = false;
  int budget_ = 0;
  int steps_ = 0;
};

}  // namespace lm_nav

int main(int argc, char** argv)
{
  return lm_nav::runNode<lm_nav::FollowerNode>(argc, argv, "lm_follower");
}
