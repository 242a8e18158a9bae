#include "lm_nav/ros/node_main.h"
#include "perception_node.h"

int main(int argc, char** argv)
{
  return lm_nav::runNode<lm_nav::PerceptionNode>(argc, argv, "lm_perception");
}
