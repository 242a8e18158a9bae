#include "lm_nav/core/streams.h"

namespace lm_nav
{
namespace core
{
namespace
{
// Stream numbers forked from the trial seed.
constexpr uint64_t kScoutSensorStream = 1;
constexpr uint64_t kScoutControlStream = 2;
constexpr uint64_t kFollowerSensorStream = 3;
constexpr uint64_t kFollowerControlStream = 4;
constexpr uint64_t kHomingControlStream = 6;
constexpr uint64_t kWalkerSensorStream = 7;
constexpr uint64_t kWalkerControlStream = 8;
// The follower's homing forks its stream from a scrambled seed, so that it is independent of the
// scout's homing although both use kHomingControlStream.
constexpr uint64_t kFollowerHomingSeedMask = 0x5bd1e995ULL;
// Robots after the first of a role take the same stream numbers from a seed of their own, forked
// from this stream with their index: index 0 keeps the trial seed, so a lone robot's streams are
// those it always had.
constexpr uint64_t kRobotIndexStream = 9;
constexpr uint64_t kLinkStream = 10;
constexpr uint64_t kColonyWorldStream = 11;
constexpr uint64_t kColonyTripStream = 12;

uint64_t robotSeed(uint64_t seed, Role role, uint32_t index)
{
  if (index == 0)
    return seed;
  const uint64_t role_number = static_cast<uint64_t>(role);
  return Rng(seed).fork(kRobotIndexStream).fork((role_number << 32) | index).next();
}
}  // namespace

RobotStreams robotStreams(uint64_t trial_seed, Role role, uint32_t index)
{
  const uint64_t seed = robotSeed(trial_seed, role, index);
  const Rng base(seed);
  if (role == Role::Scout)
    return {base.fork(kScoutSensorStream), base.fork(kScoutControlStream), base.fork(kHomingControlStream)};
  if (role == Role::Walker)
    return {base.fork(kWalkerSensorStream), base.fork(kWalkerControlStream), base.fork(kHomingControlStream)};
  return {base.fork(kFollowerSensorStream), base.fork(kFollowerControlStream),
          Rng(seed ^ kFollowerHomingSeedMask).fork(kHomingControlStream)};
}

Rng linkStream(uint64_t seed)
{
  return Rng(seed).fork(kLinkStream);
}

Rng colonyWorldStream(uint64_t seed)
{
  return Rng(seed).fork(kColonyWorldStream);
}

uint64_t colonyTripSeed(uint64_t seed, uint32_t robot, uint32_t trip)
{
  return Rng(seed).fork(kColonyTripStream).fork((static_cast<uint64_t>(robot) << 32) | trip).next();
}

}  // namespace core
}  // namespace lm_nav
