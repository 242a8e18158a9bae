// The nodes as nodelets (nodelet_plugins.xml names them lm_nav/Sim, lm_nav/Scout, lm_nav/Follower
// lm_nav/RouteStore and lm_nav/Perception). The simulator, the robots and their perception share
// the process's lockstep thread; the store, whose services the robots call from their callbacks,
// has a thread of its own.
#include <pluginlib/class_list_macros.hpp>

#include "lm_follower/follower_node.h"
#include "lm_nav/ros/nodelet_of.h"
#include "lm_perception/perception_node.h"
#include "lm_route_store/route_store_node.h"
#include "lm_scout/scout_node.h"
#include "lm_sim/sim_node.h"

namespace lm_nav
{
using SimNodelet = NodeletOf<SimNode, Thread::Lockstep>;
using ScoutNodelet = NodeletOf<ScoutNode, Thread::Lockstep>;
using FollowerNodelet = NodeletOf<FollowerNode, Thread::Lockstep>;
using RouteStoreNodelet = NodeletOf<RouteStoreNode, Thread::Own>;
using PerceptionNodelet = NodeletOf<PerceptionNode, Thread::Lockstep>;
}  // namespace lm_nav

PLUGINLIB_EXPORT_CLASS(lm_nav::SimNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(lm_nav::ScoutNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(lm_nav::FollowerNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(lm_nav::RouteStoreNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(lm_nav::PerceptionNodelet, nodelet::Nodelet)
