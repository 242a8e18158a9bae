#include "sim_node.h"

#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <rosgraph_msgs/Clock.h>
#include <tf2/LinearMath/Quaternion.h>
#include <visualization_msgs/MarkerArray.h>

#include <boost/make_shared.hpp>
#include <cmath>

#include "lm_nav/Observation.h"
#include "lm_nav/RobotStatus.h"
#include "lm_nav/core/generator.h"
#include "lm_nav/core/scout.h"
#include "lm_nav/core/world_io.h"
#include "lm_nav/ros/conversions.h"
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

/// The noise streams the headless runs use, so that both agree for the same seed.
uint64_t defaultStream(const std::string& robot, size_t index)
{
  if (robot == "scout")
    return core::kScoutSensorStream;
  if (robot == "follower")
    return core::kFollowerSensorStream;
  return 100 + index;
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

  clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 1000);
  map_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("map", 1, true);
  markers_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("landmarks", 1, true);
  for (size_t i = 0; i < names.size(); ++i)
  {
    if (names[i].empty() || names[i].find('/') != std::string::npos)
      throw std::invalid_argument("parameter '~robots' item " + std::to_string(i) + " = '" + names[i] +
                                  "': expected a plain name");
    auto r = std::make_unique<Robot>();
    r->name = names[i];
    r->sensor_stream = defaultStream(names[i], i);
    Robot& robot = *r;
    ros::NodeHandle rnh(nh_, names[i]);
    // Latched both ways: whichever node starts first, the other gets the last message.
    // Deep queues: a recorder must not lose ticks when a trial runs at full speed.
    robot.observation_pub = rnh.advertise<Observation>("observation", 1000, true);
    robot.status_pub = rnh.advertise<RobotStatus>("status", 1000, true);
    robot.path_pub = rnh.advertise<nav_msgs::Path>("path", 1, true);
    robot.command_sub =
        rnh.subscribe<Command>("command", 10, [this, &robot](const Command::ConstPtr& msg) { onCommand(msg, robot); });
    robot.path.header.frame_id = "map";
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
  const core::Rng base(seed_);
  robot.sim = std::make_unique<core::Simulator>(world_, params_, base.fork(robot.sensor_stream));
  robot.id = robot.sim->addRobot(core::poseAt(world_.home().cell, world_.home().heading_deg));
  robot.steps = 0;
  robot.leg_start = 0;
  robot.event.clear();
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
      action = actionFromString(msg->action);
    }
    catch (const MessageError& e)
    {
      ROS_ERROR("lm_sim: %s: command rejected: %s", robot.name.c_str(), e.what());
      return;
    }
    robot.event = msg->event;
    if (!msg->event.empty())
    {
      const bool at_target = world_.target() && robot.sim->reached(robot.id, world_.target()->cell, reach_);
      const bool at_home = robot.sim->reached(robot.id, world_.home().cell, reach_);
      ROS_INFO("lm_sim: %s: event '%s' after %u steps, %u since spawning (at target: %s, at home: %s)",
               robot.name.c_str(), msg->event.c_str(), robot.steps - robot.leg_start, robot.steps,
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
  msg.header.frame_id = robot.name + "/base_link";

  RobotStatus status;
  status.header.stamp = now;
  status.header.frame_id = "map";
  status.robot = robot.name;
  status.tick = robot.tick;
  status.x = pose.x;
  status.y = pose.y;
  status.heading = pose.heading_deg;
  status.steps = robot.steps;
  status.event = robot.event;
  status.at_target = world_.target() && robot.sim->reached(robot.id, world_.target()->cell, reach_);
  status.at_home = robot.sim->reached(robot.id, world_.home().cell, reach_);
  robot.status_pub.publish(status);

  geometry_msgs::TransformStamped tf;
  tf.header.stamp = now;
  tf.header.frame_id = "map";
  tf.child_frame_id = robot.name + "/base_link";
  tf.transform.translation.x = pose.x;
  tf.transform.translation.y = pose.y;
  tf2::Quaternion q;
  q.setRPY(0, 0, pose.heading_deg * M_PI / 180.0);
  tf.transform.rotation.x = q.x();
  tf.transform.rotation.y = q.y();
  tf.transform.rotation.z = q.z();
  tf.transform.rotation.w = q.w();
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
  if (robot.steps % 10 == 0 || !robot.event.empty())
    robot.path_pub.publish(robot.path);

  // Paced for recorders and viewers when asked: at full speed a subscriber that falls behind loses
  // messages. The observation goes last: the robot's answer may come back at once.
  if (step_delay_ > 0.0)
    ros::WallDuration(step_delay_).sleep();
  if (robot.event != "gave_up")
    robot.observation_pub.publish(msg);
}

void SimNode::publishMap()
{
  nav_msgs::OccupancyGrid grid;
  grid.header.frame_id = "map";
  grid.info.resolution = 1.0;
  grid.info.width = static_cast<uint32_t>(world_.width());
  grid.info.height = static_cast<uint32_t>(world_.height());
  grid.info.origin.orientation.w = 1.0;
  grid.data.resize(grid.info.width * grid.info.height);
  for (int y = 0; y < world_.height(); ++y)
  {
    for (int x = 0; x < world_.width(); ++x)
      grid.data[static_cast<size_t>(y) * world_.width() + x] = world_.blocksMovement({x, y}) ? 100 : 0;
  }
  map_pub_.publish(grid);

  visualization_msgs::MarkerArray markers;
  auto marker = [&](int id, const core::Cell& c, double r, double g, double b, const std::string& ns)
  {
    visualization_msgs::Marker m;
    m.header.frame_id = "map";
    m.ns = ns;
    m.id = id;
    m.type = visualization_msgs::Marker::CYLINDER;
    m.action = visualization_msgs::Marker::ADD;
    m.pose.position.x = c.x + 0.5;
    m.pose.position.y = c.y + 0.5;
    m.pose.position.z = 0.5;
    m.pose.orientation.w = 1.0;
    m.scale.x = m.scale.y = 1.0;
    m.scale.z = 1.0;
    m.color.r = static_cast<float>(r);
    m.color.g = static_cast<float>(g);
    m.color.b = static_cast<float>(b);
    m.color.a = 1.0f;
    markers.markers.push_back(m);
  };
  for (size_t i = 0; i < world_.landmarks().size(); ++i)
  {
    const core::Landmark& lm = world_.landmarks()[i];
    marker(static_cast<int>(i), lm.cell, lm.display.r / 255.0, lm.display.g / 255.0, lm.display.b / 255.0, "landmarks");
  }
  if (world_.target())
    marker(0, world_.target()->cell, 0.9, 0.1, 0.1, "target");
  marker(0, world_.home().cell, 0.1, 0.3, 0.9, "home");
  markers_pub_.publish(markers);
}

void SimNode::watchdog(const ros::WallTimerEvent&)
{
  const ros::WallTime now = ros::WallTime::now();
  for (const auto& r : robots_)
  {
    if (r->sim && r->event.empty() && (now - r->last_heard).toSec() > command_timeout_)
      ROS_WARN_THROTTLE(30, "lm_sim: %s has not answered observation %u for %.0f s", r->name.c_str(), r->tick,
                        (now - r->last_heard).toSec());
  }
}

}  // namespace lm_nav
