#include "lm_nav/ros/node_main.h"
#include "sim_node.h"

int main(int argc, char** argv)
{
  return lm_nav::runNode<lm_nav::SimNode>(argc, argv, "lm_sim");
}
