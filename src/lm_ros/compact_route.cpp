#include "lm_nav/ros/compact_route.h"

#include <cstdio>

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

std::string contentId(const CompactRoute& msg)
{
  if (msg.data.size() < 4)
    throw MessageError("data: " + std::to_string(msg.data.size()) + " bytes, too short for a frame and its CRC");
  return crcHex(msg.data.data(), msg.data.size() - 4);
}

std::string crcHex(const uint8_t* data, size_t size)
{
  char hex[16];
  std::snprintf(hex, sizeof(hex), "%08x", core::crc32(data, size, 0));
  return hex;
}

}  // namespace lm_nav
