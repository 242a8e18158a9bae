// lm_scout: the scout as a ROS node. It drives the core's scout mission: Reflex over Walk until the
// target is found, the route packed online and published on `route` (latched), and in the compact
// format on `route_compact` (latched), and stored through the route store's `store_route` service,
// retried until the store acknowledges it (~store, default on); then, with ~homing, home by the
// reversed route. A new trial on /trial (the simulator's reset) starts a new mission with its seed.
#ifndef LM_NAV_SCOUT_SCOUT_NODE_H
#define LM_NAV_SCOUT_SCOUT_NODE_H

#include <ros/ros.h>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "lm_nav/PackedRoute.h"
#include "lm_nav/StoreRoute.h"
#include "lm_nav/Trial.h"
#include "lm_nav/core/mission.h"
#include "lm_nav/core/route_codec.h"
#include "lm_nav/ros/compact_route.h"
#include "lm_nav/ros/conversions.h"
#include "lm_nav/ros/names.h"
#include "lm_nav/ros/node_main.h"
#include "lm_nav/ros/robot_link.h"
#include "lm_nav/ros/wall_throttle.h"

namespace lm_nav
{
class ScoutNode
{
public:
  ScoutNode(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), name_(pnh.getNamespace())
  {
    warnUnknownParams(
        pnh, {"seed", "robot_index", "target_colour", "nest_colour", "store", "wait_for_trial", "landmarks_from"});
    params_ = readTrialParams(pnh);
    goals_ = readGoals(pnh);
    const uint64_t seed = readSeed(pnh);
    index_ = readRobotIndex(pnh);
    store_ = readBool(pnh, "store", true);
    const bool wait_for_trial = readBool(pnh, "wait_for_trial", false);
    route_pub_ = nh.advertise<PackedRoute>(names::kRoute, 1, true);
    compact_pub_ = nh.advertise<CompactRoute>(names::kRouteCompact, 1, true);
    unfinished_pub_ = nh.advertise<PackedRoute>(names::kUnfinishedRoute, 1, true);
    trial_sub_ = nh.subscribe<Trial>(names::kTrial, 1,
                                     [this](const Trial::ConstPtr& t)
                                     {
                                       if (t->number > trial_)
                                       {
                                         trial_ = t->number;
                                         begin(t->seed);
                                       }
                                     });
    // After /trial: the simulator takes a robot that hears its observations for one that hears trials.
    link_ = std::make_unique<RobotLink>(
        nh, "lm_scout", core::Role::Scout, index_, [this](const core::Observation& obs) { return step(obs); },
        readLandmarksFrom(pnh));
    // In a batch (~wait_for_trial) the first mission waits for the simulator's first reset.
    if (!wait_for_trial)
      begin(seed);
  }

private:
  /// A new mission with `seed`, and the hello that spawns the robot for it.
  void begin(uint64_t seed)
  {
    store_timer_.stop();
    // A route's id is its seed and its content (contentId): the same run gives the same id, so the
    // store keeps a relatched or retried route once, and a different route never shares an id.
    source_prefix_ = name_ + "/seed_" + std::to_string(seed);
    mission_ = core::scoutMission(params_, goals_, seed, &scout_, index_);
    link_->hello();
    ROS_INFO("lm_scout: seed %lu, looking for '%s'", static_cast<unsigned long>(seed), goals_.target_colour.c_str());
  }

  core::MissionStep step(const core::Observation& obs)
  {
    const core::MissionStep s = mission_->step(obs);
    if (s.event == core::MissionEvent::Found)
      publishRoute(s.leg_steps);
    if (s.event == core::MissionEvent::GaveUp && s.leg == core::Leg::Outbound)
      publishUnfinished(s.leg_steps);
    if (mission_->over())
      link_->stop();
    return s;
  }

  void publishRoute(int steps)
  {
    const core::PackedRoute route = scout_->packedRoute();
    PackedRoute msg = toMsg(route, false, scout_->rawRoute().size(), steps);
    msg.header.stamp = link_->stamp();
    // Encoded once: the compact route's bytes give both the route's id and route_compact.
    CompactRoute compact;
    bool encoded = false;
    try
    {
      compact = toCompactMsg(route);
      encoded = true;
    }
    catch (const MessageError& e)
    {
      ROS_ERROR("lm_scout: no compact route: %s", e.what());
    }
    // A route the compact format cannot carry: the CRC of its message before the id is set.
    const std::vector<uint8_t> bytes = encoded ? std::vector<uint8_t>() : serialised(msg);
    msg.id = source_prefix_ + "/" + (encoded ? contentId(compact) : crcHex(bytes.data(), bytes.size()));
    route_pub_.publish(msg);
    if (store_)
      storeUntilAcknowledged(msg);
    if (encoded)
    {
      compact.header = msg.header;
      compact_pub_.publish(compact);
    }
    ROS_INFO("lm_scout: route of %zu records (%zu raw triples)", route.size(), scout_->rawRoute().size());
  }

  static std::vector<uint8_t> serialised(const PackedRoute& msg)
  {
    std::vector<uint8_t> bytes(ros::serialization::serializationLength(msg));
    ros::serialization::OStream out(bytes.data(), static_cast<uint32_t>(bytes.size()));
    ros::serialization::serialize(out, msg);
    return bytes;
  }

  /// The simulator judges the trial with the scout's figures even when it found nothing, as the
  /// headless trial counts them.
  void publishUnfinished(int steps)
  {
    PackedRoute msg = toMsg(scout_->packedRoute(), false, scout_->rawRoute().size(), steps);
    msg.header.stamp = link_->stamp();
    unfinished_pub_.publish(msg);
  }

  /// Calls the store until it says the route is on disk; the lockstep goes on meanwhile.
  void storeUntilAcknowledged(const PackedRoute& msg)
  {
    store_srv_.request.route = msg;
    // The node's own handles only: in a nodelet manager the global queue is another thread's.
    store_timer_ = nh_.createWallTimer(ros::WallDuration(0.2), [this](const ros::WallTimerEvent&) { tryStore(); });
    tryStore();
  }

  void tryStore()
  {
    const std::string service = nh_.resolveName(names::kStoreRoute);
    std::string why = "the store is not running";
    if (ros::service::exists(service, false))
    {
      store_srv_.response = StoreRoute::Response();
      if (ros::service::call(service, store_srv_) && store_srv_.response.stored)
      {
        store_timer_.stop();
        ROS_INFO("lm_scout: route '%s' stored%s", store_srv_.response.id.c_str(),
                 store_srv_.response.duplicate ? " (it was already)" : "");
        return;
      }
      why = store_srv_.response.message.empty() ? "the call failed" : store_srv_.response.message;
    }
    if (store_said_.due())
      ROS_WARN("lm_scout: route not stored yet (%s on %s); retrying", why.c_str(), service.c_str());
  }

  ros::NodeHandle nh_;
  std::string name_;  ///< the node's name (a nodelet's own, not its manager's)
  core::TrialParams params_;
  core::MissionGoals goals_;
  uint32_t index_ = 0;
  std::unique_ptr<core::Mission> mission_;
  const core::Scout* scout_ = nullptr;
  uint32_t trial_ = 0;  ///< the simulator's last trial number seen on /trial
  ros::Subscriber trial_sub_;
  bool store_ = true;
  std::string source_prefix_;
  StoreRoute store_srv_;
  ros::WallTimer store_timer_;
  WallThrottle store_said_{10.0};
  std::unique_ptr<RobotLink> link_;
  ros::Publisher route_pub_;
  ros::Publisher compact_pub_;
  ros::Publisher unfinished_pub_;
};

}  // namespace lm_nav

#endif  // LM_NAV_SCOUT_SCOUT_NODE_H
