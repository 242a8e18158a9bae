// The one place where messages and core types meet. Every message that comes in is checked here:
// a malformed one raises MessageError naming the field, and the node logs it and carries on.
#ifndef LM_NAV_ROS_CONVERSIONS_H
#define LM_NAV_ROS_CONVERSIONS_H

#include <nav_msgs/OccupancyGrid.h>
#include <ros/node_handle.h>
#include <visualization_msgs/MarkerArray.h>

#include <stdexcept>
#include <string>

#include "lm_nav/Command.h"
#include "lm_nav/Observation.h"
#include "lm_nav/PackedRoute.h"
#include "lm_nav/RobotStatus.h"
#include "lm_nav/core/follower.h"
#include "lm_nav/core/mission.h"
#include "lm_nav/core/observation.h"
#include "lm_nav/core/route.h"
#include "lm_nav/core/trial_params.h"
#include "lm_nav/core/world.h"
#include "lm_nav/ros/frames.h"

namespace lm_nav
{
/// A message that cannot be used; what() names the field and the value.
class MessageError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

Observation toMsg(const core::Observation& obs);
/// Throws MessageError for an unknown direction or an empty colour.
core::Observation fromMsg(const Observation& msg);

/// Command.STOP etc.
uint8_t toMsg(core::Action a);
/// Throws MessageError for a value that is not one of Command's actions.
core::Action actionFromMsg(uint8_t action);
/// Command.EVENT_*.
uint8_t toMsg(core::MissionEvent e);
/// Throws MessageError for a value that is not one of Command's events.
core::MissionEvent eventFromMsg(uint8_t event);

/// One mission tick as the command answering observation `tick`.
Command commandMsg(const core::MissionStep& step, uint32_t tick);

/// A route message; `reversed` marks it for homing.
PackedRoute toMsg(const core::PackedRoute& route, bool reversed, size_t raw_points, int scout_steps,
                  const std::string& id = "");
/// Throws MessageError for an unknown direction, an empty colour, a last_step before its
/// first_step, entries not sorted by last_step, or an empty target colour.
core::PackedRoute fromMsg(const PackedRoute& msg);
/// The plan a follower with `params` takes from a route message (core::followerPlan): forward, or
/// the homing plan when reversed.
std::vector<core::PlanStep> planOf(const PackedRoute& msg, const core::FollowerParams& params);

/// The simulator's messages about the world (ground truth, for viewers), in `frames.map`, metres.
nav_msgs::OccupancyGrid mapMsg(const core::World& world, const Frames& frames);
/// The world for rviz: each landmark a cylinder of its colour with its colour's name above it, the
/// target a tall red block, the nest a flat teal disc, each labelled.
visualization_msgs::MarkerArray landmarkMarkers(const core::World& world, const Frames& frames);
/// A route on the map (the simulator's `route_markers`): a ring under each landmark whose colour is
/// in `route`, a wider one under each in `current` (the records the followers are at); the first
/// marker clears the last array's.
visualization_msgs::MarkerArray routeMarkers(const core::World& world, const std::vector<std::string>& route,
                                             const std::vector<std::string>& current, const Frames& frames);

/// A colony's food for rviz (`colony/food`): each source that still holds food an orange diamond
/// labelled with its units; the first marker clears the last array's (an emptied source goes).
visualization_msgs::MarkerArray foodMarkers(const core::World& world, const Frames& frames);
/// A colony's robots for rviz (`colony/robots`): a disc in each robot's own base frame (rviz moves
/// it with tf), gold for the first `scouts` of `robots`, blue for the foragers, named. Both colours
/// have a channel at 255, which no generated landmark's has (theirs stop at 230).
visualization_msgs::MarkerArray robotMarkers(const std::vector<std::string>& robots, int scouts, const Frames& frames);

}  // namespace lm_nav

#endif  // LM_NAV_ROS_CONVERSIONS_H
