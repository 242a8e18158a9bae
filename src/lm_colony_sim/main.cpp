#include "colony_node.h"
#include "lm_nav/ros/node_main.h"

int main(int argc, char** argv)
{
  return lm_nav::runNode<lm_nav::ColonyNode>(argc, argv, "lm_colony_sim");
}
