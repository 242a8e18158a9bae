// What every lm_nav node's main() does: start ROS, build the node from its parameters, spin; a bad
// parameter stops the node at start with a message naming it.
#ifndef LM_NAV_ROS_NODE_MAIN_H
#define LM_NAV_ROS_NODE_MAIN_H

#include <ros/ros.h>

#include <cstdint>
#include <exception>
#include <stdexcept>
#include <string>

namespace lm_nav
{
/// ~seed: a non-negative integer, default 1.
inline uint64_t readSeed(const ros::NodeHandle& pnh)
{
  int seed = 1;
  pnh.param("seed", seed, 1);
  if (seed < 0)
    throw std::invalid_argument("parameter '~seed' = " + std::to_string(seed) + ": must be >= 0");
  return static_cast<uint64_t>(seed);
}

template <typename Node>
int runNode(int argc, char** argv, const char* name)
{
  ros::init(argc, argv, name);
  ros::NodeHandle nh, pnh("~");
  try
  {
    Node node(nh, pnh);
    ros::spin();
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
