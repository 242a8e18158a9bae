#include "lm_nav/core/route_codec.h"

#include <array>
#include <cstdio>
#include <unordered_map>

namespace lm_nav
{
namespace core
{
namespace
{
constexpr size_t kCrcBytes = 4;
constexpr size_t kMinRecordBytes = 4;  // colour index, step delta, span, directions: 1 byte each
constexpr size_t kMinColourBytes = 2;  // length and one byte
constexpr size_t kMaxVarintBytes = 5;  // 32-bit values

std::string hex(uint32_t v, int digits)
{
  char buf[16];
  std::snprintf(buf, sizeof(buf), "0x%0*x", digits, v);
  return buf;
}

std::string tooMany(const std::string& what, size_t n, size_t limit)
{
  return "too many " + what + ": " + std::to_string(n) + " (the limit is " + std::to_string(limit) + ")";
}

size_t varintSize(uint64_t v)
{
  size_t n = 1;
  for (; v >= 0x80; v >>= 7)
    ++n;
  return n;
}

void putVarint(std::vector<uint8_t>& out, uint64_t v)
{
  for (; v >= 0x80; v >>= 7)
    out.push_back(static_cast<uint8_t>(v | 0x80));
  out.push_back(static_cast<uint8_t>(v));
}

void putString(std::vector<uint8_t>& out, const std::string& s)
{
  putVarint(out, s.size());
  out.insert(out.end(), s.begin(), s.end());
}

uint8_t directionCode(Direction d)
{
  return static_cast<uint8_t>(d);
}

constexpr Direction kDirections[] = {Direction::R, Direction::FR, Direction::F, Direction::FL, Direction::L};

/// Checks a route against the format before anything is built from it.
void checkEncodable(const PackedRoute& route)
{
  const std::vector<RouteRecord>& rs = route.records();
  if (rs.size() > kRouteMaxRecords)
    throw RouteCodecError(tooMany("records", rs.size(), kRouteMaxRecords));
  const std::string target = colourProblem(route.targetColour(), true);
  if (!target.empty())
    throw RouteCodecError("target colour '" + route.targetColour() + "' " + target);
  for (size_t i = 0; i < rs.size(); ++i)
  {
    const RouteRecord& r = rs[i];
    const std::string at = "record " + std::to_string(i) + ": ";
    if (r.first_step < 0)
      throw RouteCodecError(at + "first_step " + std::to_string(r.first_step) + " is negative");
    if (r.last_step < r.first_step)
      throw RouteCodecError(at + "last_step " + std::to_string(r.last_step) + " is before first_step " +
                            std::to_string(r.first_step));
    if (i > 0 && r.last_step < rs[i - 1].last_step)
      throw RouteCodecError(at + "records are not sorted by last_step (" + std::to_string(r.last_step) + " after " +
                            std::to_string(rs[i - 1].last_step) + ")");
    const std::string colour = colourProblem(r.colour, false);
    if (!colour.empty())
      throw RouteCodecError(at + "colour '" + r.colour + "' " + colour);
  }
}

/// Bounds-checked reading of the bytes [0, end); every failure names the byte.
class Reader
{
public:
  Reader(const uint8_t* data, size_t end) : data_(data), end_(end)
  {
  }
  size_t pos() const
  {
    return pos_;
  }
  size_t left() const
  {
    return end_ - pos_;
  }
  uint8_t byte(const char* what)
  {
    need(1, what);
    return data_[pos_++];
  }
  uint32_t varint(const char* what)
  {
    const size_t start = pos_;
    uint64_t v = 0;
    for (size_t i = 0; i < kMaxVarintBytes; ++i)
    {
      const uint8_t b = byte(what);
      v |= static_cast<uint64_t>(b & 0x7f) << (7 * i);
      if (!(b & 0x80))
      {
        // One way to write each value, so that equal routes have equal bytes.
        if (b == 0 && i > 0)
          throw RouteCodecError("over-long " + std::string(what) + " at byte " + std::to_string(start));
        if (v > 0xffffffffu)
          throw RouteCodecError(std::string(what) + " at byte " + std::to_string(start) + " is over 32 bits");
        return static_cast<uint32_t>(v);
      }
    }
    throw RouteCodecError(std::string(what) + " at byte " + std::to_string(start) + " is longer than " +
                          std::to_string(kMaxVarintBytes) + " bytes");
  }
  std::string string(size_t n, const char* what)
  {
    need(n, what);
    std::string s(reinterpret_cast<const char*>(data_ + pos_), n);
    pos_ += n;
    return s;
  }

private:
  void need(size_t n, const char* what) const
  {
    if (n > left())
      throw RouteCodecError("truncated at byte " + std::to_string(end_) + ": the " + what + " at byte " +
                            std::to_string(pos_) + " needs " + std::to_string(n) + " more");
  }

  const uint8_t* data_;
  size_t end_;
  size_t pos_ = 0;
};

/// Magic, version and length; returns the length the header declares, checked against `size`.
size_t readPreamble(Reader& in, size_t size)
{
  const uint8_t m0 = in.byte("magic");
  const uint8_t m1 = in.byte("magic");
  if (m0 != kRouteMagic0 || m1 != kRouteMagic1)
    throw RouteCodecError("bad magic " + hex(m0, 2) + " " + hex(m1, 2) + " (expected " + hex(kRouteMagic0, 2) + " " +
                          hex(kRouteMagic1, 2) + ", \"LR\")");
  const uint8_t version = in.byte("version");
  if (version != kRouteFormatVersion)
    throw RouteCodecError("unknown version " + std::to_string(version) + " (this build reads version " +
                          std::to_string(kRouteFormatVersion) + ")");
  const size_t length = in.varint("length");
  if (length > kRouteMaxBytes)
    throw RouteCodecError("length " + std::to_string(length) + " is over the limit of " +
                          std::to_string(kRouteMaxBytes) + " bytes");
  if (length < in.pos() + kCrcBytes)
    throw RouteCodecError("length " + std::to_string(length) + " is shorter than the header and the CRC");
  if (size < length)
    throw RouteCodecError("truncated at byte " + std::to_string(size) + ": the header declares " +
                          std::to_string(length) + " bytes");
  if (size > length)
    throw RouteCodecError(std::to_string(size - length) + " bytes after the end of the route at byte " +
                          std::to_string(length));
  return length;
}

std::vector<std::string> readColourTable(Reader& in, size_t count)
{
  std::vector<std::string> colours;
  colours.reserve(count);
  std::unordered_map<std::string, size_t> seen;
  for (size_t i = 0; i < count; ++i)
  {
    const std::string at = "colour " + std::to_string(i);
    const size_t start = in.pos();
    const size_t len = in.varint("colour length");
    if (len > kRouteMaxColourLength)
      throw RouteCodecError(at + " at byte " + std::to_string(start) + " has " + std::to_string(len) +
                            " bytes (the limit is " + std::to_string(kRouteMaxColourLength) + ")");
    std::string c = in.string(len, "colour");
    const std::string problem = colourProblem(c, false);
    if (!problem.empty())
      throw RouteCodecError(at + " at byte " + std::to_string(start) + " " + problem);
    if (!seen.emplace(c, i).second)
      throw RouteCodecError(at + " '" + c + "' is colour " + std::to_string(seen[c]) + " again");
    colours.push_back(std::move(c));
  }
  return colours;
}

RouteRecord readRecord(Reader& in, size_t i, const std::vector<std::string>& colours, int64_t& last_step)
{
  const std::string at = "record " + std::to_string(i) + " at byte " + std::to_string(in.pos());
  const size_t colour = in.varint("colour index");
  if (colour >= colours.size())
    throw RouteCodecError(at + ": colour index " + std::to_string(colour) + " is outside the colour table of " +
                          std::to_string(colours.size()));
  const int64_t last = last_step + in.varint("step delta");
  if (last > kRouteMaxStep)
    throw RouteCodecError(at + ": last_step " + std::to_string(last) + " is over the limit " +
                          std::to_string(kRouteMaxStep));
  const int64_t span = in.varint("step span");
  if (span > last)
    throw RouteCodecError(at + ": span " + std::to_string(span) + " is longer than last_step " + std::to_string(last));
  const uint8_t dirs = in.byte("directions");
  const unsigned first_dir = dirs & 7u, last_dir = (dirs >> 3) & 7u;
  if ((dirs >> 6) != 0 || first_dir > 4 || last_dir > 4)
    throw RouteCodecError(at + ": bad direction byte " + hex(dirs, 2));
  last_step = last;
  return RouteRecord{static_cast<int>(last - span), kDirections[first_dir], static_cast<int>(last),
                     kDirections[last_dir], colours[colour]};
}

std::array<uint32_t, 256> makeCrcTable()
{
  std::array<uint32_t, 256> t{};
  for (uint32_t n = 0; n < 256; ++n)
  {
    uint32_t c = n;
    for (int k = 0; k < 8; ++k)
      c = (c & 1) ? 0xedb88320u ^ (c >> 1) : c >> 1;
    t[n] = c;
  }
  return t;
}

void putCrc(std::vector<uint8_t>& out)
{
  const uint32_t crc = crc32(out.data(), out.size());
  for (int k = 0; k < 4; ++k)
    out.push_back(static_cast<uint8_t>(crc >> (8 * k)));
}
}  // namespace

/// Empty when `c` may be a colour of the format, else what is wrong with it.
std::string colourProblem(const std::string& c, bool may_be_empty)
{
  if (c.empty())
    return may_be_empty ? "" : "is empty";
  if (c.size() > kRouteMaxColourLength)
    return "has " + std::to_string(c.size()) + " bytes (the limit is " + std::to_string(kRouteMaxColourLength) + ")";
  for (size_t i = 0; i < c.size(); ++i)
  {
    const auto b = static_cast<unsigned char>(c[i]);
    if (b < '!' || b > '~' || b == ',')  // what a CSV field carries untrimmed
      return "has byte " + hex(b, 2) + " at " + std::to_string(i) + " (only '!'..'~' except ',' are allowed)";
  }
  return "";
}

std::string colourError(const std::string& c, bool may_be_empty)
{
  const std::string bad = colourProblem(c, may_be_empty);
  if (bad.empty())
    return bad;
  const bool shown = c.size() <= 64 && std::all_of(c.begin(), c.end(), [](char ch) { return ch >= ' ' && ch <= '~'; });
  return "colour " + (shown ? "'" + c + "' " : std::string()) + bad;
}

uint32_t crc32(const uint8_t* data, size_t size, uint32_t crc)
{
  static const std::array<uint32_t, 256> table = makeCrcTable();
  crc = ~crc;
  for (size_t i = 0; i < size; ++i)
    crc = table[(crc ^ data[i]) & 0xffu] ^ (crc >> 8);
  return ~crc;
}

std::vector<uint8_t> encodeRoute(const PackedRoute& route)
{
  checkEncodable(route);
  std::vector<std::string> colours;
  std::unordered_map<std::string, size_t> index;
  for (const RouteRecord& r : route.records())
  {
    if (index.emplace(r.colour, colours.size()).second)
    {
      if (colours.size() == kRouteMaxColours)
        throw RouteCodecError(tooMany("colours", colours.size() + 1, kRouteMaxColours));
      colours.push_back(r.colour);
    }
  }
  std::vector<uint8_t> body;
  putVarint(body, route.size());
  putVarint(body, colours.size());
  putString(body, route.targetColour());
  for (const std::string& c : colours)
    putString(body, c);
  int last_step = 0;
  for (const RouteRecord& r : route.records())
  {
    putVarint(body, index[r.colour]);
    putVarint(body, static_cast<uint32_t>(r.last_step - last_step));
    putVarint(body, static_cast<uint32_t>(r.last_step - r.first_step));
    body.push_back(static_cast<uint8_t>(directionCode(r.first_dir) | directionCode(r.last_dir) << 3));
    last_step = r.last_step;
  }
  // The length counts itself: find the varint size that fits.
  size_t length = 3 + 1 + body.size() + kCrcBytes;
  while (varintSize(length) != length - 3 - body.size() - kCrcBytes)
    length = 3 + varintSize(length) + body.size() + kCrcBytes;
  std::vector<uint8_t> out = {kRouteMagic0, kRouteMagic1, kRouteFormatVersion};
  out.reserve(length);
  putVarint(out, length);
  out.insert(out.end(), body.begin(), body.end());
  putCrc(out);
  return out;
}

PackedRoute decodeRoute(const uint8_t* data, size_t size)
{
  Reader pre(data, size);
  const size_t length = readPreamble(pre, size);
  const size_t body_end = length - kCrcBytes;
  uint32_t stored = 0;
  for (size_t k = 0; k < kCrcBytes; ++k)
    stored |= static_cast<uint32_t>(data[body_end + k]) << (8 * k);
  const uint32_t computed = crc32(data, body_end);
  if (stored != computed)
    throw RouteCodecError("bad CRC: stored " + hex(stored, 8) + ", computed " + hex(computed, 8));

  Reader in(data, body_end);
  in.string(pre.pos(), "header");  // already checked
  const size_t records = in.varint("record count");
  if (records > kRouteMaxRecords)
    throw RouteCodecError(tooMany("records", records, kRouteMaxRecords));
  const size_t colour_count = in.varint("colour count");
  if (colour_count > kRouteMaxColours)
    throw RouteCodecError(tooMany("colours", colour_count, kRouteMaxColours));
  if (colour_count > records)
    throw RouteCodecError(std::to_string(colour_count) + " colours for " + std::to_string(records) + " records");
  const size_t target_len = in.varint("target colour length");
  if (target_len > kRouteMaxColourLength)
    throw RouteCodecError("target colour has " + std::to_string(target_len) + " bytes (the limit is " +
                          std::to_string(kRouteMaxColourLength) + ")");
  const std::string target = in.string(target_len, "target colour");
  const std::string problem = colourProblem(target, true);
  if (!problem.empty())
    throw RouteCodecError("target colour " + problem);
  // Nothing is allocated for counts the remaining bytes cannot hold.
  if (colour_count * kMinColourBytes + records * kMinRecordBytes > in.left())
    throw RouteCodecError(std::to_string(records) + " records and " + std::to_string(colour_count) +
                          " colours need more than the " + std::to_string(in.left()) + " bytes left at byte " +
                          std::to_string(in.pos()));
  const std::vector<std::string> colours = readColourTable(in, colour_count);
  std::vector<RouteRecord> out;
  out.reserve(records);
  int64_t last_step = 0;
  for (size_t i = 0; i < records; ++i)
    out.push_back(readRecord(in, i, colours, last_step));
  if (in.left() != 0)
    throw RouteCodecError(std::to_string(in.left()) + " bytes left over after the records at byte " +
                          std::to_string(in.pos()));
  return PackedRoute(std::move(out), target);
}

namespace
{
size_t rosString(const std::string& s)
{
  return 4 + s.size();  // uint32 length, then the bytes
}

size_t digits(int64_t v)
{
  return std::to_string(v).size();
}

WireCost wireCostWithoutRaw(const PackedRoute& route, size_t raw_points, int scout_steps)
{
  WireCost w;
  w.records = route.size();
  w.raw_points = raw_points;
  w.scout_steps = scout_steps;
  w.packed_message = packedRouteMessageBytes(route);
  w.compact = encodeRoute(route).size();
  w.trajectory = 2 * sizeof(float) * static_cast<size_t>(scout_steps < 0 ? 0 : scout_steps);
  return w;
}
}  // namespace

size_t packedRouteMessageBytes(const PackedRoute& route, const std::string& frame_id, const std::string& id)
{
  const size_t header = 4 + 8 + rosString(frame_id);                                    // seq, stamp, frame_id
  size_t n = header + rosString(id) + rosString(route.targetColour()) + 1 + 4 + 4 + 4;  // reversed, counts, array
  for (const RouteRecord& r : route.records())
    n += 4 + 1 + 4 + 1 + rosString(r.colour);  // first_step, first_dir, last_step, last_dir (uint8), colour
  return n;
}

WireCost wireCost(const PackedRoute& route, size_t raw_points, int scout_steps)
{
  WireCost w = wireCostWithoutRaw(route, raw_points, scout_steps);
  size_t line_bytes = 0;
  for (const RouteRecord& r : route.records())
    line_bytes += digits(r.last_step) + 1 + std::string(toString(r.last_dir)).size() + 1 + r.colour.size() + 1;
  w.raw_csv = route.empty() ? 0 : (line_bytes * raw_points + route.size() / 2) / route.size();
  return w;
}

WireCost wireCost(const PackedRoute& route, const std::vector<RawTriple>& raw, int scout_steps)
{
  WireCost w = wireCostWithoutRaw(route, raw.size(), scout_steps);
  for (const RawTriple& t : raw)
    w.raw_csv += digits(t.step) + 1 + std::string(toString(t.dir)).size() + 1 + t.colour.size() + 1;
  return w;
}

}  // namespace core
}  // namespace lm_nav
