#include "follower_node.h"
#include "lm_nav/ros/node_main.h"

int main(int argc, char** argv)
{
  return lm_nav::runNode<lm_nav::FollowerNode>(argc, argv, "lm_follower");
}
