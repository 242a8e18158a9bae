// lm_sim: the grid simulator as a ROS node. It owns the world and the robots' true poses; robots
// see only the observations it publishes to them.
#ifndef LM_NAV_SIM_SIM_NODE_H
#define LM_NAV_SIM_SIM_NODE_H

#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>

#include <memory>
#include <string>
#include <vector>

#include "lm_nav/Command.h"
#include "lm_nav/core/mission.h"
#include "lm_nav/core/simulator.h"
#include "lm_nav/core/streams.h"
#include "lm_nav/core/world.h"

namespace lm_nav
{
/// Per robot, a request/response lockstep: the robot sends a Command for the observation it got
/// (tick 0 spawns it at home), the simulator applies it and sends the next observation. Each robot
/// has its own simulator state and noise stream, exactly as a headless run has, so a ROS run and a
/// headless run with the same seed agree; a silent robot holds up nobody.
class SimNode
{
public:
  /// Reads and checks the parameters; throws std::invalid_argument naming a bad one.
  SimNode(ros::NodeHandle nh, ros::NodeHandle pnh);

private:
  struct Robot
  {
    std::string name;
    core::Role role = core::Role::Follower;
    std::unique_ptr<core::Simulator> sim;
    int id = 0;
    uint32_t tick = 0;  ///< the observation tick the robot must answer; 0 before it spawns
    uint32_t steps = 0;
    uint32_t leg_start = 0;  ///< steps at the last event: a leg is find-the-target, or homing
    core::MissionEvent event = core::MissionEvent::None;
    ros::Subscriber command_sub;
    ros::Publisher observation_pub;
    ros::Publisher status_pub;
    ros::Publisher path_pub;
    nav_msgs::Path path;
    ros::WallTime last_heard;
  };

  void onCommand(const Command::ConstPtr& msg, Robot& robot);
  void spawn(Robot& robot);
  void publish(Robot& robot);
  void publishMap();
  void watchdog(const ros::WallTimerEvent&);

  ros::NodeHandle nh_;
  core::World world_;
  core::SimParams params_;
  uint64_t seed_ = 1;
  double reach_ = 2.0;
  double tick_period_ = 0.1;
  double command_timeout_ = 5.0;
  double step_delay_ = 0.0;  ///< wall seconds before each observation (~step_delay)
  uint64_t clock_ticks_ = 0;
  std::vector<std::unique_ptr<Robot>> robots_;
  ros::Publisher clock_pub_;
  ros::Publisher map_pub_;
  ros::Publisher markers_pub_;
  tf2_ros::TransformBroadcaster tf_;
  ros::WallTimer watchdog_timer_;
  ros::WallTimer clock_timer_;
  ros::WallTime ready_at_;  ///< hellos before this wait (~start_delay)
  std::vector<ros::WallTimer> deferred_;
};

}  // namespace lm_nav

#endif  // LM_NAV_SIM_SIM_NODE_H
