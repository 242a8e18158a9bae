// What every lm_nav node's main() does: start ROS, build the node from its parameters, spin; a bad
// parameter stops the node at start with a message naming it.
#ifndef LM_NAV_ROS_NODE_MAIN_H
#define LM_NAV_ROS_NODE_MAIN_H

#include <ros/ros.h>

#include <exception>
#include <type_traits>
#include <utility>

#include "lm_nav/ros/params.h"

namespace lm_nav
{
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
