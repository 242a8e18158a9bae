// lm_scout: the scout as a ROS node. It drives the core's scout mission: Reflex over Walk until the
// target is found, the route packed online and published on `route` (latched), and in the compact
// format on `route_compact` (latched); then, with ~homing, home by the reversed route.
#include <ros/ros.h>

#include <memory>

#include "lm_nav/PackedRoute.h"
#include "lm_nav/core/mission.h"
#include "lm_nav/ros/compact_route.h"
#include "lm_nav/ros/conversions.h"
#include "lm_nav/ros/names.h"
#include "lm_nav/ros/node_main.h"
#include "lm_nav/ros/robot_link.h"

namespace lm_nav
{
class ScoutNode
{
public:
  ScoutNode(ros::NodeHandle nh, ros::NodeHandle pnh)
  {
    const core::TrialParams params = readTrialParams(pnh);
    const uint64_t seed = readSeed(pnh);
    const core::MissionGoals goals = readGoals(pnh);
    mission_ = core::scoutMission(params, goals, seed, &scout_);
    route_pub_ = nh.advertise<PackedRoute>(names::kRoute, 1, true);
    compact_pub_ = nh.advertise<CompactRoute>(names::kRouteCompact, 1, true);
    link_ = std::make_unique<RobotLink>(nh, "lm_scout", [this](const core::Observation& obs) { return step(obs); });
    link_->hello();
    ROS_INFO("lm_scout: seed %lu, looking for '%s'", static_cast<unsigned long>(seed), goals.target_colour.c_str());
  }

private:
  core::MissionStep step(const core::Observation& obs)
  {
    const core::MissionStep s = mission_->step(obs);
    if (s.event == core::MissionEvent::Found)
      publishRoute(s.leg_steps);
    if (mission_->over())
      link_->stop();
    return s;
  }

  void publishRoute(int steps)
  {
    const core::PackedRoute route = scout_->packedRoute();
    PackedRoute msg = toMsg(route, false, scout_->rawRoute().size(), steps);
    msg.header.stamp = link_->stamp();
    route_pub_.publish(msg);
    try
    {
      CompactRoute compact = toCompactMsg(route);
      compact.header = msg.header;
      compact_pub_.publish(compact);
    }
    catch (const MessageError& e)
    {
      ROS_ERROR("lm_scout: no compact route: %s", e.what());
    }
    ROS_INFO("lm_scout: route of %zu records (%zu raw triples)", route.size(), scout_->rawRoute().size());
  }

  std::unique_ptr<core::Mission> mission_;
  const core::Scout* scout_ = nullptr;
  std::unique_ptr<RobotLink> link_;
  ros::Publisher route_pub_;
  ros::Publisher compact_pub_;
};

}  // namespace lm_nav

int main(int argc, char** argv)
{
  return lm_nav::runNode<lm_nav::ScoutNode>(argc, argv, "lm_scout");
}
