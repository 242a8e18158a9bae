// What every lm_nav node's main() does: start ROS, build the node from its parameters, spin; a bad
// parameter stops the node at start with a message naming it.
#ifndef LM_NAV_ROS_NODE_MAIN_H
#define LM_NAV_ROS_NODE_MAIN_H

#include <ros/ros.h>
#include <sys/stat.h>

#include <cstdint>
#include <exception>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "lm_nav/core/mission.h"
#include "lm_nav/core/route_codec.h"

namespace lm_nav
{
/// A path parameter for an output written at the end of a run: checked at start, so that a typo
/// stops the node before the run instead of losing its figures after it. `folder`: the output is a
/// folder (made at the end if missing), else a file. The folder it goes in must exist.
inline void checkOutputPath(const std::string& param, const std::string& path, bool folder)
{
  const std::string named = "parameter '~" + param + "' = '" + path + "': ";
  struct stat st;
  if (::stat(path.c_str(), &st) == 0)
  {
    if (folder && !S_ISDIR(st.st_mode))
      throw std::invalid_argument(named + "exists and is not a folder");
    if (!folder && S_ISDIR(st.st_mode))
      throw std::invalid_argument(named + "is a folder, not a file");
    return;
  }
  const size_t slash = path.find_last_of('/');
  const std::string parent = slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
  if (::stat(parent.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
    throw std::invalid_argument(named + "the folder '" + parent + "' does not exist");
}

/// ~seed: a non-negative integer, default 1; any other type is refused.
inline uint64_t readSeed(const ros::NodeHandle& pnh)
{
  XmlRpc::XmlRpcValue v;
  if (!pnh.getParam("seed", v))
    return 1;
  if (v.getType() != XmlRpc::XmlRpcValue::TypeInt)
    throw std::invalid_argument("parameter '~seed': expected an integer");
  const int seed = static_cast<int>(v);
  if (seed < 0)
    throw std::invalid_argument("parameter '~seed' = " + std::to_string(seed) + ": must be >= 0");
  return static_cast<uint64_t>(seed);
}

/// ~robot_index: the robot's number among the robots of its role in one world (the order of that
/// role in lm_sim's ~robots), default 0; it picks the robot's random streams.
inline uint32_t readRobotIndex(const ros::NodeHandle& pnh)
{
  XmlRpc::XmlRpcValue v;
  if (!pnh.getParam("robot_index", v))
    return 0;
  if (v.getType() != XmlRpc::XmlRpcValue::TypeInt)
    throw std::invalid_argument("parameter '~robot_index': expected an integer");
  const int index = static_cast<int>(v);
  if (index < 0)
    throw std::invalid_argument("parameter '~robot_index' = " + std::to_string(index) + ": must be >= 0");
  return static_cast<uint32_t>(index);
}

/// ~target_colour (default "food") and ~nest_colour (default "nest"), each in the route format's
/// colour grammar (what a route and a world file can carry).
inline core::MissionGoals readGoals(const ros::NodeHandle& pnh)
{
  core::MissionGoals g;
  pnh.param<std::string>("target_colour", g.target_colour, g.target_colour);
  pnh.param<std::string>("nest_colour", g.nest_colour, g.nest_colour);
  for (const auto& [key, colour] :
       {std::make_pair("target_colour", &g.target_colour), std::make_pair("nest_colour", &g.nest_colour)})
  {
    const std::string bad = core::colourError(*colour);
    if (!bad.empty())
      throw std::invalid_argument(std::string("parameter '~") + key + "': " + bad);
  }
  return g;
}

/// ~landmarks_from: the topic a robot takes its landmarks from (lm_perception's camera/landmarks),
/// or "" (the default) for the simulator's observation's own.
inline std::string readLandmarksFrom(const ros::NodeHandle& pnh)
{
  XmlRpc::XmlRpcValue v;
  if (!pnh.getParam("landmarks_from", v))
    return "";
  if (v.getType() != XmlRpc::XmlRpcValue::TypeString)
    throw std::invalid_argument("parameter '~landmarks_from': expected a topic name (a string)");
  const std::string topic = static_cast<std::string>(v);
  std::string why;
  if (!topic.empty() && !ros::names::validate(topic, why))
    throw std::invalid_argument("parameter '~landmarks_from' = '" + topic + "': " + why);
  return topic;
}

/// A list of plain names (no '/'), as the simulator's ~robots and ~wait_for and the store's ~listen
/// take them; anything else is refused, naming the item. `names` when the parameter is not set.
inline std::vector<std::string> readNames(const ros::NodeHandle& pnh, const std::string& key,
                                          std::vector<std::string> names)
{
  XmlRpc::XmlRpcValue v;
  if (!pnh.getParam(key, v))
    return names;
  if (v.getType() != XmlRpc::XmlRpcValue::TypeArray)
    throw std::invalid_argument("parameter '~" + key + "': expected a list of names");
  names.clear();
  for (int i = 0; i < v.size(); ++i)
  {
    if (v[i].getType() != XmlRpc::XmlRpcValue::TypeString)
      throw std::invalid_argument("parameter '~" + key + "' item " + std::to_string(i) + ": expected a name");
    const std::string name = static_cast<std::string>(v[i]);
    if (name.empty() || name.find('/') != std::string::npos)
      throw std::invalid_argument("parameter '~" + key + "' item " + std::to_string(i) + " = '" + name +
                                  "': expected a plain name");
    names.push_back(name);
  }
  return names;
}

/// Whether a node class says how its process ends (`int exitStatus() const`).
template <typename Node, typename = void>
struct HasExitStatus : std::false_type
{
};
template <typename Node>
struct HasExitStatus<Node, std::void_t<decltype(std::declval<const Node&>().exitStatus())>> : std::true_type
{
};

template <typename Node>
int runNode(int argc, char** argv, const char* name)
{
  ros::init(argc, argv, name);
  ros::NodeHandle nh, pnh("~");
  try
  {
    Node node(nh, pnh);
    ros::spin();
    if constexpr (HasExitStatus<Node>::value)
      return node.exitStatus();
  }
  catch (const std::exception& e)
  {
    ROS_FATAL("%s: %s", name, e.what());
    return 1;
  }
  return 0;
}

}  // namespace lm_nav

#endif  // LM_NAV_ROS_NODE_MAIN_H
