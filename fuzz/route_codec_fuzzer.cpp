// libFuzzer target for the compact route decoder (doc/route_format.md). Built outside catkin by
// scripts/fuzz.sh. Any input may be refused, none may crash, hang or leak; a route that decodes
// must encode again and decode to the same route.
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "lm_nav/core/route_codec.h"

namespace
{
void checkRoundTrip(const uint8_t* data, size_t size)
{
  lm_nav::core::PackedRoute route;
  try
  {
    route = lm_nav::core::decodeRoute(data, size);
  }
  catch (const lm_nav::core::RouteCodecError&)
  {
    return;  // refused: fine
  }
  // A route that decoded is one the format carries: encoding it must not throw.
  const lm_nav::core::PackedRoute again = lm_nav::core::decodeRoute(lm_nav::core::encodeRoute(route));
  if (!(again.records() == route.records()) || again.targetColour() != route.targetColour())
    std::abort();
}

/// The input as the body of a route with a valid header, length and CRC, so that the fuzzer reaches
/// the checks behind the CRC without having to forge it.
std::vector<uint8_t> sealed(const uint8_t* data, size_t size)
{
  std::vector<uint8_t> out = {lm_nav::core::kRouteMagic0, lm_nav::core::kRouteMagic1,
                              lm_nav::core::kRouteFormatVersion};
  size_t length = 3 + 1 + size + 4;
  while (true)
  {
    size_t n = 1;
    for (size_t v = length; v >= 0x80; v >>= 7)
      ++n;
    if (3 + n + size + 4 == length)
      break;
    length = 3 + n + size + 4;
  }
  for (size_t v = length;; v >>= 7)
  {
    out.push_back(static_cast<uint8_t>(v >= 0x80 ? (v & 0x7f) | 0x80 : v));
    if (v < 0x80)
      break;
  }
  out.insert(out.end(), data, data + size);
  const uint32_t crc = lm_nav::core::crc32(out.data(), out.size());
  for (int k = 0; k < 4; ++k)
    out.push_back(static_cast<uint8_t>(crc >> (8 * k)));
  return out;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  checkRoundTrip(data, size);
  if (size < lm_nav::core::kRouteMaxBytes - 16)
  {
    const std::vector<uint8_t> body = sealed(data, size);
    checkRoundTrip(body.data(), body.size());
  }
  return 0;
}
