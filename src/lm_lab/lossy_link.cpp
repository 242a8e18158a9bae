#include "lm_nav/lab/lossy_link.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "lm_nav/core/param_text.h"
#include "lm_nav/core/route_codec.h"

namespace lm_nav
{
namespace lab
{
using namespace core;

void LinkParams::validate() const
{
  if (!(loss >= 0.0 && loss <= 1.0))
    throw std::invalid_argument(paramError("loss", loss, "must be in [0, 1]"));
  if (frame_payload < 1 || frame_payload > 65535)
    throw std::invalid_argument(paramError("frame_payload", frame_payload, "must be in 1..65535"));
  if (max_tries < 1 || max_tries > 1000)
    throw std::invalid_argument(paramError("max_tries", max_tries, "must be in 1..1000"));
}

namespace
{
void putU16(std::vector<uint8_t>& out, size_t v)
{
  out.push_back(static_cast<uint8_t>(v >> 8));
  out.push_back(static_cast<uint8_t>(v & 0xff));
}

size_t getU16(const std::vector<uint8_t>& in, size_t at)
{
  return static_cast<size_t>(in[at]) << 8 | in[at + 1];
}

/// The frame's CRC-32 over everything before its last four bytes.
uint32_t frameCrc(const std::vector<uint8_t>& frame)
{
  return crc32(frame.data(), frame.size() - 4);
}

/// Whether a received frame is whole: its CRC, and a sequence number within its count.
bool frameIntact(const std::vector<uint8_t>& frame)
{
  if (frame.size() < kFrameOverhead)
    return false;
  const size_t n = frame.size();
  const uint32_t crc = static_cast<uint32_t>(frame[n - 4]) << 24 | static_cast<uint32_t>(frame[n - 3]) << 16 |
                       static_cast<uint32_t>(frame[n - 2]) << 8 | frame[n - 1];
  return crc == frameCrc(frame) && getU16(frame, 0) < getU16(frame, 2);
}

/// 1-8 distinct random bits of `frame` flipped.
void damage(std::vector<uint8_t>& frame, Rng& rng)
{
  const int bits = static_cast<int>(frame.size() * 8);
  const int flips = rng.uniformInt(1, std::min(8, bits));
  std::vector<int> done;
  while (static_cast<int>(done.size()) < flips)
  {
    const int b = rng.uniformInt(0, bits - 1);
    if (std::find(done.begin(), done.end(), b) != done.end())
      continue;
    done.push_back(b);
    frame[static_cast<size_t>(b / 8)] ^= static_cast<uint8_t>(1u << (b % 8));
  }
}
}  // namespace

std::vector<std::vector<uint8_t>> frameMessage(const std::vector<uint8_t>& message, size_t frame_payload)
{
  const size_t count = (message.size() + frame_payload - 1) / frame_payload;
  if (count > 65535)
    throw std::invalid_argument("a message of " + std::to_string(message.size()) +
                                " bytes needs more than 65535 frames of " + std::to_string(frame_payload) + " bytes");
  std::vector<std::vector<uint8_t>> frames;
  for (size_t seq = 0; seq < count; ++seq)
  {
    std::vector<uint8_t> f;
    putU16(f, seq);
    putU16(f, count);
    const size_t from = seq * frame_payload;
    const size_t to = std::min(message.size(), from + frame_payload);
    f.insert(f.end(), message.begin() + static_cast<std::ptrdiff_t>(from),
             message.begin() + static_cast<std::ptrdiff_t>(to));
    f.resize(f.size() + 4);
    const uint32_t crc = frameCrc(f);
    for (int k = 0; k < 4; ++k)
      f[f.size() - 4 + static_cast<size_t>(k)] = static_cast<uint8_t>(crc >> (24 - 8 * k));
    frames.push_back(std::move(f));
  }
  return frames;
}

LinkTransfer sendRoute(const PackedRoute& route, const LinkParams& params, Rng& rng)
{
  params.validate();
  const std::vector<std::vector<uint8_t>> frames = frameMessage(encodeRoute(route), params.frame_payload);
  LinkTransfer t;
  t.frames = static_cast<int>(frames.size());
  std::vector<std::vector<uint8_t>> received(frames.size());
  std::vector<bool> have(frames.size(), false);
  for (size_t seq = 0; seq < frames.size(); ++seq)
  {
    bool acked = false;
    for (int attempt = 0; attempt < params.max_tries && !acked; ++attempt)
    {
      ++t.sent;
      t.bytes_on_air += frames[seq].size();
      std::vector<uint8_t> air = frames[seq];
      if (rng.bernoulli(params.loss))
      {
        if (rng.bernoulli(0.5))
        {
          ++t.lost;
          continue;
        }
        damage(air, rng);
        ++t.damaged;
      }
      // A frame that passed its CRC by chance but names another message's count or sequence
      // number is refused as well: the receiver knows the count from the message's first frame.
      if (!frameIntact(air) || getU16(air, 2) != frames.size())
      {
        ++t.damaged_refused;
        continue;  // no acknowledgement: the sender times out and sends it again
      }
      // The receiver keeps the first copy of each frame and acknowledges every copy it takes.
      const size_t got = getU16(air, 0);
      if (!have[got])
      {
        received[got].assign(air.begin() + 4, air.end() - 4);
        have[got] = true;
      }
      if (rng.bernoulli(params.loss))
        ++t.acks_lost;
      else
        acked = true;
    }
    if (!acked)
    {
      // The sender stops here; the receiver may still hold every frame (only acknowledgements lost).
      t.given_up = true;
      break;
    }
  }
  if (std::find(have.begin(), have.end(), false) != have.end())
    return t;
  std::vector<uint8_t> message;
  for (const auto& part : received)
    message.insert(message.end(), part.begin(), part.end());
  try
  {
    t.route = decodeRoute(message);
  }
  catch (const RouteCodecError&)
  {
    t.route_refused = true;
  }
  return t;
}

}  // namespace lab
}  // namespace lm_nav
