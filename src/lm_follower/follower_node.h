// lm_follower: the follower as a ROS node. It takes a packed route from the `route` topic (or
// `route_compact`, whichever comes first) or from the route store and drives the core's follower mission: the route to
// the target, then, with ~homing, home by the reversed route.
#ifndef LM_NAV_FOLLOWER_FOLLOWER_NODE_H
#define LM_NAV_FOLLOWER_FOLLOWER_NODE_H

#include <ros/ros.h>

#include <memory>

#include "lm_nav/GetRoute.h"
#include "lm_nav/PackedRoute.h"
#include "lm_nav/Trial.h"
#include "lm_nav/core/mission.h"
#include "lm_nav/ros/compact_route.h"
#include "lm_nav/ros/conversions.h"
#include "lm_nav/ros/names.h"
#include "lm_nav/ros/node_main.h"
#include "lm_nav/ros/robot_link.h"

namespace lm_nav
{
class FollowerNode
{
public:
  FollowerNode(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh), params_(readTrialParams(pnh)), seed_(readSeed(pnh)), index_(readRobotIndex(pnh)), goals_(readGoals(pnh))
  {
    warnUnknownParams(pnh, {"seed", "robot_index", "target_colour", "nest_colour", "route_source", "route_id",
                            "route_timeout", "route_give_up", "landmarks_from"});
    // A new trial (the simulator's reset): the next route starts a new mission with its seed.
    trial_sub_ = nh.subscribe<Trial>(names::kTrial, 1,
                                     [this](const Trial::ConstPtr& t)
                                     {
                                       if (t->number <= trial_)
                                         return;
                                       trial_ = t->number;
                                       seed_ = t->seed;
                                       mission_.reset();
                                     });
    const std::string source = readString(pnh, "route_source", "topic");
    link_ = std::make_unique<RobotLink>(
        nh, "lm_follower", core::Role::Follower, index_, [this](const core::Observation& obs) { return step(obs); },
        readLandmarksFrom(pnh));
    if (source == "topic")
    {
      route_sub_ = nh.subscribe(names::kRoute, 1, &FollowerNode::onRoute, this);
      compact_sub_ = nh.subscribe(names::kRouteCompact, 1, &FollowerNode::onCompactRoute, this);
      ROS_INFO("lm_follower: waiting for a route on %s", route_sub_.getTopic().c_str());
      // A bag or a scout without a route would otherwise leave it waiting without a word.
      const double patience = readNumber(pnh, "route_timeout", 5.0);
      if (!(patience > 0.0))
        throw std::invalid_argument(core::paramError("~route_timeout", patience, "must be > 0"));
      const double give_up = readNumber(pnh, "route_give_up", 0.0);
      if (!(give_up >= 0.0))
        throw std::invalid_argument(core::paramError("~route_give_up", give_up, "must be >= 0"));
      const ros::WallTime since = ros::WallTime::now();
      wait_timer_ = nh.createWallTimer(
          ros::WallDuration(patience),
          [this, patience, give_up, since](const ros::WallTimerEvent&)
          {
            if (mission_)
              return;
            const double waited = (ros::WallTime::now() - since).toSec();
            // Wall time: the world's clock may not run while this node waits (no trial yet); a
            // paced run's scout may still be searching.
            ROS_WARN("lm_follower: no route on %s or %s after %.0f s of wall time", route_sub_.getTopic().c_str(),
                     compact_sub_.getTopic().c_str(), waited);
            if (give_up > 0.0 && waited >= give_up)
            {
              // A launch that replays a bag without a route ends, with a failure.
              ROS_ERROR("lm_follower: giving up after %.0f s of wall time without a route (~route_give_up)", give_up);
              gave_up_ = true;
              ros::requestShutdown();
            }
          });
    }
    else if (source == "store")
    {
      fetch(readString(pnh, "route_id", ""));
    }
    else
    {
      throw std::invalid_argument(core::paramTextError("~route_source", source, "expected topic or store"));
    }
  }

  /// 1 when it gave up waiting for a route (~route_give_up), else 0: the node's exit status.
  int exitStatus() const
  {
    return gave_up_ ? 1 : 0;
  }

private:
  void fetch(const std::string& id)
  {
    const std::string service = nh_.resolveName(names::kGetRoute);
    ROS_INFO("lm_follower: asking %s for route '%s'", service.c_str(), id.c_str());
    ros::service::waitForService(service);
    GetRoute srv;
    srv.request.id = id;
    if (!ros::service::call(service, srv) || !srv.response.found)
      throw std::runtime_error("no route '" + id + "' from the store: " + srv.response.message);
    start(srv.response.route);
  }

  void onRoute(const PackedRoute::ConstPtr& msg)
  {
    if (mission_)
    {
      ROS_INFO("lm_follower: already following a route; the new one is ignored");
      return;
    }
    start(*msg);
  }

  void onCompactRoute(const CompactRoute::ConstPtr& msg)
  {
    if (mission_)
      return;  // the same route came as PackedRoute first
    try
    {
      start(packedMsgOf(*msg));
    }
    catch (const MessageError& e)
    {
      ROS_ERROR("lm_follower: compact route rejected: %s", e.what());
    }
  }

  void start(const PackedRoute& msg)
  {
    core::PackedRoute route;
    try
    {
      route = fromMsg(msg);
    }
    catch (const MessageError& e)
    {
      ROS_ERROR("lm_follower: route '%s' rejected: %s", msg.id.c_str(), e.what());
      return;
    }
    // Home is the other way along whatever was followed.
    std::vector<core::PlanStep> plan = core::followerPlan(route, params_.follower, msg.reversed);
    std::vector<core::PlanStep> homing = core::followerPlan(route, params_.follower, !msg.reversed);
    core::MissionGoals goals = goals_;
    goals.target_colour = route.targetColour();
    const int scout_steps = static_cast<int>(msg.scout_steps);
    mission_ = core::followerMission(params_, goals, std::move(plan), std::move(homing), scout_steps, seed_, index_);
    wait_timer_.stop();
    ROS_INFO("lm_follower: following a route of %zu records to '%s' (budget %d steps)", route.size(),
             goals.target_colour.c_str(), params_.followerBudget(scout_steps));
    link_->hello();
  }

  core::MissionStep step(const core::Observation& obs)
  {
    if (!mission_)
      return core::MissionStep();  // an observation of the last trial, after a reset: not answered
    const core::MissionStep s = mission_->step(obs);
    if (mission_->over())
      link_->stop();
    return s;
  }

  ros::NodeHandle nh_;
  core::TrialParams params_;
  uint64_t seed_;
  uint32_t index_;
  core::MissionGoals goals_;
  ros::Subscriber route_sub_;
  ros::Subscriber compact_sub_;
  ros::WallTimer wait_timer_;
  bool gave_up_ = false;
  std::unique_ptr<RobotLink> link_;
  std::unique_ptr<core::Mission> mission_;
  uint32_t trial_ = 0;  ///< the simulator's last trial number seen on /trial
  ros::Subscriber trial_sub_;
};

}  // namespace lm_nav

#endif  // LM_NAV_FOLLOWER_FOLLOWER_NODE_H
