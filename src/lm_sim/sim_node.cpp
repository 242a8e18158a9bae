#include "sim_node.h"

#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <rosgraph_msgs/Clock.h>
#include <visualization_msgs/MarkerArray.h>

#include <boost/make_shared.hpp>
#include <cmath>

#include "lm_nav/Observation.h"
#include "lm_nav/RobotStatus.h"
#include "lm_nav/core/streams.h"
#include "lm_nav/lab/generator.h"
#include "lm_nav/lab/world_io.h"
#include "lm_nav/ros/conversions.h"
#include "lm_nav/ros/names.h"
#include "lm_nav/ros/node_main.h"

namespace lm_nav
{
namespace
{
core::World loadOrGenerate(const ros::NodeHandle& pnh, double view_range)
{
  std::string file, spec;
  pnh.param<std::string>("world_file", file, "");
  pnh.param<std::string>("generate", spec, "");
  if (file.empty() == spec.empty())
    throw std::invalid_argument("give exactly one of the parameters '~world_file' and '~generate'");
  if (!file.empty())
    return core::loadWorld(file);
  core::GeneratorParams gp;
  core::applyGeneratorSpec(gp, spec);
  gp.view_range = view_range;
  int world_seed = 1;
  pnh.param("world_seed", world_seed, 1);
  if (world_seed < 0)
    throw std::invalid_argument("parameter '~world_seed' = " + std::to_string(world_seed) + ": must be >= 0");
  core::Rng rng(static_cast<uint64_t>(world_seed));
  return core::generateWorld(gp, rng);
}

/// A robot named "scout" is the trial's scout; any other is a follower. Its noise stream is the one
/// the headless runs give that role, so that both agree for the same seed.
core::Role roleOf(const std::string& robot)
{
  return robot == "scout" ? core::Role::Scout : core::Role::Follower;
}
}  // namespace

SimNode::SimNode(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), world_(1, 1, core::Topology::Bounded)
{
  const core::TrialParams tp = readTrialParams(pnh);
  params_ = tp.sim;
  reach_ = tp.follower.reach;
  world_ = loadOrGenerate(pnh, params_.sensors.view_range);
  seed_ = readSeed(pnh);
  pnh.param("tick_period", tick_period_, 0.1);
  if (!(tick_period_ > 0.0))
    throw std::invalid_argument("parameter '~tick_period' = " + std::to_string(tick_period_) + ": must be > 0");
  double start_delay = 0.0;
  pnh.param("start_delay", start_delay, 0.0);
  if (!(start_delay >= 0.0))
    throw std::invalid_argument("parameter '~start_delay' = " + std::to_string(start_delay) + ": must be >= 0");
  ready_at_ = ros::WallTime::now() + ros::WallDuration(start_delay);
  pnh.param("step_delay", step_delay_, 0.0);
  if (!(step_delay_ >= 0.0))
    throw std::invalid_argument("parameter '~step_delay' = " + std::to_string(step_delay_) + ": must be >= 0");
  pnh.param("command_timeout", command_timeout_, 5.0);
  if (!(command_timeout_ > 0.0))
    throw std::invalid_argument("parameter '~command_timeout' = " + std::to_string(command_timeout_) + ": must be > 0");
  std::vector<std::string> names{"scout", "follower"};
  pnh.getParam("robots", names);
  if (names.empty())
    throw std::invalid_argument("parameter '~robots' is empty");

  clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>(names::kClock, names::kLockstepQueue);
  map_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>(names::kMap, 1, true);
  markers_pub_ = nh_.advertise<visualization_msgs::MarkerArray>(names::kLandmarks, 1, true);
  for (size_t i = 0; i < names.size(); ++i)
  {
    if (names[i].empty() || names[i].find('/') != std::string::npos)
      throw std::invalid_argument("parameter '~robots' item " + std::to_string(i) + " = '" + names[i] +
                                  "': expected a plain name");
    auto r = std::make_unique<Robot>();
    r->name = names[i];
    r->role = roleOf(names[i]);
    Robot& robot = *r;
    ros::NodeHandle rnh(nh_, names[i]);
    // Latched both ways: whichever node starts first, the other gets the last message.
    // Deep queues: a recorder must not lose ticks when a trial runs at full speed.
    robot.observation_pub = rnh.advertise<Observation>(names::kObservation, names::kLockstepQueue, true);
    robot.status_pub = rnh.advertise<RobotStatus>(names::kStatus, names::kLockstepQueue, true);
    robot.path_pub = rnh.advertise<nav_msgs::Path>(names::kPath, 1, true);
    robot.command_sub = rnh.subscribe<Command>(names::kCommand, names::kCommandInQueue,
                                               [this, &robot](const Command::ConstPtr& msg) { onCommand(msg, robot); });
    robot.path.header.frame_id = names::kMapFrame;
    robots_.push_back(std::move(r));
  }
  publishMap();
  // Sim time starts at one tick, published until the first robot moves: nodes and recorders that wait
  // for a valid time (rosbag record does) start before the trial does.
  clock_ticks_ = 1;
  clock_timer_ = nh_.createWallTimer(ros::WallDuration(0.1),
                                     [this](const ros::WallTimerEvent&)
                                     {
                                       rosgraph_msgs::Clock clock;
                                       clock.clock.fromSec(clock_ticks_ * tick_period_);
                                       clock_pub_.publish(clock);
                                     });
  watchdog_timer_ = nh_.createWallTimer(ros::WallDuration(command_timeout_), &SimNode::watchdog, this);
  ROS_INFO("lm_sim: %d x %d %s world, %zu landmarks, %zu robots, seed %lu", world_.width(), world_.height(),
           core::toString(world_.topology()), world_.landmarks().size(), robots_.size(),
           static_cast<unsigned long>(seed_));
}

void SimNode::spawn(Robot& robot)
{
  robot.sim = std::make_unique<core::Simulator>(world_, params_, core::robotStreams(seed_, robot.role).sensor);
  robot.id = robot.sim->addRobot(core::poseAt(world_.home().cell, world_.home().heading_deg));
  robot.steps = 0;
  robot.leg_start = 0;
  robot.event = core::MissionEvent::None;
  robot.path.poses.clear();
  ROS_INFO("lm_sim: %s spawned at home (%d, %d)", robot.name.c_str(), world_.home().cell.x, world_.home().cell.y);
}

void SimNode::onCommand(const Command::ConstPtr& msg, Robot& robot)
{
  robot.last_heard = ros::WallTime::now();
  if (msg->tick == 0 && robot.last_heard < ready_at_)
  {
    // Give recorders time to subscribe: a whole trial takes well under a second.
    const Command hello = *msg;
    deferred_.push_back(nh_.createWallTimer(
        ready_at_ - robot.last_heard,
        [this, hello, &robot](const ros::WallTimerEvent&) { onCommand(boost::make_shared<Command>(hello), robot); },
        true));
    return;
  }
  if (msg->tick == 0)
  {
    spawn(robot);
  }
  else
  {
    if (!robot.sim || msg->tick != robot.tick)
    {
      ROS_WARN("lm_sim: %s: command for tick %u ignored (expected tick %u)", robot.name.c_str(), msg->tick, robot.tick);
      return;
    }
    core::Action action;
    try
    {
      action = actionFromMsg(msg->action);
      robot.event = eventFromMsg(msg->event);
    }
    catch (const MessageError& e)
    {
      ROS_ERROR("lm_sim: %s: command rejected: %s", robot.name.c_str(), e.what());
      return;
    }
    if (robot.event != core::MissionEvent::None)
    {
      const bool at_target = world_.target() && robot.sim->reached(robot.id, world_.target()->cell, reach_);
      const bool at_home = robot.sim->reached(robot.id, world_.home().cell, reach_);
      ROS_INFO("lm_sim: %s: event '%s' after %u steps, %u since spawning (at target: %s, at home: %s)",
               robot.name.c_str(), core::toString(robot.event), robot.steps - robot.leg_start, robot.steps,
               at_target ? "yes" : "no", at_home ? "yes" : "no");
      robot.leg_start = robot.steps;
    }
    else
    {
      robot.sim->apply(robot.id, action);
      robot.sim->advance();
      ++robot.steps;
    }
  }
  if (ros::WallTime::now() >= ready_at_)
    clock_timer_.stop();
  ++clock_ticks_;
  rosgraph_msgs::Clock clock;
  clock.clock.fromSec(clock_ticks_ * tick_period_);
  clock_pub_.publish(clock);
  publish(robot);
}

void SimNode::publish(Robot& robot)
{
  const core::Pose& pose = robot.sim->pose(robot.id);
  const ros::Time now = ros::Time::now();

  core::Observation obs = robot.sim->observe(robot.id);
  robot.tick = static_cast<uint32_t>(obs.tick);
  Observation msg = toMsg(obs);
  msg.header.stamp = now;
  msg.header.frame_id = robot.name + names::kBaseLinkSuffix;

  RobotStatus status;
  status.header.stamp = now;
  status.header.frame_id = names::kMapFrame;
  status.robot = robot.name;
  status.tick = robot.tick;
  status.x = pose.x;
  status.y = pose.y;
  status.heading = pose.heading_deg;
  status.steps = robot.steps;
  status.event = toMsg(robot.event);
  status.at_target = world_.target() && robot.sim->reached(robot.id, world_.target()->cell, reach_);
  status.at_home = robot.sim->reached(robot.id, world_.home().cell, reach_);
  robot.status_pub.publish(status);

  const geometry_msgs::TransformStamped tf = poseTransform(pose, robot.name, now);
  tf_.sendTransform(tf);

  geometry_msgs::PoseStamped ps;
  ps.header = tf.header;
  ps.pose.position.x = pose.x;
  ps.pose.position.y = pose.y;
  ps.pose.orientation = tf.transform.rotation;
  robot.path.header.stamp = now;
  robot.path.poses.push_back(ps);
  // The whole path is a growing message: every 10 steps and at events is enough for rviz and keeps
  // bags small.
  const bool event = robot.event != core::MissionEvent::None;
  if (robot.steps % 10 == 0 || event)
    robot.path_pub.publish(robot.path);

  // Paced for recorders and viewers when asked: at full speed a subscriber that falls behind loses
  // messages. The observation goes last: the robot's answer may come back at once.
  if (step_delay_ > 0.0)
    ros::WallDuration(step_delay_).sleep();
  if (robot.event != core::MissionEvent::GaveUp)
    robot.observation_pub.publish(msg);
}

void SimNode::publishMap()
{
  map_pub_.publish(mapMsg(world_));
  markers_pub_.publish(landmarkMarkers(world_));
}

void SimNode::watchdog(const ros::WallTimerEvent&)
{
  const ros::WallTime now = ros::WallTime::now();
  for (const auto& r : robots_)
  {
    if (r->sim && r->event == core::MissionEvent::None && (now - r->last_heard).toSec() > command_timeout_)
      ROS_WARN_THROTTLE(30, "lm_sim: %s has not answered observation %u for %.0f s", r->name.c_str(), r->tick,
                        (now - r->last_heard).toSec());
  }
}

}  // namespace lm_nav
