// lm_sim: the grid simulator as a ROS node. It owns the world, the robots' true poses and the
// world's clock; robots see only the observations it publishes to them.
#ifndef LM_NAV_SIM_SIM_NODE_H
#define LM_NAV_SIM_SIM_NODE_H

#include <ros/ros.h>
#include <std_srvs/Trigger.h>
#include <tf2_msgs/TFMessage.h>

#include <memory>
#include <set>
#include <string>
#include <vector>

#include "lm_nav/Command.h"
#include "lm_nav/LoadWorld.h"
#include "lm_nav/PackedRoute.h"
#include "lm_nav/Reset.h"
#include "lm_nav/TrialResult.h"
#include "lm_nav/core/mission.h"
#include "lm_nav/core/mission_run.h"
#include "lm_nav/core/simulator.h"
#include "lm_nav/core/streams.h"
#include "lm_nav/core/world.h"
#include "lm_nav/lab/trial.h"
#include "lm_nav/ros/frames.h"
#include "lm_nav/ros/wall_throttle.h"
#include "robot_publisher.h"
#include "sim_params.h"

namespace lm_nav
{
/// One tick counter for the whole world: at world tick W every active robot gets its observation
/// stamped W x ~tick_period and the world moves on to W + 1 only when all of them have answered,
/// so stamps and /clock are the same in every run of a seed. Each robot keeps its own simulator
/// state and noise stream, exactly as a headless run has, so a ROS run and a headless run with the
/// same seed agree step for step.
///
/// Start: the first tick waits until every robot in ~robots is connected and every node in
/// ~wait_for is connected to every publisher of every topic it subscribes to, so that a recorder
/// hears the run from its first tick (or, with ~wait_for_start, until the `~start` service is called).
/// A robot spawns at home when it says hello (a command for tick 0). Once a scout has found the
/// target the world holds until every robot not yet spawned has spawned (a follower starts when
/// it gets the route), so that it joins at the same tick in every run. When every spawned robot's
/// mission is over, the trial's figures go out on `result` (latched) and to ~out as
/// lm_trial --csv writes them, and, with ~exit_when_over, the node ends.
///
/// Batches: once a trial is over, `~load_world` replaces the world and `~reset` starts a new trial
/// with a new seed, announced on /trial to the robot nodes, which restart their missions. The
/// world's clock goes on: a new trial starts at the next world tick, so no stamp repeats.
///
/// Frames (REP-105): map -> <robot>/odom -> <robot>/base_link, in metres and radians (a cell is
/// ~cell_size metres). The odometry is the dead reckoning of the robot's commanded actions, so
/// motion noise shows as drift; map -> odom is the correction from the simulator's true pose, as a
/// simulator publishes its ground truth. Only the simulator knows the truth: the robots see
/// observations only.
///
/// Camera (sensing: camera): each robot's observation is read from the frame its camera renders,
/// as headless. With ~publish_images (the default then) the frame goes out on
/// <robot>/camera/image_raw with camera_info, stamped as the observation; with
/// ~publish_landmarks: false the observations carry no landmarks or objects, which the robots then
/// take from lm_perception (~landmarks_from), and the first tick waits for a subscriber to every
/// camera.
class SimNode
{
public:
  /// Reads and checks the parameters; throws std::invalid_argument naming a bad one.
  SimNode(ros::NodeHandle nh, ros::NodeHandle pnh);

private:
  enum class State
  {
    Waiting,  ///< not spawned yet
    Active,   ///< has an observation to answer at the current world tick
    Done      ///< its mission is over
  };
  struct Robot
  {
    std::string name;
    core::Role role = core::Role::Follower;
    uint32_t index = 0;  ///< its number among the robots of its role: picks its random streams
    std::string scout;   ///< a follower's scout, whose finding it waits for ("" when there is none)
    bool found = false;  ///< a scout has found the target in this trial
    bool gave_up = false;
    PackedRoute::ConstPtr route;       ///< a scout's route (or unfinished route) of this trial
    std::vector<core::PlanStep> plan;  ///< its followers' plan of it, for route_markers (once a route)
    int32_t current_point = -1;        ///< a follower's place in its plan, as its last command said
    ros::Subscriber route_sub;
    ros::Subscriber unfinished_sub;
    std::unique_ptr<core::Simulator> sim;
    int id = 0;
    State state = State::Waiting;
    bool hello_pending = false;  ///< said hello before the start
    uint32_t tick = 0;           ///< the observation tick the robot must answer
    Command::ConstPtr answer;    ///< its answer for the current world tick, if any
    uint32_t steps = 0;          ///< actions carried out since spawning
    core::LegRecorder legs;      ///< its mission's legs as judged here, as runMission keeps them
    core::MissionEvent event = core::MissionEvent::None;
    ros::Subscriber command_sub;
    std::unique_ptr<RobotPublisher> out;  ///< its topics
    bool moved = false;                   ///< carried out an action this tick: the odometer counts it once observed
    core::Action action = core::Action::Stop;
    ros::WallTime last_heard;
    WallThrottle silence_said{30.0};  ///< "has not answered", at most every 30 s
  };

  void addRobot(const RobotEntry& entry);
  const Robot* robotNamed(const std::string& name) const;
  static std::string helloMismatch(const Command& hello, const Robot& robot);
  void onCommand(const Command::ConstPtr& msg, Robot& robot);
  void spawn(Robot& robot);
  void start();
  bool robotsConnected() const;
  std::string waitingFor() const;
  bool holding() const;
  void tryStep();
  void step();
  void shareCells();
  void settle(Robot& robot);
  void publish(Robot& robot);
  void publishClock();
  void checkOver();
  void finishOnceRoutesAreIn();
  void publishRouteMarkers();
  /// The trial's figures as the headless trial has them: `scout`'s (default the first spawned
  /// scout's) and the spawned followers' (all of them, or only `scout`'s).
  lab::TrialResult tally(const Robot* scout = nullptr, bool all_followers = true) const;
  lab::FollowerOutcome outcomeOf(const Robot& follower, int scout_steps) const;
  void nameRobots(TrialResult& msg) const;
  void finish();
  void watchdog(const ros::WallTimerEvent&);
  bool onReset(Reset::Request& req, Reset::Response& res);
  bool onLoadWorld(LoadWorld::Request& req, LoadWorld::Response& res);
  /// Why a new trial or world cannot be taken now, or "" when it can.
  std::string busy() const;
  void publishWorld();

  ros::NodeHandle nh_;
  SimOptions options_;  ///< as started (its world moved into world_, which ~load_world replaces)
  core::World world_;
  const core::TrialParams& trial_ = options_.trial;  ///< as started: no service changes them
  const Frames& frames_ = options_.frames;
  uint64_t seed_ = 1;

  uint64_t tick_ = 1;              ///< the world tick: /clock is tick_ x ~tick_period
  uint64_t trial_first_tick_ = 1;  ///< the world tick the current trial started at
  uint32_t trial_number_ = 0;      ///< 0 for the trial at start, then one more per reset
  bool started_ = false;
  bool over_ = false;
  bool figures_pending_ = false;  ///< the trial is over and its figures wait for a scout's route
  std::vector<std::unique_ptr<Robot>> robots_;
  ros::Publisher clock_pub_;
  ros::Publisher map_pub_;
  ros::Publisher markers_pub_;
  ros::Publisher result_pub_;
  ros::ServiceServer start_srv_;
  ros::ServiceServer reset_srv_;
  ros::ServiceServer load_world_srv_;
  ros::Publisher trial_pub_;
  /// /tf, as tf2_ros::TransformBroadcaster publishes it but with the lockstep's deep queue (the
  /// broadcaster's 100 messages drop transforms for a subscriber across a socket at full speed).
  ros::Publisher tf_pub_;
  ros::Publisher route_markers_pub_;
  ros::WallTimer watchdog_timer_;
  WallThrottle waiting_said_{30.0};  ///< "waiting to start" / "waiting for every robot"
  WallThrottle not_now_said_{10.0};  ///< "load_world not taken yet"
  ros::WallTimer gate_timer_;
  ros::WallTimer end_timer_;
};

}  // namespace lm_nav

#endif  // LM_NAV_SIM_SIM_NODE_H
