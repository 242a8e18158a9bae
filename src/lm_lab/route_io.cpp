#include "lm_nav/lab/route_io.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <climits>
#include <cstdlib>
#include <string_view>

namespace lm_nav
{
namespace core
{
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
  if (!view.empty() && view.size() <= 9 &&
      std::all_of(view.begin(), view.end(), [](char c) { return c >= '0' && c <= '9'; }))
  {
    int v = 0;
    for (char c : view)
      v = v * 10 + (c - '0');
    return v;
  }
  const std::string field(view);
  if (field.empty())
    throw RouteFormatError(line, std::string("empty ") + name);
  errno = 0;
  char* end = nullptr;
  const long v = std::strtol(field.c_str(), &end, 10);
  if (*end != '\0')
    throw RouteFormatError(line, std::string(name) + " '" + field + "' is not a number");
  if (v < 0)
    throw RouteFormatError(line, std::string(name) + " " + field + " is negative");
  if (errno == ERANGE || v > INT_MAX)
    throw RouteFormatError(line, std::string(name) + " " + field + " is too large");
  return static_cast<int>(v);
}

Direction parseDir(std::string_view field, int line)
{
  for (Direction d : {Direction::R, Direction::FR, Direction::F, Direction::FL, Direction::L})
  {
    if (field == toString(d))
      return d;
  }
  throw RouteFormatError(line, "unknown direction '" + std::string(field) + "' (expected R, FR, F, FL or L)");
}

/// Calls fn(fields, line_number) for every content line, skipping the optional header.
template <typename Fn>
void forEachLine(std::istream& in, const char* header, size_t field_count, Fn fn)
{
  std::string line;
  std::vector<std::string_view> fields;
  int n = 0;
  bool first_content = true;
  while (std::getline(in, line))
  {
    ++n;
    if (!line.empty() && line.back() == '\r')
      line.pop_back();
    const std::string_view t = trim(line);
    if (t.empty() || t[0] == '#')
      continue;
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
        continue;
    }
    split(t, fields);
    if (fields.size() != field_count)
      throw RouteFormatError(n, "expected " + std::to_string(field_count) + " fields " + header + ", got " +
                                    std::to_string(fields.size()));
    fn(fields, n);
  }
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
  forEachLine(in, kRawHeader, 3,
              [&](const std::vector<std::string_view>& f, int n)
              {
                t.step = parseStep(f[0], "step", n);
                t.dir = parseDir(f[1], n);
                if (f[2].empty())
                  throw RouteFormatError(n, "empty colour");
                if (any && t.step < last)
                  throw RouteFormatError(n, "step " + std::to_string(t.step) + " comes after step " +
                                                std::to_string(last) + " (steps must not go backwards)");
                any = true;
                last = t.step;
                t.colour.assign(f[2].data(), f[2].size());
                sink(t);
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
  forEachLine(in, kRecordHeader, 5,
              [&](const std::vector<std::string_view>& f, int n)
              {
                RouteRecord r;
                r.first_step = parseStep(f[0], "first_step", n);
                r.first_dir = parseDir(f[1], n);
                r.last_step = parseStep(f[2], "last_step", n);
                r.last_dir = parseDir(f[3], n);
                if (f[4].empty())
                  throw RouteFormatError(n, "empty colour");
                r.colour.assign(f[4].data(), f[4].size());
                if (r.last_step < r.first_step)
                  throw RouteFormatError(n, "last_step " + std::to_string(r.last_step) + " is before first_step " +
                                                std::to_string(r.first_step));
                if (!out.empty() && r.last_step < out.back().last_step)
                  throw RouteFormatError(n, "records must be sorted by last_step (" + std::to_string(r.last_step) +
                                                " after " + std::to_string(out.back().last_step) + ")");
                out.push_back(r);
              });
  return out;
}

void appendRecord(std::string& out, const RouteRecord& r)
{
  char buf[64];
  char* p = std::to_chars(buf, buf + 16, r.first_step).ptr;
  *p++ = ',';
  for (const char* d = toString(r.first_dir); *d;)
    *p++ = *d++;
  *p++ = ',';
  p = std::to_chars(p, p + 16, r.last_step).ptr;
  *p++ = ',';
  for (const char* d = toString(r.last_dir); *d;)
    *p++ = *d++;
  *p++ = ',';
  out.append(buf, p);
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

}  // namespace core
}  // namespace lm_nav
