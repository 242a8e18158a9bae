// Every ROS parameter a node reads goes through these: the trial's parameters (the core's table),
// typed values, and the few shared ones (seed, robot index, goals, names, output paths). A value of
// the wrong type or outside its range stops the node at start with a message naming the parameter
// as '~key' and its value (core::paramError and its kin, the one way a parameter is named).
#ifndef LM_NAV_ROS_PARAMS_H
#define LM_NAV_ROS_PARAMS_H

#include <ros/node_handle.h>

#include <cstdint>
#include <string>
#include <vector>

#include "lm_nav/core/mission.h"
#include "lm_nav/core/param_table.h"
#include "lm_nav/core/trial_params.h"

namespace lm_nav
{
/// "~key": how a private parameter is named in every message.
std::string privateName(const std::string& key);

/// A typed value of an XmlRpc parameter; anything but a number, a string or a boolean is refused.
core::ParamValue paramValue(const XmlRpc::XmlRpcValue& v, const std::string& name);

/// ~key as its type asks, `fallback` when it is not set: "parameter '~key': expected an integer,
/// got a string". A number may be given as an integer.
int readInt(const ros::NodeHandle& pnh, const std::string& key, int fallback);
double readNumber(const ros::NodeHandle& pnh, const std::string& key, double fallback);
bool readBool(const ros::NodeHandle& pnh, const std::string& key, bool fallback);
std::string readString(const ros::NodeHandle& pnh, const std::string& key, const std::string& fallback);

/// Reads every trial parameter the core knows (core::trialParamKeys()) that is set under the
/// private namespace `pnh`, on top of the defaults, and validates the whole. A value of the wrong
/// type is refused. Throws std::invalid_argument naming the parameter ("~cut" ...) and the value.
core::TrialParams readTrialParams(const ros::NodeHandle& pnh);

/// The private parameters under `pnh` that are neither trial parameters nor in `own` (the node's
/// own keys), sorted: a misspelt key would otherwise be ignored without a word.
std::vector<std::string> unknownParams(const ros::NodeHandle& pnh, const std::vector<std::string>& own);
/// Logs a warning naming each of unknownParams(pnh, own).
void warnUnknownParams(const ros::NodeHandle& pnh, const std::vector<std::string>& own);

/// ~seed (or ~key): a non-negative integer, default 1. A seed of 2^31 or more (beyond what an
/// XML-RPC integer holds) is given as its decimal digits in a string, e.g. '18446744073709551615'.
uint64_t readSeed(const ros::NodeHandle& pnh, const std::string& key = "seed");
/// ~robot_index: the robot's number among the robots of its role in one world (the order of that
/// role in lm_sim's ~robots), default 0; it picks the robot's random streams.
uint32_t readRobotIndex(const ros::NodeHandle& pnh);
/// ~target_colour (default "food") and ~nest_colour (default "nest"), each in the route format's
/// colour grammar (what a route and a world file can carry).
core::MissionGoals readGoals(const ros::NodeHandle& pnh);
/// ~landmarks_from: the topic a robot takes its landmarks from (lm_perception's camera/landmarks),
/// or "" (the default) for the simulator's observation's own.
std::string readLandmarksFrom(const ros::NodeHandle& pnh);
/// A list of plain names (no '/'), as the simulator's ~robots and ~wait_for and the store's ~listen
/// take them; anything else is refused, naming the item. `names` when the parameter is not set.
std::vector<std::string> readNames(const ros::NodeHandle& pnh, const std::string& key, std::vector<std::string> names);
/// A path parameter for an output written at the end of a run: checked at start, so that a typo
/// stops the node before the run instead of losing its figures after it. `folder`: the output is a
/// folder (made at the end if missing), else a file. The folder it goes in must exist.
void checkOutputPath(const std::string& key, const std::string& path, bool folder);

}  // namespace lm_nav

#endif  // LM_NAV_ROS_PARAMS_H
