#include <ros/ros.h>

#include "sim_node.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "lm_sim");
  ros::NodeHandle nh, pnh("~");
  try
  {
    lm_nav::SimNode node(nh, pnh);
    ros::spin();
  }
  catch (const std::exception& e)
  {
    ROS_FATAL("lm_sim: %s", e.what());
    return 1;
  }
  return 0;
}
