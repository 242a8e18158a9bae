// A radio link that loses and damages frames, for handing a route over (a scout to the route store,
// the store to a forager): the compact route (route_codec.h) cut into frames, each sent until
// acknowledged within a retry limit (stop-and-wait), each checked by a CRC-32 of its own and the
// whole by the route format's. A damaged route is never handed on: it fails a check or it is not
// delivered at all.
#ifndef LM_NAV_LAB_LOSSY_LINK_H
#define LM_NAV_LAB_LOSSY_LINK_H

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "lm_nav/core/rng.h"
#include "lm_nav/core/route.h"

namespace lm_nav
{
namespace lab
{
struct LinkParams
{
  /// The share of sendings that do not arrive intact, each way: of a data frame, half are lost
  /// and half arrive with 1-8 bits flipped; an acknowledgement that does not arrive intact is lost.
  double loss = 0.0;
  size_t frame_payload = 32;  ///< route bytes a frame carries, 1..65535
  int max_tries = 10;         ///< sendings of one frame before the transfer is given up, 1..1000
  /// Throws std::invalid_argument naming the parameter and its value.
  void validate() const;
};

/// The bytes of one frame on the air: sequence number and frame count (two bytes each, big-endian),
/// the payload, then the CRC-32 of all that (four bytes).
constexpr size_t kFrameOverhead = 8;

/// One route's hand-over, as the sender and the receiver saw it.
struct LinkTransfer
{
  /// What the receiver took: every frame arrived and passed both checks (possibly with the sender
  /// giving up, when only acknowledgements were lost).
  std::optional<core::PackedRoute> route;
  int frames = 0;              ///< frames in the message
  int sent = 0;                ///< data frames put on the air, resendings included
  int lost = 0;                ///< data frames that never arrived
  int damaged = 0;             ///< data frames that arrived damaged
  int damaged_refused = 0;     ///< of them, refused by the frame's CRC
  int acks_lost = 0;           ///< acknowledgements that did not arrive (the frame is sent again)
  bool given_up = false;       ///< the sender had a frame unacknowledged after max_tries
  bool route_refused = false;  ///< every frame arrived but the assembled route failed its check
  size_t bytes_on_air = 0;     ///< data frames' bytes, resendings included
};

/// The frames of `message`, as the sender cuts them (each at most frame_payload bytes of it).
std::vector<std::vector<uint8_t>> frameMessage(const std::vector<uint8_t>& message, size_t frame_payload);

/// Hands `route` over the link, drawing each sending's fate from `rng`. Throws
/// std::invalid_argument for bad params and core::RouteCodecError for a route the compact format
/// cannot carry.
LinkTransfer sendRoute(const core::PackedRoute& route, const LinkParams& params, core::Rng& rng);

}  // namespace lab
}  // namespace lm_nav

#endif  // LM_NAV_LAB_LOSSY_LINK_H
