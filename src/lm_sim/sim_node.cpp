#include "sim_node.h"

#include <nav_msgs/OccupancyGrid.h>
#include <rosgraph_msgs/Clock.h>
#include <visualization_msgs/MarkerArray.h>

#include <boost/make_shared.hpp>

#include <algorithm>

#include "lm_nav/Observation.h"
#include "lm_nav/Trial.h"
#include "lm_nav/TrialResult.h"
#include "lm_nav/core/streams.h"
#include "lm_nav/lab/generator.h"
#include "lm_nav/lab/output_files.h"
#include "lm_nav/lab/world_io.h"
#include "lm_nav/ros/conversions.h"
#include "lm_nav/ros/graph.h"
#include "lm_nav/ros/names.h"
#include "lm_nav/ros/node_main.h"
#include "lm_nav/ros/perception.h"
#include "lm_nav/ros/trial_result.h"
#include "lm_nav/vision/camera.h"

namespace lm_nav
{
SimNode::SimNode(ros::NodeHandle nh, ros::NodeHandle pnh)
  : nh_(nh), options_(readSimOptions(pnh)), world_(std::move(options_.world)), seed_(options_.seed)
{
  clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>(names::kClock, names::kLockstepQueue);
  tf_pub_ = nh_.advertise<tf2_msgs::TFMessage>("/tf", names::kLockstepQueue);
  route_markers_pub_ = nh_.advertise<visualization_msgs::MarkerArray>(names::kRouteMarkers, 1, true);
  map_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>(names::kMap, 1, true);
  markers_pub_ = nh_.advertise<visualization_msgs::MarkerArray>(names::kLandmarks, 1, true);
  result_pub_ = nh_.advertise<TrialResult>(names::kResult, 1, true);
  start_srv_ = pnh.advertiseService<std_srvs::Trigger::Request, std_srvs::Trigger::Response>(
      "start",
      [this](std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res)
      {
        res.success = !started_;
        res.message = started_ ? "already started" : "started";
        if (!started_)
          start();
        return true;
      });
  trial_pub_ = nh_.advertise<Trial>(names::kTrial, 1, true);
  reset_srv_ = pnh.advertiseService("reset", &SimNode::onReset, this);
  load_world_srv_ = pnh.advertiseService("load_world", &SimNode::onLoadWorld, this);
  for (const RobotEntry& entry : options_.robots)
    addRobot(entry);
  publishWorld();
  publishClock();
  // Until the first tick, /clock is repeated: nodes and recorders that wait for a valid time (rosbag
  // record does) start before the trial does.
  gate_timer_ = nh_.createWallTimer(ros::WallDuration(0.05),
                                    [this](const ros::WallTimerEvent&)
                                    {
                                      if (started_)
                                        return;
                                      publishClock();
                                      if (!options_.wait_for_start && waitingFor().empty())
                                        start();
                                    });
  watchdog_timer_ = nh_.createWallTimer(ros::WallDuration(options_.command_timeout), &SimNode::watchdog, this);
  ROS_INFO("lm_sim: %d x %d %s world, %zu landmarks, %zu robots, seed %lu", world_.width(), world_.height(),
           core::toString(world_.topology()), world_.landmarks().size(), robots_.size(),
           static_cast<unsigned long>(seed_));
}

void SimNode::addRobot(const RobotEntry& entry)
{
  auto r = std::make_unique<Robot>();
  const std::string& name = entry.name;
  r->name = name;
  r->role = entry.role;
  r->index = entry.index;
  r->scout = entry.scout;
  Robot& robot = *r;
  ros::NodeHandle rnh(nh_, name);
  robot.out = std::make_unique<RobotPublisher>(rnh, name, options_);
  robot.command_sub = rnh.subscribe<Command>(names::kCommand, names::kCommandInQueue,
                                             [this, &robot](const Command::ConstPtr& msg) { onCommand(msg, robot); });
  if (robot.role == core::Role::Scout)
  {
    auto keep = [this, &robot](const PackedRoute::ConstPtr& m)
    {
      robot.route = m;
      robot.plan.clear();
      try
      {
        robot.plan = planOf(*m, trial_.follower);
      }
      catch (const MessageError& e)
      {
        // Only rviz's markers need it: the trial's figures go on without.
        ROS_ERROR("lm_sim: %s's route is not drawn: %s", robot.name.c_str(), e.what());
      }
      publishRouteMarkers();
      finishOnceRoutesAreIn();
    };
    robot.route_sub = rnh.subscribe<PackedRoute>(names::kRoute, 1, keep);
    robot.unfinished_sub = rnh.subscribe<PackedRoute>(names::kUnfinishedRoute, 1, keep);
  }
  robots_.push_back(std::move(r));
}

const SimNode::Robot* SimNode::robotNamed(const std::string& name) const
{
  for (const auto& r : robots_)
  {
    if (r->name == name)
      return r.get();
  }
  return nullptr;
}

bool SimNode::robotsConnected() const
{
  for (const auto& r : robots_)
  {
    if (r->command_sub.getNumPublishers() == 0 || r->out->observationSubscribers() == 0)
      return false;
    // Robots that see through lm_perception: it must hear the first frame.
    if (!options_.publish_landmarks && r->out->cameraSubscribers() == 0)
      return false;
  }
  return true;
}

std::string SimNode::waitingFor() const
{
  if (!robotsConnected())
    return "every robot in ~robots must connect";
  // A node that subscribes to /clock first and to the rest after (rosbag record does, topic by
  // topic) would miss the start of the run if the gate waited only for its /clock.
  for (const std::string& name : options_.wait_for)
  {
    const std::string gap = subscriptionGap(name);
    if (!gap.empty())
      return "~wait_for: " + gap;
  }
  return "";
}

void SimNode::start()
{
  started_ = true;
  ROS_INFO("lm_sim: started at tick %lu", static_cast<unsigned long>(tick_));
  publishClock();
  for (const auto& r : robots_)
  {
    if (r->hello_pending)
    {
      r->hello_pending = false;
      spawn(*r);
      publish(*r);
    }
  }
}

void SimNode::spawn(Robot& robot)
{
  core::SimParams sim = trial_.sim;
  // The same camera as headless, its frames kept for the robot's camera topic.
  if (options_.publish_images)
    sim.locator = vision::cameraLocator(
        sim.camera, sim.sensors, nullptr, nullptr,
        [&robot](const cv::Mat& frame)
        {
          // Straight into a new message: one copy of the frame.
          robot.out->image() = boost::make_shared<sensor_msgs::Image>(imageMsg(frame, std_msgs::Header()));
        });
  robot.sim = std::make_unique<core::Simulator>(world_, sim, core::robotStreams(seed_, robot.role, robot.index).sensor);
  robot.id = robot.sim->addRobot(core::poseAt(world_.home().cell, world_.home().heading_deg));
  robot.state = State::Active;
  robot.answer.reset();
  robot.steps = 0;
  robot.legs = core::LegRecorder();
  robot.event = core::MissionEvent::None;
  robot.out->reset();
  robot.moved = false;
  ROS_INFO("lm_sim: %s spawned at home (%d, %d) at tick %lu", robot.name.c_str(), world_.home().cell.x,
           world_.home().cell.y, static_cast<unsigned long>(tick_));
}

/// Why a hello on `robot`'s command topic comes from a controller set up for another robot ("" when
/// it does not): its role, or its ~robot_index, which picks its streams, is not the entry's.
std::string SimNode::helloMismatch(const Command& hello, const Robot& robot)
{
  const bool scout = robot.role == core::Role::Scout;
  const char* role = scout ? "scout" : "follower";
  const uint8_t expected = scout ? Command::ROLE_SCOUT : Command::ROLE_FOLLOWER;
  if (hello.role != expected)
  {
    const char* said = hello.role == Command::ROLE_SCOUT      ? "a scout"
                       : hello.role == Command::ROLE_FOLLOWER ? "a follower"
                                                              : "no role";
    return std::string("it is a ") + role + " in ~robots, and its controller is " + said;
  }
  if (hello.robot_index != robot.index)
    return "its controller's ~robot_index is " + std::to_string(hello.robot_index) + ", and it is " + role + " " +
           std::to_string(robot.index) + " in ~robots (counted from 0 among the " + role +
           "s, in list order): set that controller's ~robot_index to " + std::to_string(robot.index);
  return "";
}

void SimNode::onCommand(const Command::ConstPtr& msg, Robot& robot)
{
  robot.last_heard = ros::WallTime::now();
  if (over_)
    return;
  if (msg->tick == 0)
  {
    const std::string wrong = helloMismatch(*msg, robot);
    if (!wrong.empty())
    {
      ROS_ERROR("lm_sim: %s: hello refused (the robot stays unspawned): %s", robot.name.c_str(), wrong.c_str());
      return;
    }
    // A robot joins between ticks, never in the middle of one, so that it joins at the same tick in
    // every run: at the start, at the next tick, or at once while the world waits for it.
    const bool between_ticks = holding() || std::none_of(robots_.begin(), robots_.end(),
                                                         [](const auto& r) { return r->state == State::Active; });
    if (started_ && between_ticks)
    {
      spawn(robot);
      publish(robot);
    }
    else
    {
      robot.hello_pending = true;
    }
    return;
  }
  if (robot.state != State::Active || robot.answer || msg->tick != robot.tick)
  {
    ROS_WARN("lm_sim: %s: command for tick %u ignored (expected tick %u)", robot.name.c_str(), msg->tick, robot.tick);
    return;
  }
  try
  {
    actionFromMsg(msg->action);
    eventFromMsg(msg->event);
  }
  catch (const MessageError& e)
  {
    ROS_ERROR("lm_sim: %s: command rejected: %s", robot.name.c_str(), e.what());
    return;
  }
  robot.answer = msg;
  tryStep();
}

/// A follower not yet spawned whose scout has found the target holds the world: it joins once it
/// has the route, at the same tick in every run.
bool SimNode::holding() const
{
  for (const auto& r : robots_)
  {
    if (r->state != State::Waiting || r->scout.empty())
      continue;
    const Robot* scout = robotNamed(r->scout);
    if (scout && scout->found)
      return true;
  }
  return false;
}

void SimNode::tryStep()
{
  bool any_active = false;
  for (const auto& r : robots_)
  {
    if (r->state != State::Active)
      continue;
    if (!r->answer)
      return;
    any_active = true;
  }
  if (any_active && !holding())
    step();
}

/// With ~robots_are_obstacles, each spawned robot's simulator learns the cells the others hold, as
/// they stand at this point of the tick, so that every robot sees the same world in every run.
void SimNode::shareCells()
{
  if (!options_.robots_are_obstacles)
    return;
  std::vector<core::Cell> cells;
  for (const auto& r : robots_)
  {
    if (r->sim)
      cells.push_back(core::World::cellOf(r->sim->pose(r->id).x, r->sim->pose(r->id).y));
  }
  size_t k = 0;
  for (const auto& r : robots_)
  {
    if (!r->sim)
      continue;
    std::vector<core::Cell> others = cells;
    others.erase(others.begin() + static_cast<std::ptrdiff_t>(k++));
    r->sim->setOccupied(std::move(others));
  }
}

void SimNode::step()
{
  shareCells();
  for (const auto& r : robots_)
  {
    if (r->state == State::Active)
      settle(*r);
  }
  ++tick_;
  if (options_.step_delay > 0.0)
    ros::WallDuration(options_.step_delay).sleep();
  publishClock();
  for (const auto& r : robots_)
  {
    if (r->hello_pending)
    {
      r->hello_pending = false;
      spawn(*r);
    }
  }
  for (const auto& r : robots_)
  {
    if (r->state != State::Waiting)
      publish(*r);
  }
  checkOver();
}

/// Carries out a robot's answer for this tick and keeps its legs' figures as the headless run does.
void SimNode::settle(Robot& robot)
{
  const Command& c = *robot.answer;
  robot.answer.reset();
  robot.event = eventFromMsg(c.event);
  if (robot.role == core::Role::Follower && c.current_point != robot.current_point)
  {
    robot.current_point = c.current_point;
    publishRouteMarkers();
  }
  const bool outbound = robot.legs.outbound();
  const core::Leg leg_now = outbound ? core::Leg::Outbound : core::Leg::Homing;
  const auto reached = [&]
  {
    const core::LegGoal goal = core::legGoal(world_, trial_, robot.role, leg_now);
    return robot.sim->reached(robot.id, goal.cell, goal.reach);
  };
  if (robot.legs.record(c.searching, robot.event, c.over, reached) == core::LegTick::Acted)
  {
    robot.action = actionFromMsg(c.action);
    robot.sim->apply(robot.id, robot.action);
    robot.sim->advance();
    robot.moved = true;
    ++robot.steps;
  }
  else
  {
    const core::Episode& leg = outbound ? robot.legs.run().outbound : robot.legs.run().homing;
    ROS_INFO("lm_sim: %s: event '%s' after %d steps, %u since spawning (reached %s: %s)", robot.name.c_str(),
             core::toString(robot.event), leg.steps, robot.steps, outbound ? "the target" : "home",
             leg.done ? "yes" : "no");
    if (robot.role == core::Role::Scout && outbound && robot.event == core::MissionEvent::Found)
      robot.found = true;
    if (robot.role == core::Role::Scout && outbound && robot.event == core::MissionEvent::GaveUp)
      robot.gave_up = true;
  }
  if (c.over)
    robot.state = State::Done;
}

void SimNode::publishClock()
{
  rosgraph_msgs::Clock clock;
  clock.clock.fromSec(static_cast<double>(tick_) * options_.tick_period);
  clock_pub_.publish(clock);
}

void SimNode::publish(Robot& robot)
{
  shareCells();  // robots spawned or moved since the last observation
  ros::Time now;
  now.fromSec(static_cast<double>(tick_) * options_.tick_period);
  const core::Observation obs = robot.sim->observe(robot.id);
  robot.tick = static_cast<uint32_t>(obs.tick);
  RobotTick t;
  // A shared pointer: a robot in the same process (a nodelet) gets it without a copy.
  t.observation = boost::make_shared<Observation>(toMsg(obs));
  t.observation->header.stamp = now;
  t.observation->header.frame_id = frames_.baseOf(robot.name);
  if (!options_.publish_landmarks)
    t.observation->landmarks.clear(), t.observation->objects.clear();
  t.pose = robot.sim->pose(robot.id);
  t.carried_out = robot.moved ? robot.action : core::Action::Stop;
  t.bump = obs.bump;
  robot.moved = false;
  t.steps = robot.steps;
  t.event = robot.event;
  t.active = robot.state == State::Active;
  t.done = robot.state == State::Done;
  t.at_target = world_.target() && robot.sim->reached(robot.id, world_.target()->cell, trial_.follower.reach);
  t.at_home = robot.sim->reached(robot.id, world_.home().cell, trial_.follower.reach);
  robot.out->publish(t, tf_pub_);
}

void SimNode::checkOver()
{
  if (over_ || holding())
    return;
  bool any_done = false;
  for (const auto& r : robots_)
  {
    if (r->state == State::Active)
      return;
    any_done = any_done || r->state == State::Done;
  }
  if (!any_done)
    return;
  over_ = true;
  figures_pending_ = true;
  finishOnceRoutesAreIn();
}

/// A route (or an unfinished one) was published before its scout's Found (GaveUp) answer, on a
/// connection of its own, and may come after it: the figures go out once every such route is in
/// (called again as each arrives).
void SimNode::finishOnceRoutesAreIn()
{
  if (!figures_pending_)
    return;
  for (const auto& r : robots_)
  {
    if ((r->found || r->gave_up) && !r->route)
      return;
  }
  figures_pending_ = false;
  finish();
}

lab::TrialResult SimNode::tally(const Robot* scout, bool all_followers) const
{
  lab::TrialResult r;
  r.seed = seed_;
  for (const auto& robot : robots_)
  {
    const bool chosen = scout ? robot.get() == scout : robot->role == core::Role::Scout;
    if (!chosen || robot->state == State::Waiting)
      continue;
    lab::setScoutFigures(r, robot->legs.run());
    if (robot->route)
    {
      r.raw_points = robot->route->raw_points;
      r.packed_points = robot->route->entries.size();
    }
    break;
  }
  for (const auto& robot : robots_)
  {
    if (robot->role == core::Role::Scout || robot->state == State::Waiting)
      continue;
    if (!all_followers && (!scout || robot->scout != scout->name))
      continue;
    r.followers.push_back(outcomeOf(*robot, r.scout_steps));
  }
  return r;
}

/// A follower's figures as the headless trial counts them; `scout_steps` for the paper's
/// accounting (success within what the scout left of max_ticks).
lab::FollowerOutcome SimNode::outcomeOf(const Robot& follower, int scout_steps) const
{
  return lab::followerOutcome(lab::FollowerKind::Route, follower.legs.run(), scout_steps, trial_.max_ticks);
}

/// Every robot of ~robots by name, in list order, whatever it did; with several scouts, the CSV
/// rows of each scout's followers carry that scout's figures.
void SimNode::nameRobots(TrialResult& msg) const
{
  msg.scouts.clear();
  msg.followers.clear();
  std::string csv = lab::trialCsvHeader() + "\n";
  size_t scouts = 0;
  for (const auto& robot : robots_)
  {
    const bool spawned = robot->state != State::Waiting;
    if (robot->role == core::Role::Scout)
    {
      ++scouts;
      // Its figures and its own followers', as a headless trial of it alone has them.
      lab::TrialResult mine = tally(robot.get(), false);
      ScoutResult s;
      s.robot = robot->name;
      s.spawned = spawned;
      s.found = mine.scout_found;
      s.gave_up = spawned && robot->gave_up;
      s.steps = static_cast<uint32_t>(mine.scout_steps);
      s.raw_points = static_cast<uint32_t>(mine.raw_points);
      s.packed_points = static_cast<uint32_t>(mine.packed_points);
      s.route_class = lab::toString(mine.route_class);
      s.home_run = mine.scout_home_run;
      s.homed = mine.scout_homed;
      s.home_steps = static_cast<uint32_t>(mine.scout_home_steps);
      msg.scouts.push_back(s);
      if (!mine.scout_found)
        mine.followers.clear();  // as lm_trial --csv
      csv += lab::trialCsvRows(mine, "trial");
      continue;
    }
    const Robot* scout = robotNamed(robot->scout);
    FollowerResult f = spawned ? toMsg(outcomeOf(*robot, scout ? scout->legs.run().outbound.steps : 0), robot->name)
                               : FollowerResult();  // never started: every figure 0
    f.robot = robot->name;
    f.scout = robot->scout;
    f.spawned = spawned;
    msg.followers.push_back(f);
  }
  if (scouts > 1)
    msg.csv = csv;
  msg.robots_csv = robotsCsv(msg);
}

void SimNode::finish()
{
  const lab::TrialResult r = tally();
  const bool has_scout =
      std::any_of(robots_.begin(), robots_.end(), [](const auto& robot) { return robot->role == core::Role::Scout; });
  // The first scout's figures and lm_trial's CSV; every robot's own entry, named, comes next.
  TrialResult msg = toMsg(r, {}, has_scout);
  nameRobots(msg);
  msg.header.stamp.fromSec(static_cast<double>(tick_) * options_.tick_period);
  msg.trial = trial_number_;
  msg.ticks = static_cast<uint32_t>(tick_ - trial_first_tick_ + 1);
  result_pub_.publish(msg);
  ROS_INFO("lm_sim: trial over at tick %lu: scout %s in %d steps, %zu follower(s)%s", static_cast<unsigned long>(tick_),
           r.scout_found ? "found the target" : "did not find the target", r.scout_steps, r.followers.size(),
           options_.out.empty() ? "" : (", figures in " + options_.out).c_str());
  if (!options_.out.empty() || !options_.robots_out.empty())
  {
    // The figures are on /result already: files that cannot be written are logged, not fatal.
    // Both are written together, or neither.
    try
    {
      lab::OutputFiles files;
      if (!options_.out.empty())
        files.add(options_.out, msg.csv);
      if (!options_.robots_out.empty())
        files.add(options_.robots_out, msg.robots_csv);
      files.commit();
    }
    catch (const std::exception& e)
    {
      ROS_ERROR("lm_sim: the trial's figures are not written: %s", e.what());
    }
  }
  if (!options_.exit_when_over)
    return;
  // Long enough for the latched result to reach the subscribers already connected.
  end_timer_ = nh_.createWallTimer(
      ros::WallDuration(std::max(options_.linger, 0.01)), [](const ros::WallTimerEvent&) { ros::shutdown(); }, true);
}

std::string SimNode::busy() const
{
  const bool on = std::any_of(robots_.begin(), robots_.end(), [](const auto& r) { return r->state != State::Waiting; });
  if (started_ && !over_ && on)
    return "a trial is running (world tick " + std::to_string(tick_) + ")";
  if (over_ && figures_pending_)
    return "the trial's figures are not out yet (a scout's route has not come)";
  // Each robot node hears /trial (latched) before it subscribes to its observation, so a robot
  // connected is one that will hear the trial. /trial's own count would not do: the nodelets of one
  // manager share one subscription.
  if (!robotsConnected() || trial_pub_.getNumSubscribers() == 0)
    return "waiting for every robot in ~robots to connect";
  return "";
}

bool SimNode::onReset(Reset::Request& req, Reset::Response& res)
{
  res.message = busy();
  res.success = res.message.empty();
  if (!res.success)
    return true;
  seed_ = req.seed;
  ++trial_number_;
  for (const auto& r : robots_)
  {
    r->state = State::Waiting;
    r->hello_pending = false;
    r->answer.reset();
    r->found = false;
    r->gave_up = false;
    r->route.reset();
    r->plan.clear();
    r->current_point = -1;
  }
  publishRouteMarkers();
  over_ = false;
  // The next world tick: the clock never goes back, and no stamp of the last trial repeats.
  ++tick_;
  trial_first_tick_ = tick_;
  started_ = true;
  publishClock();
  Trial t;
  t.header.stamp.fromSec(static_cast<double>(tick_) * options_.tick_period);
  t.number = trial_number_;
  t.seed = seed_;
  trial_pub_.publish(t);
  res.number = trial_number_;
  ROS_INFO("lm_sim: trial %u, seed %lu, from world tick %lu", trial_number_, static_cast<unsigned long>(seed_),
           static_cast<unsigned long>(tick_));
  return true;
}

bool SimNode::onLoadWorld(LoadWorld::Request& req, LoadWorld::Response& res)
{
  res.message = busy();
  const bool not_now = !res.message.empty();
  if (res.message.empty())
  {
    try
    {
      if (req.world_file.empty() == req.generate.empty())
        throw std::invalid_argument("give exactly one of 'world_file' and 'generate'");
      core::World w =
          req.world_file.empty() ? core::World(1, 1, core::Topology::Bounded) : lab::loadTrialWorld(req.world_file);
      if (!req.generate.empty())
      {
        lab::GeneratorParams gp;
        lab::applyGeneratorSpec(gp, req.generate);
        lab::useSensors(gp, trial_.sim.sensors);
        core::Rng rng(req.world_seed);
        w = lab::generateWorld(gp, rng);
      }
      if (!w.target())
        throw std::invalid_argument("the world has no target");
      world_ = std::move(w);
      publishWorld();
    }
    catch (const std::exception& e)
    {
      res.message = e.what();
    }
  }
  res.success = res.message.empty();
  // Not now (a batch driver calls until it is taken, while the robots connect) is no fault: said
  // once in a while. A world that cannot be taken is.
  if (!res.success && !not_now)
    ROS_WARN("lm_sim: load_world refused: %s", res.message.c_str());
  else if (!res.success && not_now_said_.due())
    ROS_INFO("lm_sim: load_world not taken yet: %s", res.message.c_str());
  return true;
}

/// The scouts' routes and the records the followers are at, for rviz (`route_markers`, latched),
/// each time one of them changes (a few times a route).
void SimNode::publishRouteMarkers()
{
  std::vector<std::string> route, current;
  for (const auto& r : robots_)
  {
    if (!r->route)
      continue;
    for (const RouteEntry& e : r->route->entries)
      route.push_back(e.colour);
    for (const auto& f : robots_)
    {
      if (f->role == core::Role::Follower && f->scout == r->name && f->current_point >= 0 &&
          static_cast<size_t>(f->current_point) < r->plan.size())
        current.push_back(r->plan[static_cast<size_t>(f->current_point)].colour);
    }
  }
  route_markers_pub_.publish(
      boost::make_shared<visualization_msgs::MarkerArray>(routeMarkers(world_, route, current, frames_)));
}

void SimNode::publishWorld()
{
  map_pub_.publish(mapMsg(world_, frames_));
  markers_pub_.publish(landmarkMarkers(world_, frames_));
}

void SimNode::watchdog(const ros::WallTimerEvent&)
{
  const ros::WallTime now = ros::WallTime::now();
  for (const auto& r : robots_)
  {
    if (r->state == State::Active && !r->answer && (now - r->last_heard).toSec() > options_.command_timeout &&
        r->silence_said.due())
      ROS_WARN("lm_sim: %s has not answered observation %u for %.0f s", r->name.c_str(), r->tick,
               (now - r->last_heard).toSec());
  }
  if (!started_ && waiting_said_.due())
    ROS_WARN("lm_sim: waiting to start (%s)", options_.wait_for_start ? "call ~start" : waitingFor().c_str());
  if (holding() && waiting_said_.due())
    ROS_WARN("lm_sim: the target is found; waiting for every robot in ~robots to say hello");
}

}  // namespace lm_nav
