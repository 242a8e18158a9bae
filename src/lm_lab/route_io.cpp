#include "lm_nav/lab/route_io.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <string_view>

#include "lm_nav/core/param_text.h"
#include "lm_nav/core/route_codec.h"

namespace lm_nav
{
namespace lab
{
using namespace core;

namespace
{
/// isspace() of the "C" locale, which the tools keep: space, \t \n \v \f \r.
bool isSpace(char c)
{
  return c == ' ' || (c >= '\t' && c <= '\r');
}

// Lines are read into one buffer and cut into views: no copies but the colour that is kept.
std::string_view trim(std::string_view s)
{
  size_t a = 0, b = s.size();
  while (a < b && isSpace(s[a]))
    ++a;
  while (b > a && isSpace(s[b - 1]))
    --b;
  return s.substr(a, b - a);
}

void split(std::string_view line, std::vector<std::string_view>& fields)
{
  fields.clear();
  size_t start = 0;
  while (true)
  {
    const size_t comma = line.find(',', start);
    fields.push_back(
        trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos)
      break;
    start = comma + 1;
  }
}

int parseStep(std::string_view view, const char* name, int line)
{
  // Up to 9 plain digits cannot overflow: the common case, without strtol.
  if (!view.empty() && view.size() <= 9)
  {
    int v = 0;
    size_t i = 0;
    for (; i < view.size(); ++i)
    {
      const unsigned digit = static_cast<unsigned char>(view[i]) - unsigned{'0'};
      if (digit > 9)
        break;
      v = v * 10 + static_cast<int>(digit);
    }
    if (i == view.size())
      return v;
  }
  const std::string field(view);
  if (field.empty())
    throw RouteFormatError(line, std::string("empty ") + name);
  // The one integer grammar (parseUint64): digits only, so no '+1', and '-0' is negative too.
  const bool digits = field.find_first_not_of("0123456789") == std::string::npos;
  if (field[0] == '-' && field.size() > 1 && field.find_first_not_of("0123456789", 1) == std::string::npos)
    throw RouteFormatError(line, std::string(name) + " " + field + " is negative");
  if (!digits)
    throw RouteFormatError(line, std::string(name) + " '" + field + "' is not a number");
  const auto v = parseUint64(field);
  if (!v || *v > static_cast<uint64_t>(INT_MAX))
    throw RouteFormatError(line, std::string(name) + " " + field + " is too large");
  return static_cast<int>(*v);
}

/// The route format's colour grammar (colourProblem), checked once a run of lines: a route's
/// colours repeat line after line, and the check is then a comparison.
void checkColour(std::string_view colour, std::string& last_checked, int line)
{
  if (colour == last_checked)
    return;
  const std::string c(colour);
  const std::string bad = colourError(c);
  if (!bad.empty())
    throw RouteFormatError(line, bad);
  last_checked = c;
}

constexpr Direction kDirections[] = {Direction::R, Direction::FR, Direction::F, Direction::FL, Direction::L};

/// toString() of every direction, by its enum value: looked up once, not per line.
const std::string_view* directionNames()
{
  static const auto names = []
  {
    std::array<std::string_view, 5> n;
    for (Direction d : kDirections)
      n[static_cast<size_t>(d)] = toString(d);
    return n;
  }();
  return names.data();
}

Direction parseDir(std::string_view field, int line)
{
  const std::string_view* names = directionNames();
  // The likely direction from the field's shape, confirmed against its name.
  if (!field.empty() && field.size() <= 2)
  {
    Direction d = Direction::F;
    const char last = field.back();
    if (field.size() == 2)
      d = last == 'R' ? Direction::FR : Direction::FL;
    else if (last != 'F')
      d = last == 'R' ? Direction::R : Direction::L;
    if (field == names[static_cast<size_t>(d)])
      return d;
  }
  for (Direction d : kDirections)
  {
    if (field == names[static_cast<size_t>(d)])
      return d;
  }
  throw RouteFormatError(line, "unknown direction '" + std::string(field) + "' (expected R, FR, F, FL or L)");
}

/// Calls fn(line) for every line of `in`, as std::getline() splits them, reading in blocks.
template <typename Fn>
void forEachRawLine(std::istream& in, Fn fn)
{
  std::vector<char> block(1 << 16);
  std::string carry;  ///< a line cut by the end of a block
  while (in)
  {
    in.read(block.data(), static_cast<std::streamsize>(block.size()));
    const char* p = block.data();
    const char* const end = p + in.gcount();
    while (p < end)
    {
      const char* nl = static_cast<const char*>(std::memchr(p, '\n', static_cast<size_t>(end - p)));
      if (!nl)
      {
        carry.append(p, end);
        break;
      }
      if (carry.empty())
      {
        fn(std::string_view(p, static_cast<size_t>(nl - p)));
      }
      else
      {
        carry.append(p, nl);
        fn(std::string_view(carry));
        carry.clear();
      }
      p = nl + 1;
    }
  }
  if (!carry.empty())
    fn(std::string_view(carry));
}

/// Reads a raw triple line that needs no trimming and no checks beyond these: a step of at most 9
/// digits first, a direction's name, a colour with no comma, nothing with white space at either
/// end. Most lines are such lines, read here without splitting them; forEachLine() reads them into
/// the same values. False for any other line, left to forEachLine() (which names what is wrong).
bool plainTriple(std::string_view line, int& step, Direction& dir, std::string_view& colour)
{
  size_t k = 0;
  int v = 0;
  for (; k < line.size() && k < 10; ++k)
  {
    const unsigned digit = static_cast<unsigned char>(line[k]) - unsigned{'0'};
    if (digit > 9)
      break;
    // Nine digits always fit an int; a tenth only says the line is not plain.
    if (k < 9)
      v = v * 10 + static_cast<int>(digit);
  }
  if (k == 0 || k > 9 || k == line.size() || line[k] != ',')
    return false;
  const size_t dir_begin = k + 1;
  const size_t dir_end = line.find(',', dir_begin);
  if (dir_end == std::string_view::npos || dir_end - dir_begin > 2 || dir_end == dir_begin)
    return false;
  const std::string_view d = line.substr(dir_begin, dir_end - dir_begin);
  // The likely direction from the name's shape, confirmed against the name.
  Direction guess = Direction::F;
  if (d.size() == 2)
    guess = d.back() == 'R' ? Direction::FR : Direction::FL;
  else if (d.back() != 'F')
    guess = d.back() == 'R' ? Direction::R : Direction::L;
  if (d != directionNames()[static_cast<size_t>(guess)])
    return false;
  colour = line.substr(dir_end + 1);
  if (colour.empty() || isSpace(colour.front()) || isSpace(colour.back()) ||
      std::memchr(colour.data(), ',', colour.size()))
    return false;
  step = v;
  dir = guess;
  return true;
}

/// Calls fn(fields, line_number) for every content line, skipping the optional header.
template <typename Fn, typename Plain>
void forEachLine(std::istream& in, const char* header, size_t field_count, Fn fn, Plain plain)
{
  std::vector<std::string_view> fields;
  int n = 0;
  bool first_content = true;
  forEachRawLine(in,
                 [&](std::string_view line)
                 {
                   ++n;
                   if (!first_content && plain(line, n))
                     return;
                   if (!line.empty() && line.back() == '\r')
                     line.remove_suffix(1);
                   const std::string_view t = trim(line);
                   if (t.empty() || t[0] == '#')
                     return;
                   if (first_content)
                   {
                     first_content = false;
                     std::string compact;
                     for (char c : t)
                     {
                       if (!isSpace(c))
                         compact += c;
                     }
                     if (compact == header)
                       return;
                   }
                   split(t, fields);
                   if (fields.size() != field_count)
                     throw RouteFormatError(n, "expected " + std::to_string(field_count) + " fields " + header +
                                                   ", got " + std::to_string(fields.size()));
                   fn(fields, n);
                 });
}
}  // namespace

RouteFormatError::RouteFormatError(int line, const std::string& problem)
  : std::runtime_error("line " + std::to_string(line) + ": " + problem), line_(line)
{
}

void readRawTriples(std::istream& in, const std::function<void(const RawTriple&)>& sink)
{
  bool any = false;
  int last = 0;
  RawTriple t;
  std::string checked;
  auto accept = [&](int step, Direction dir, std::string_view colour, int n)
  {
    checkColour(colour, checked, n);
    if (any && step < last)
      throw RouteFormatError(n, "step " + std::to_string(step) + " comes after step " + std::to_string(last) +
                                    " (steps must not go backwards)");
    any = true;
    last = step;
    t.step = step;
    t.dir = dir;
    // Colours are mostly of one length: copied in place then.
    if (t.colour.size() == colour.size())
      std::memcpy(&t.colour[0], colour.data(), colour.size());
    else
      t.colour.assign(colour.data(), colour.size());
    sink(t);
  };
  forEachLine(
      in, kRawHeader, 3,
      [&](const std::vector<std::string_view>& f, int n)
      {
        const int step = parseStep(f[0], "step", n);
        const Direction dir = parseDir(f[1], n);
        if (f[2].empty())
          throw RouteFormatError(n, "empty colour");
        accept(step, dir, f[2], n);
      },
      [&](std::string_view line, int n)
      {
        int step;
        Direction dir;
        std::string_view colour;
        if (!plainTriple(line, step, dir, colour))
          return false;
        accept(step, dir, colour, n);
        return true;
      });
}

std::vector<RawTriple> readRawTriples(std::istream& in)
{
  std::vector<RawTriple> out;
  readRawTriples(in, [&](const RawTriple& t) { out.push_back(t); });
  return out;
}

std::vector<RouteRecord> readRecords(std::istream& in)
{
  std::vector<RouteRecord> out;
  std::string checked;
  forEachLine(
      in, kRecordHeader, 5,
      [&](const std::vector<std::string_view>& f, int n)
      {
        RouteRecord r;
        r.first_step = parseStep(f[0], "first_step", n);
        r.first_dir = parseDir(f[1], n);
        r.last_step = parseStep(f[2], "last_step", n);
        r.last_dir = parseDir(f[3], n);
        if (f[4].empty())
          throw RouteFormatError(n, "empty colour");
        checkColour(f[4], checked, n);
        r.colour.assign(f[4].data(), f[4].size());
        if (r.last_step < r.first_step)
          throw RouteFormatError(
              n, "last_step " + std::to_string(r.last_step) + " is before first_step " + std::to_string(r.first_step));
        if (!out.empty() && r.last_step < out.back().last_step)
          throw RouteFormatError(n, "records must be sorted by last_step (" + std::to_string(r.last_step) + " after " +
                                        std::to_string(out.back().last_step) + ")");
        out.push_back(r);
      },
      [](std::string_view, int) { return false; });
  return out;
}

void appendRecord(std::string& out, const RouteRecord& r)
{
  // Built in place, then appended at once: this runs for every record of a long route. The short
  // pieces are copied a character at a time, cheaper than calls for so few.
  const std::string_view* names = directionNames();
  char buf[96];
  char* p = buf;
  auto put = [&p](std::string_view text)
  {
    for (char c : text)
      *p++ = c;
  };
  p = std::to_chars(p, p + 12, r.first_step).ptr;
  *p++ = ',';
  put(names[static_cast<size_t>(r.first_dir)]);
  *p++ = ',';
  p = std::to_chars(p, p + 12, r.last_step).ptr;
  *p++ = ',';
  put(names[static_cast<size_t>(r.last_dir)]);
  *p++ = ',';
  if (r.colour.size() < static_cast<size_t>(buf + sizeof(buf) - p))
  {
    put(r.colour);
    *p++ = '\n';
    out.append(buf, static_cast<size_t>(p - buf));
    return;
  }
  out.append(buf, static_cast<size_t>(p - buf));
  out += r.colour;
  out += '\n';
}

void writeRecord(std::ostream& out, const RouteRecord& r)
{
  std::string line;
  appendRecord(line, r);
  out << line;
}

void writeRecords(std::ostream& out, const std::vector<RouteRecord>& records)
{
  out << kRecordHeader << '\n';
  for (const RouteRecord& r : records)
    writeRecord(out, r);
}

void writePlan(std::ostream& out, const std::vector<PlanStep>& plan)
{
  out << kPlanHeader << '\n';
  for (size_t i = 0; i < plan.size(); ++i)
    out << i << ',' << plan[i].colour << ',' << toString(plan[i].behaviour) << '\n';
}

}  // namespace lab
}  // namespace lm_nav
