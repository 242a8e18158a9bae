// What the ROS graph says about who hears what: the master's registrations and the nodes' own
// connection lists (the getBusInfo of `rosnode info`).
#ifndef LM_NAV_ROS_GRAPH_H
#define LM_NAV_ROS_GRAPH_H

#include <string>

namespace lm_nav
{
/// What keeps `node` (a recorder, a viewer) from hearing every message from now on of every topic
/// it subscribes to; empty when nothing does. A topic this node publishes counts once this node
/// has taken the subscriber's connection (from then on each message reaches it); a topic another
/// node publishes once `node` lists its connection to that publisher. Otherwise a sentence naming
/// the first gap: "node /record is not up", "/record subscribes to nothing yet", "/record is not
/// connected to /lm_sim on /scout/observation yet". Asks the master and the two nodes (a few
/// XML-RPC calls): for a gate before a run starts, not for every tick.
std::string subscriptionGap(const std::string& node);
}  // namespace lm_nav

#endif  // LM_NAV_ROS_GRAPH_H
