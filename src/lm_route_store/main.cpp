#include "lm_nav/ros/node_main.h"
#include "route_store_node.h"

int main(int argc, char** argv)
{
  return lm_nav::runNode<lm_nav::RouteStoreNode>(argc, argv, "lm_route_store");
}
