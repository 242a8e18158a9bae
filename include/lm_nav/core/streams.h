// Every random stream of a trial, derived from its seed in this one place: the headless runs and
// the ROS nodes call these, so the same seed gives the same numbers everywhere.
#ifndef LM_NAV_CORE_STREAMS_H
#define LM_NAV_CORE_STREAMS_H

#include <cstdint>

#include "lm_nav/core/rng.h"

namespace lm_nav
{
namespace core
{
/// Whether the `count` seeds first, first + 1, ..., first + count - 1 all lie below 2^64: a run of
/// seeds never wraps (the tools and the studies refuse one that would).
constexpr bool seedsFit(uint64_t first, uint64_t count)
{
  return count == 0 || count - 1 <= UINT64_MAX - first;
}

/// Who a robot is in a trial.
enum class Role
{
  Scout,     ///< explores from home, packs the route
  Follower,  ///< repeats the scout's route (and the baselines that stand in for it)
  Walker     ///< the fresh random walk baseline: a second scout with streams of its own
};

/// A robot's random streams. The sensor stream drives its simulator's noise for its whole mission
/// (homing included); control drives its outbound controller, homing its homing controller.
struct RobotStreams
{
  Rng sensor;
  Rng control;
  Rng homing;
};

/// The streams of the robot number `index` (counted from 0) among the robots of `role` in the
/// trial with seed `seed`, so that several scouts or followers in one world each have their own.
/// Index 0 is the single robot of that role the headless trial runs. Fixed numbers: runs stay
/// reproducible across versions.
RobotStreams robotStreams(uint64_t seed, Role role, uint32_t index = 0);
/// The stream of the radio link a trial's route is handed over on (its losses and damage); a
/// colony's routes all go over the link of its seed, in the order they are sent.
Rng linkStream(uint64_t seed);
/// The stream of a colony's one simulator (its sensor and motion noise, for all its robots).
Rng colonyWorldStream(uint64_t seed);
/// The seed of trip `trip` (from 0) of robot `robot` of the colony with `seed`: the trip's mission
/// takes its streams from it (robotStreams, index 0), so that each trip has streams of its own.
uint64_t colonyTripSeed(uint64_t seed, uint32_t robot, uint32_t trip);

}  // namespace core
}  // namespace lm_nav

#endif  // LM_NAV_CORE_STREAMS_H
