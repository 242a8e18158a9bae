// lm_sim's parameters: every one read and checked at start, the robots of ~robots among them. A bad
// one stops the node with a message naming it (lm_nav/ros/params.h).
#ifndef LM_NAV_SIM_SIM_PARAMS_H
#define LM_NAV_SIM_SIM_PARAMS_H

#include <ros/node_handle.h>

#include <cstdint>
#include <string>
#include <vector>

#include "lm_nav/core/streams.h"
#include "lm_nav/core/trial_params.h"
#include "lm_nav/core/world.h"
#include "lm_nav/ros/frames.h"

namespace lm_nav
{
/// One entry of ~robots: "name", "name:role" or "name:follower:scout". A bare "scout" is a scout and
/// any other bare name a follower; a follower follows the scout it names, by default the only one.
struct RobotEntry
{
  std::string name;
  core::Role role = core::Role::Follower;
  uint32_t index = 0;  ///< its number among the entries of its role, in list order
  std::string scout;   ///< a follower's scout ("" when the list has no scout)
};

/// The entries of ~robots, each checked: a bad one is refused naming its item and what is wrong.
std::vector<RobotEntry> parseRobotEntries(const std::vector<std::string>& items);

/// Everything lm_sim is started with (doc/ros.md has the table: types, defaults, units).
struct SimOptions
{
  core::World world{1, 1, core::Topology::Bounded};  ///< ~world_file, or ~generate from ~world_seed
  core::TrialParams trial;                           ///< the trial parameters, with a camera for sensing=camera
  Frames frames;
  uint64_t seed = 1;
  std::vector<RobotEntry> robots;
  double tick_period = 0.1;      ///< seconds of world time a tick
  double command_timeout = 5.0;  ///< wall seconds before a silent robot is named
  double step_delay = 0.0;       ///< wall seconds before each world tick's observations
  double linger = 1.0;           ///< wall seconds between the result and the node's end
  bool exit_when_over = true;
  bool wait_for_start = false;
  bool robots_are_obstacles = false;  ///< robots block each other's moves and probes
  bool publish_images = false;        ///< each robot's camera frames on <robot>/camera/image_raw
  bool publish_landmarks = true;      ///< observations carry landmarks (off: lm_perception's)
  std::string out;                    ///< the trial's figures as lm_trial --csv writes them
  std::string robots_out;             ///< one named row per robot
  std::vector<std::string> wait_for;  ///< nodes to be connected before the first tick
};

/// Reads and checks every parameter of lm_sim under `pnh`, warning about unknown ones.
SimOptions readSimOptions(const ros::NodeHandle& pnh);

}  // namespace lm_nav

#endif  // LM_NAV_SIM_SIM_PARAMS_H
