#include "lm_nav/ros/node_main.h"
#include "scout_node.h"

int main(int argc, char** argv)
{
  return lm_nav::runNode<lm_nav::ScoutNode>(argc, argv, "lm_scout");
}
