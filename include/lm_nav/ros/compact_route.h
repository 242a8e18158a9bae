// CompactRoute messages: a packed route in the compact binary format (doc/route_format.md), beside
// PackedRoute for low-bandwidth links.
#ifndef LM_NAV_ROS_COMPACT_ROUTE_H
#define LM_NAV_ROS_COMPACT_ROUTE_H

#include "lm_nav/CompactRoute.h"
#include "lm_nav/PackedRoute.h"
#include "lm_nav/core/route.h"

#include <cstddef>
#include <cstdint>
#include <string>

namespace lm_nav
{
/// Throws MessageError naming what the format cannot carry.
CompactRoute toCompactMsg(const core::PackedRoute& route);
/// Throws MessageError "data: <what is wrong>" for bytes that are not a valid route.
core::PackedRoute fromMsg(const CompactRoute& msg);
/// The same route as a PackedRoute message with the same header (not reversed; raw_points and
/// scout_steps 0: the compact format does not carry them).
PackedRoute packedMsgOf(const CompactRoute& msg);
/// A route's id from its content, 8 hex digits: the CRC-32 of its compact frame's bytes before the
/// CRC, which is the CRC the frame carries. (The CRC-32 of a whole frame, its own CRC included, is
/// one constant, 0x2144df1c, for every frame.) Throws MessageError for data too short to be a frame.
std::string contentId(const CompactRoute& msg);
/// The CRC-32 of `size` bytes as 8 hex digits: a route's id from its content (contentId, and the
/// scout's id of a route the compact format cannot carry).
std::string crcHex(const uint8_t* data, size_t size);

}  // namespace lm_nav

#endif  // LM_NAV_ROS_COMPACT_ROUTE_H
