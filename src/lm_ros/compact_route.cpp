#include "lm_nav/ros/compact_route.h"

#include "lm_nav/core/route_codec.h"
#include "lm_nav/ros/conversions.h"

namespace lm_nav
{
CompactRoute toCompactMsg(const core::PackedRoute& route)
{
  CompactRoute m;
  try
  {
    m.data = core::encodeRoute(route);
  }
  catch (const core::RouteCodecError& e)
  {
    throw MessageError(std::string("route: ") + e.what());
  }
  return m;
}

core::PackedRoute fromMsg(const CompactRoute& msg)
{
  try
  {
    return core::decodeRoute(msg.data);
  }
  catch (const core::RouteCodecError& e)
  {
    throw MessageError(std::string("data: ") + e.what());
  }
}

PackedRoute packedMsgOf(const CompactRoute& msg)
{
  PackedRoute m = toMsg(fromMsg(msg), false, 0, 0);
  m.header = msg.header;
  return m;
}

}  // namespace lm_nav
