// libFuzzer target for the message conversions (lm_nav_ros): the input's first byte picks a
// message type, the rest fills its fields, and it is converted to the core's types.
// Built outside catkin by scripts/fuzz.sh. A message may be refused with MessageError (or
// RouteCodecError for a compact route), none may crash; a route that converts must convert back.
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "lm_nav/Command.h"
#include "lm_nav/CompactRoute.h"
#include "lm_nav/Observation.h"
#include "lm_nav/PackedRoute.h"
#include "lm_nav/core/route_codec.h"
#include "lm_nav/ros/compact_route.h"
#include "lm_nav/ros/conversions.h"

namespace
{
/// Message fields read from the fuzzer's bytes (zero once they run out). The messages are built
/// field by field rather than deserialised: ROS's deserialiser allocates whatever length a
/// message claims, which is ROS's limit to set, not the conversions'.
class Bytes
{
public:
  Bytes(const uint8_t* data, size_t size) : p_(data), n_(size)
  {
  }
  uint8_t u8()
  {
    if (n_ == 0)
      return 0;
    --n_;
    return *p_++;
  }
  uint32_t u32()
  {
    uint32_t v = 0;
    for (int k = 0; k < 4; ++k)
      v |= static_cast<uint32_t>(u8()) << (8 * k);
    return v;
  }
  double f64()
  {
    uint64_t bits = 0;
    for (int k = 0; k < 8; ++k)
      bits |= static_cast<uint64_t>(u8()) << (8 * k);
    double v;
    std::memcpy(&v, &bits, sizeof(v));
    return v;
  }
  std::string str()
  {
    const size_t len = std::min<size_t>(u8() % 16, n_);
    std::string s(reinterpret_cast<const char*>(p_), len);
    p_ += len;
    n_ -= len;
    return s;
  }
  std::vector<uint8_t> rest()
  {
    std::vector<uint8_t> v(p_, p_ + n_);
    p_ += n_;
    n_ = 0;
    return v;
  }

private:
  const uint8_t* p_;
  size_t n_;
};

lm_nav::Landmark landmark(Bytes& in)
{
  lm_nav::Landmark l;
  l.colour = in.str();
  l.bearing = in.f64();
  l.direction = in.u8();
  l.distance = in.f64();
  return l;
}

void packedRoute(Bytes& in)
{
  lm_nav::PackedRoute msg;
  msg.target_colour = in.str();
  msg.reversed = in.u8() & 1;
  msg.raw_points = in.u32();
  msg.scout_steps = in.u32();
  for (uint8_t n = in.u8(); n > 0; --n)
  {
    lm_nav::RouteEntry e;
    e.first_step = in.u32();
    e.first_dir = in.u8();
    e.last_step = in.u32();
    e.last_dir = in.u8();
    e.colour = in.str();
    msg.entries.push_back(e);
  }
  lm_nav::core::PackedRoute route;
  try
  {
    route = lm_nav::fromMsg(msg);
    lm_nav::core::FollowerParams params;  // FL/FR records bypassed, then moved to (Table 2)
    (void)lm_nav::planOf(msg, params);
    params.side_bypass = false;
    (void)lm_nav::planOf(msg, params);
  }
  catch (const lm_nav::MessageError&)
  {
    return;
  }
  const lm_nav::core::PackedRoute again = lm_nav::fromMsg(lm_nav::toMsg(route, false, 0, 0));
  if (!(again.records() == route.records()) || again.targetColour() != route.targetColour())
    std::abort();
}

void compactRoute(Bytes& in)
{
  lm_nav::CompactRoute msg;
  msg.data = in.rest();
  try
  {
    (void)lm_nav::fromMsg(msg);
    (void)lm_nav::packedMsgOf(msg);
  }
  catch (const lm_nav::MessageError&)
  {
  }
  catch (const lm_nav::core::RouteCodecError&)
  {
  }
}

void observation(Bytes& in)
{
  lm_nav::Observation msg;
  msg.tick = in.u32();
  for (uint8_t n = in.u8() % 8; n > 0; --n)
    msg.landmarks.push_back(landmark(in));
  for (uint8_t n = in.u8() % 4; n > 0; --n)
    msg.objects.push_back(landmark(in));
  const uint8_t flags = in.u8();
  msg.obstacle_left = flags & 1;
  msg.obstacle_right = flags & 2;
  msg.bump = flags & 4;
  try
  {
    (void)lm_nav::toMsg(lm_nav::fromMsg(msg));
  }
  catch (const lm_nav::MessageError&)
  {
  }
}

void command(Bytes& in)
{
  const uint8_t action = in.u8(), event = in.u8();
  try
  {
    (void)lm_nav::actionFromMsg(action);
  }
  catch (const lm_nav::MessageError&)
  {
  }
  try
  {
    (void)lm_nav::eventFromMsg(event);
  }
  catch (const lm_nav::MessageError&)
  {
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  Bytes in(data, size);
  switch (in.u8() % 4)
  {
    case 0:
      packedRoute(in);
      break;
    case 1:
      compactRoute(in);
      break;
    case 2:
      observation(in);
      break;
    default:
      command(in);
      break;
  }
  return 0;
}
