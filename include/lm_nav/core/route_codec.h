// The compact binary route format (doc/route_format.md): a packed route in a few bytes a record, for
// a low-bandwidth link, checked by a CRC-32. Decoding is safe on untrusted bytes: every count is
// checked against its limit and against the bytes left before anything is allocated.
#ifndef LM_NAV_CORE_ROUTE_CODEC_H
#define LM_NAV_CORE_ROUTE_CODEC_H

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "lm_nav/core/route.h"

namespace lm_nav
{
namespace core
{
/// The format's limits; encodeRoute() refuses a route over them and decodeRoute() refuses bytes
/// that claim more.
constexpr uint8_t kRouteMagic0 = 'L';
constexpr uint8_t kRouteMagic1 = 'R';
constexpr uint8_t kRouteFormatVersion = 1;
constexpr size_t kRouteMaxRecords = 100000;
constexpr size_t kRouteMaxColours = 4096;
constexpr size_t kRouteMaxColourLength = 255;
constexpr int64_t kRouteMaxStep = 2147483647;  ///< INT_MAX: steps are ints in the core
constexpr size_t kRouteMaxBytes = 16 * 1024 * 1024;

/// What is wrong with `c` as a colour name of the route format (empty when nothing is): the one
/// colour grammar, '!'..'~' except ',', at most kRouteMaxColourLength bytes.
std::string colourProblem(const std::string& c, bool may_be_empty = false);
/// colourProblem() as a message: "colour 'C' PROBLEM", the colour left out when it cannot be read
/// (over 64 bytes, or bytes outside ' '..'~'); empty when nothing is wrong.
std::string colourError(const std::string& c, bool may_be_empty = false);

/// A route the format cannot carry, or bytes that are not a valid encoded route; what() says what
/// is wrong ("bad CRC: ...", "truncated at byte N: ...", "unknown version N ...", "bad magic ...").
class RouteCodecError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// The encoded route. Throws RouteCodecError naming the limit or the value the format refuses:
/// over a limit, a negative step, a last_step before its first_step, records not sorted by
/// last_step, an empty colour or a colour byte outside '!'..'~' or a ','.
std::vector<uint8_t> encodeRoute(const PackedRoute& route);

/// The route back; decodeRoute(encodeRoute(r)) has r's records and target colour. Throws
/// RouteCodecError for anything else; never reads past `size` and allocates at most in
/// proportion to it.
PackedRoute decodeRoute(const uint8_t* data, size_t size);
inline PackedRoute decodeRoute(const std::vector<uint8_t>& bytes)
{
  return decodeRoute(bytes.data(), bytes.size());
}

/// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320, as zlib and PNG), continuing from `crc`.
uint32_t crc32(const uint8_t* data, size_t size, uint32_t crc = 0);

/// What one route costs on the wire, in bytes, by the way it is sent.
struct WireCost
{
  size_t records = 0;
  size_t raw_points = 0;
  int scout_steps = 0;
  size_t raw_csv = 0;         ///< |P| triples as "step,dir,colour\n" lines (estimated, see wireCost)
  size_t packed_message = 0;  ///< the PackedRoute message as ROS serialises it
  size_t compact = 0;         ///< encodeRoute()
  size_t trajectory = 0;      ///< trajectory replay: the scout's poses, 2 x float32 a step
};

/// The wire cost of a route packed from `raw_points` triples by a scout that took `scout_steps`.
/// Only the count of the triples is known here, so raw_csv takes each as long as a record's last
/// sighting written as a triple (mean over the records). The route must be encodable.
WireCost wireCost(const PackedRoute& route, size_t raw_points, int scout_steps);
/// The same with the triples themselves: raw_csv is exact.
WireCost wireCost(const PackedRoute& route, const std::vector<RawTriple>& raw, int scout_steps);

/// Bytes of the PackedRoute message as ROS serialises it (uint32 lengths before strings and
/// arrays, fixed-size fields as they are), with the header's frame_id and the route id as the scout
/// sends them: empty. The ROS unit tests check it against ros::serialization::serializationLength.
size_t packedRouteMessageBytes(const PackedRoute& route, const std::string& frame_id = "", const std::string& id = "");

}  // namespace core
}  // namespace lm_nav

#endif  // LM_NAV_CORE_ROUTE_CODEC_H
