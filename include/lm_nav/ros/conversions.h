// The one place where messages and core types meet. Every message that comes in is checked here:
// a malformed one raises MessageError naming the field, and the node logs it and carries on.
#ifndef LM_NAV_ROS_CONVERSIONS_H
#define LM_NAV_ROS_CONVERSIONS_H

#include <ros/node_handle.h>

#include <stdexcept>
#include <string>

#include "lm_nav/Command.h"
#include "lm_nav/Observation.h"
#include "lm_nav/PackedRoute.h"
#include "lm_nav/core/observation.h"
#include "lm_nav/core/route.h"
#include "lm_nav/core/trial.h"

namespace lm_nav
{
/// A message that cannot be used; what() names the field and the value.
class MessageError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

Observation toMsg(const core::Observation& obs);
/// Throws MessageError for an unknown direction.
core::Observation fromMsg(const Observation& msg);

/// "gofwd" etc.; throws MessageError for anything else.
core::Action actionFromString(const std::string& s);

/// A route message; `reversed` marks it for homing.
PackedRoute toMsg(const core::PackedRoute& route, bool reversed, size_t raw_points, int scout_steps,
                  const std::string& id = "");
/// Throws MessageError for an unknown direction, an empty colour, a last_step before its
/// first_step, entries not sorted by last_step, or an empty target colour.
core::PackedRoute fromMsg(const PackedRoute& msg);
/// The plan a follower takes from a route message: forward, or the homing plan when reversed.
std::vector<core::PlanStep> planOf(const PackedRoute& msg);

/// Reads every trial parameter the core knows (core::trialParamKeys()) that is set under the
/// private namespace `pnh`, on top of the defaults, and validates the whole. Throws
/// std::invalid_argument naming the parameter ("~cut" ...) and the value.
core::TrialParams readTrialParams(const ros::NodeHandle& pnh);

}  // namespace lm_nav

#endif  // LM_NAV_ROS_CONVERSIONS_H
