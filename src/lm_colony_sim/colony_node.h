// lm_colony_sim: the foraging colony (lab::Colony) run on ROS, tick by tick, with lm_route_store
// as the shared medium through its services: a route a scout hands over is kept by store_route
// (on disk before the answer) and a forager follows what get_route gives back. Every robot's
// frames go to tf (map -> <robot>/odom -> <robot>/base_link), every delivery to
// colony/deliveries, and the run's figures to colony/result (latched) at the end: the headless
// colony of the same seed and parameters gives the same, tick for tick.
#ifndef LM_NAV_COLONY_SIM_COLONY_NODE_H
#define LM_NAV_COLONY_SIM_COLONY_NODE_H

#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <tf2_msgs/TFMessage.h>
#include <visualization_msgs/MarkerArray.h>

#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lm_nav/ColonyDelivery.h"
#include "lm_nav/ColonyResult.h"
#include "lm_nav/GetRoute.h"
#include "lm_nav/StoreRoute.h"
#include "lm_nav/core/param_text.h"
#include "lm_nav/lab/colony.h"
#include "lm_nav/lab/colony_study.h"
#include "lm_nav/ros/conversions.h"
#include "lm_nav/ros/frames.h"
#include "lm_nav/ros/graph.h"
#include "lm_nav/ros/names.h"
#include "lm_nav/ros/params.h"
#include "lm_nav/ros/wall_throttle.h"

namespace lm_nav
{
/// The route store's services as the colony's medium. A call that fails (the store is down or
/// refuses) is logged and the colony tries again at a later tick.
class StoreMedium : public lab::RouteMedium
{
public:
  /// `run` prefixes every id the colony gives, so that the routes of two runs kept in one store
  /// never share an id.
  StoreMedium(ros::NodeHandle& nh, std::string run)
    : store_(nh.resolveName(names::kStoreRoute)), get_(nh.resolveName(names::kGetRoute)), run_(std::move(run))
  {
  }

  bool keep(const std::string& id, const core::PackedRoute& route) override
  {
    StoreRoute srv;
    srv.request.route = toMsg(route, false, 0, 0, run_ + "/" + id);
    if (!ros::service::call(store_, srv) || !srv.response.stored)
    {
      if (said_.due())
        ROS_WARN("lm_colony_sim: route '%s' not stored (%s); the finder tries again", id.c_str(),
                 srv.response.message.empty() ? "the store did not answer" : srv.response.message.c_str());
      return false;
    }
    ++acknowledged_;
    return true;
  }

  /// Routes the store said it has on disk.
  int acknowledged() const
  {
    return acknowledged_;
  }

  std::optional<core::PackedRoute> fetch(const std::string& id) override
  {
    GetRoute srv;
    srv.request.id = run_ + "/" + id;
    if (!ros::service::call(get_, srv) || !srv.response.found)
    {
      if (said_.due())
        ROS_WARN("lm_colony_sim: route '%s' not to be had (%s); the forager waits", id.c_str(),
                 srv.response.message.empty() ? "the store did not answer" : srv.response.message.c_str());
      return std::nullopt;
    }
    try
    {
      return fromMsg(srv.response.route);
    }
    catch (const std::exception& e)
    {
      ROS_ERROR("lm_colony_sim: route '%s' from the store refused: %s", id.c_str(), e.what());
      return std::nullopt;
    }
  }

private:
  std::string store_, get_, run_;
  int acknowledged_ = 0;
  WallThrottle said_{10.0};
};

class ColonyNode
{
public:
  ColonyNode(ros::NodeHandle& nh, ros::NodeHandle& pnh) : nh_(nh)
  {
    warnUnknownParams(pnh, ownKeys());
    lab::ColonyStudyParams study;
    lab::applyGeneratorSpec(study.world, readString(pnh, "world", lab::kColonyWorld));
    study.world.validate();
    if (study.world.sources < 1)
      throw std::invalid_argument(core::paramError("~world", study.world.sources, "must have sources >= 1"));
    lab::ColonyRunSpec spec;
    spec.seed = seed_ = readSeed(pnh);
    readColonyParams(pnh);
    const double rate = readPacing(pnh);
    lab::WorldGenerator generator;
    world_ = std::make_unique<core::World>(lab::colonyWorld(study, spec, generator));
    if (readBool(pnh, "use_store", true))
      medium_ = std::make_unique<StoreMedium>(nh_, readRunId(pnh));
    colony_ = std::make_unique<lab::Colony>(*world_, lab::colonyRobots(readTrialParams(pnh)), cp_,
                                            lab::ColonyStrategy::Shared, seed_, medium_.get());
    for (int i = 0; i < colony_->robots(); ++i)
      names_.push_back(i < cp_.scouts ? "scout_" + std::to_string(i) : "forager_" + std::to_string(i - cp_.scouts));
    advertise(rate);
    ROS_INFO("lm_colony_sim: %d scouts and %d foragers, %d ticks, seed %lu, routes %s", cp_.scouts, cp_.foragers,
             cp_.ticks, static_cast<unsigned long>(seed_), medium_ ? "through the route store" : "in memory");
  }

  /// A run stopped before its end still says what the store acknowledged (a crash test counts it
  /// against the files on disk).
  ~ColonyNode()
  {
    if (medium_)
      std::fprintf(stderr, "lm_colony_sim: stopped at tick %d; routes acknowledged so far: %d\n", colony_->tick(),
                   medium_->acknowledged());
  }

  int exitStatus() const
  {
    return 0;
  }

private:
  static std::vector<std::string> ownKeys()
  {
    std::vector<std::string> keys = {"seed",          "world",         "scouts",      "foragers",  "ticks",
                                     "budget_factor", "budget_margin", "refine",      "loss",      "policy",
                                     "scouts_idle",   "rate",          "exit_at_end", "use_store", "wait_for",
                                     "run_id",        "tick_period",   "link_rate"};
    for (const std::string& k : frameParamKeys())
      keys.push_back(k);
    return keys;
  }

  /// The colony's own parameters over ColonyParams' defaults.
  void readColonyParams(ros::NodeHandle& pnh)
  {
    cp_.scouts = readInt(pnh, "scouts", cp_.scouts);
    cp_.foragers = readInt(pnh, "foragers", cp_.foragers);
    cp_.ticks = readInt(pnh, "ticks", cp_.ticks);
    cp_.budget_factor = readNumber(pnh, "budget_factor", cp_.budget_factor);
    cp_.budget_margin = readInt(pnh, "budget_margin", cp_.budget_margin);
    cp_.refine = readBool(pnh, "refine", cp_.refine);
    cp_.link.loss = readNumber(pnh, "loss", cp_.link.loss);
    cp_.link_rate = readInt(pnh, "link_rate", cp_.link_rate);
    cp_.policy = lab::routePolicyParam("~policy", readString(pnh, "policy", lab::toString(cp_.policy)));
    cp_.scouts_idle =
        lab::scoutIdleParam("~scouts_idle", readString(pnh, "scouts_idle", lab::toString(cp_.scouts_idle)));
  }

  /// How the run is paced and published (tick period, exit, who to wait for, frames); returns
  /// ~rate.
  double readPacing(ros::NodeHandle& pnh)
  {
    tick_period_ = readNumber(pnh, "tick_period", tick_period_);
    if (!(tick_period_ > 0.0 && tick_period_ <= 3600.0))
      throw std::invalid_argument(core::paramError("~tick_period", tick_period_, "must be in (0, 3600] seconds"));
    const double rate = readNumber(pnh, "rate", 0.0);
    if (!(rate >= 0.0 && rate <= 1e6))
      throw std::invalid_argument(core::paramError("~rate", rate, "must be in 0..1000000 (0: as fast as it runs)"));
    exit_at_end_ = readBool(pnh, "exit_at_end", false);
    for (const std::string& name : readNames(pnh, "wait_for", {}))
      wait_for_.push_back(ros::names::resolve("/" + name));
    frames_ = readFrames(pnh);
    return rate;
  }

  /// The run's name in the store: ~run_id, or by default the start's wall clock (only the
  /// routes' names depend on it).
  static std::string readRunId(ros::NodeHandle& pnh)
  {
    const std::string run = readString(pnh, "run_id", "");
    if (run.find_first_of("/ \t\n") != std::string::npos)
      throw std::invalid_argument(core::paramTextError("~run_id", run, "expected no '/' or space"));
    return run.empty() ? "colony" + std::to_string(ros::WallTime::now().toNSec() / 1000000) : run;
  }

  void advertise(double rate)
  {
    deliveries_pub_ = nh_.advertise<ColonyDelivery>(names::kColonyDeliveries, names::kLockstepQueue);
    result_pub_ = nh_.advertise<ColonyResult>(names::kColonyResult, 1, true);
    tf_pub_ = nh_.advertise<tf2_msgs::TFMessage>("/tf", names::kLockstepQueue);
    clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>(names::kClock, names::kLockstepQueue);
    if (medium_)
    {
      // The store must be up before the first route is handed over.
      ros::service::waitForService(nh_.resolveName(names::kStoreRoute));
      ros::service::waitForService(nh_.resolveName(names::kGetRoute));
    }
    // The world for rviz, latched: what the map and landmarks are, where the food and robots are.
    map_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>(names::kMap, 1, true);
    landmarks_pub_ = nh_.advertise<visualization_msgs::MarkerArray>(names::kLandmarks, 1, true);
    food_pub_ = nh_.advertise<visualization_msgs::MarkerArray>(names::kColonyFood, 1, true);
    robots_pub_ = nh_.advertise<visualization_msgs::MarkerArray>(names::kColonyRobots, 1, true);
    map_pub_.publish(mapMsg(colony_->world(), frames_));
    landmarks_pub_.publish(landmarkMarkers(colony_->world(), frames_));
    robots_pub_.publish(robotMarkers(names_, cp_.scouts, frames_));
    publishFood();
    timer_ = nh_.createWallTimer(ros::WallDuration(rate > 0.0 ? 1.0 / rate : 1e-4),
                                 [this](const ros::WallTimerEvent&) { tick(); });
  }

  /// The food markers, again whenever a unit has been taken.
  void publishFood()
  {
    int64_t left = 0;
    for (const core::FoodSource& f : colony_->world().sources())
      left += f.amount;
    if (left == food_left_)
      return;
    food_left_ = left;
    food_pub_.publish(foodMarkers(colony_->world(), frames_));
  }

  void tick()
  {
    if (colony_->tick() == 0 && !everyoneListens())
    {
      publishClock(1);  // the first tick's time: a node on /clock has a valid time to wait with
      return;
    }
    const size_t before = colony_->result().delivery_ticks.size();
    if (!colony_->step())
      return;
    const ros::Time now = publishClock(colony_->tick());
    publishFrames(now);
    publishFood();
    const auto& ticks = colony_->result().delivery_ticks;
    for (size_t k = before; k < ticks.size(); ++k)
    {
      ColonyDelivery d;
      d.header.stamp = now;
      d.header.frame_id = frames_.map;
      d.tick = static_cast<uint32_t>(ticks[k]);
      d.robot = names_[static_cast<size_t>(colony_->result().delivery_robots[k])];
      deliveries_pub_.publish(d);
    }
    if (colony_->tick() == cp_.ticks)
      finish(now);
  }

  /// Time is the colony's, as the simulator's: tick x ~tick_period on /clock, and every message
  /// of a tick stamped with it (the same seed, the same stamps).
  ros::Time publishClock(int tick)
  {
    rosgraph_msgs::Clock clock;
    clock.clock = ros::Time(0) + ros::Duration(tick * tick_period_);
    clock_pub_.publish(clock);
    return clock.clock;
  }

  /// The first tick waits until every node of ~wait_for (a recorder, a test) hears every topic it
  /// subscribes to, as lm_sim's first tick does: the graph is asked ten times a second.
  bool everyoneListens()
  {
    if (wait_for_.empty())
      return true;
    const ros::WallTime now = ros::WallTime::now();
    if (now < next_look_)
      return false;
    next_look_ = now + ros::WallDuration(0.1);
    for (const std::string& node : wait_for_)
    {
      const std::string gap = subscriptionGap(node);
      if (!gap.empty())
      {
        if (waiting_said_.due())
          ROS_INFO("lm_colony_sim: waiting to start (~wait_for: %s)", gap.c_str());
        return false;
      }
    }
    wait_for_.clear();
    return true;
  }

  void publishFrames(const ros::Time& now)
  {
    tf2_msgs::TFMessage msg;
    std::vector<geometry_msgs::TransformStamped>& tfs = msg.transforms;
    const core::Pose nest = core::poseAt(world_->home().cell, world_->home().heading_deg);
    for (int i = 0; i < colony_->robots(); ++i)
    {
      // The odom frame is where the robot leaves the nest; in the nest, the robot is at it.
      geometry_msgs::TransformStamped odom;
      odom.header.stamp = now;
      odom.header.frame_id = frames_.map;
      odom.child_frame_id = frames_.odomOf(names_[static_cast<size_t>(i)]);
      odom.transform = toMsg(frames_.toTf(nest));
      geometry_msgs::TransformStamped base = odom;
      base.header.frame_id = odom.child_frame_id;
      base.child_frame_id = frames_.baseOf(names_[static_cast<size_t>(i)]);
      const core::Pose pose = colony_->out(i) ? colony_->pose(i) : nest;
      base.transform = toMsg(frames_.toTf(nest).inverseTimes(frames_.toTf(pose)));
      tfs.push_back(odom);
      tfs.push_back(base);
    }
    tf_pub_.publish(msg);
  }

  void finish(const ros::Time& now)
  {
    timer_.stop();
    const lab::ColonyResult& r = colony_->result();
    ColonyResult msg;
    msg.header.stamp = now;
    msg.seed = seed_;
    msg.ticks = static_cast<uint32_t>(r.ticks);
    msg.robots = static_cast<uint32_t>(r.robots);
    for (int t : r.delivery_ticks)
      msg.delivery_ticks.push_back(static_cast<uint32_t>(t));
    msg.scout_trips = static_cast<uint32_t>(r.scout_trips);
    msg.forage_trips = static_cast<uint32_t>(r.forage_trips);
    msg.failed_trips = static_cast<uint32_t>(r.failed_trips);
    msg.lost = static_cast<uint32_t>(r.lost);
    msg.routes_stored = static_cast<uint32_t>(r.routes_stored);
    msg.routes_retired = static_cast<uint32_t>(r.routes_retired);
    msg.door_waits = static_cast<uint32_t>(r.door_waits);
    msg.store_waits = static_cast<uint32_t>(r.store_waits);
    msg.corrupt_followed = static_cast<uint32_t>(r.corrupt_followed);
    msg.link_transfers = static_cast<uint64_t>(r.link_transfers);
    msg.link_delivered = static_cast<uint64_t>(r.link_delivered);
    msg.link_frames_sent = static_cast<uint64_t>(r.link_frames_sent);
    msg.link_damaged = static_cast<uint64_t>(r.link_damaged);
    msg.link_damaged_refused = static_cast<uint64_t>(r.link_damaged_refused);
    msg.link_busy_ticks = static_cast<uint64_t>(r.link_busy_ticks);
    msg.routes_given_up = static_cast<uint32_t>(r.routes_given_up);
    msg.food_per_1000_ticks = r.throughput();
    result_pub_.publish(msg);
    ROS_INFO("lm_colony_sim: %d units delivered in %d ticks (%.2f per 1000), %d routes stored", r.delivered(), r.ticks,
             r.throughput(), r.routes_stored);
    if (exit_at_end_)
      end_timer_ = nh_.createWallTimer(
          ros::WallDuration(1.0), [](const ros::WallTimerEvent&) { ros::shutdown(); }, true);
  }

  ros::NodeHandle nh_;
  lab::ColonyParams cp_;
  uint64_t seed_ = 1;
  bool exit_at_end_ = false;
  std::vector<std::string> wait_for_;
  ros::WallTime next_look_;
  WallThrottle waiting_said_{30.0};
  Frames frames_;
  std::unique_ptr<core::World> world_;
  std::unique_ptr<StoreMedium> medium_;
  std::unique_ptr<lab::Colony> colony_;
  std::vector<std::string> names_;
  ros::Publisher deliveries_pub_;
  ros::Publisher result_pub_;
  ros::Publisher tf_pub_;
  ros::Publisher clock_pub_;
  ros::Publisher map_pub_;
  ros::Publisher landmarks_pub_;
  ros::Publisher food_pub_;
  ros::Publisher robots_pub_;
  int64_t food_left_ = -1;  ///< units left when the food markers were last published
  double tick_period_ = 0.1;
  ros::WallTimer timer_;
  ros::WallTimer end_timer_;
};

}  // namespace lm_nav

#endif  // LM_NAV_COLONY_SIM_COLONY_NODE_H
