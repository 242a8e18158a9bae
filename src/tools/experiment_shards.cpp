#include "experiment_shards.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "cli.h"
#include "lm_nav/core/param_text.h"
#include "lm_nav/lab/limits.h"

namespace lm_nav
{
namespace tools
{
namespace
{
const char* kManifestTitle = "# lm_experiment shard, version 4";

std::string shardText(int index, int count)
{
  return std::to_string(index) + "/" + std::to_string(count);
}

/// A shard's line is short (a row of four followers is under 1 KiB): a longer one is refused as
/// it is read, before it is held in memory whole.
constexpr size_t kMaxShardLine = 64 * 1024;

/// std::getline, refusing a line longer than kMaxShardLine ("FILE line N: ...").
bool getLine(std::istream& in, std::string& line, const std::string& file, size_t n)
{
  line.clear();
  std::streambuf* buf = in.rdbuf();
  for (int c = buf->sbumpc(); c != std::char_traits<char>::eof(); c = buf->sbumpc())
  {
    if (c == '\n')
      return true;
    if (line.size() == kMaxShardLine)
      throw std::runtime_error(file + " line " + std::to_string(n) + ": longer than " + std::to_string(kMaxShardLine) +
                               " bytes (the limit)");
    line += static_cast<char>(c);
  }
  return !line.empty();
}

std::vector<std::string> split(const std::string& line)
{
  std::vector<std::string> out(1);
  for (char c : line)
  {
    if (c == ',')
      out.emplace_back();
    else
      out.back() += c;
  }
  return out;
}

/// One rows.csv line, read field by field; every problem names the file, line and field.
class RowReader
{
public:
  RowReader(const std::string& file, size_t line, const std::string& text)
    : where_(file + " line " + std::to_string(line)), fields_(split(text))
  {
  }
  [[noreturn]] void fail(const std::string& field, const std::string& problem) const
  {
    throw std::runtime_error(where_ + ": field '" + field + "': " + problem);
  }
  const std::string& text(const std::string& field)
  {
    if (next_ >= fields_.size())
      fail(field, "missing");
    return fields_[next_++];
  }
  int64_t integer(const std::string& field, int64_t lo, int64_t hi)
  {
    const std::string& v = text(field);
    const auto out = core::parseInt64(v);
    if (!out || *out < lo || *out > hi)
      fail(field, "'" + v + "' is not an integer in " + std::to_string(lo) + ".." + std::to_string(hi));
    return *out;
  }
  uint64_t seed(const std::string& field)
  {
    const std::string& v = text(field);
    const auto out = core::parseUint64(v);
    if (!out)
      fail(field, "'" + v + "' is not a seed");
    return *out;
  }
  bool flag(const std::string& field)
  {
    return integer(field, 0, 1) == 1;
  }
  int count(const std::string& field)
  {
    return static_cast<int>(integer(field, 0, 2147483647));
  }
  size_t size(const std::string& field)
  {
    return static_cast<size_t>(integer(field, 0, INT64_MAX));
  }
  template <typename T, typename Name>
  T choice(const std::string& field, const std::vector<T>& values, Name name)
  {
    const std::string& v = text(field);
    for (const T& x : values)
    {
      if (v == name(x))
        return x;
    }
    fail(field, "unknown value '" + v + "'");
  }
  void end() const
  {
    if (next_ != fields_.size())
      throw std::runtime_error(where_ + ": " + std::to_string(fields_.size()) + " fields, expected " +
                               std::to_string(next_));
  }

private:
  std::string where_;
  std::vector<std::string> fields_;
  size_t next_ = 0;
};

std::string rowLine(const std::string& batch, size_t kind, const lab::TrialRow& row)
{
  const lab::TrialResult& r = row.result;
  const core::WireCost& w = r.wire;
  std::ostringstream os;
  os << batch << ',' << kind << ',' << r.seed << ',' << core::toString(row.topology) << ',' << r.scout_found << ','
     << r.scout_steps << ',' << r.raw_points << ',' << r.packed_points << ',' << lab::toString(r.route_class) << ','
     << r.scout_home_run << ',' << r.scout_homed << ',' << r.scout_home_steps << ',' << w.records << ',' << w.raw_points
     << ',' << w.scout_steps << ',' << w.raw_csv << ',' << w.packed_message << ',' << w.compact << ',' << w.trajectory
     << ',' << r.scout_blind_ticks << ',' << r.followers.size();
  for (const lab::FollowerOutcome& f : r.followers)
    os << ',' << lab::toString(f.kind) << ',' << f.success << ',' << f.steps << ',' << f.lost_ticks << ','
       << f.success_in_remaining << ',' << f.home_run << ',' << f.homed << ',' << f.home_steps << ','
       << f.search.in_view << ',' << f.search.behind << ',' << f.search.hidden << ',' << f.search.out_of_range << ','
       << f.off_route_ticks << ',' << f.blind_ticks;
  os << '\n';
  return os.str();
}

lab::TrialRow readRow(RowReader& in)
{
  lab::TrialRow row;
  lab::TrialResult& r = row.result;
  core::WireCost& w = r.wire;
  r.seed = in.seed("seed");
  row.topology = in.choice("topology", std::vector<core::Topology>{core::Topology::Bounded, core::Topology::Torus},
                           [](core::Topology t) { return std::string(core::toString(t)); });
  r.scout_found = in.flag("scout_found");
  r.scout_steps = in.count("scout_steps");
  r.raw_points = in.size("raw_points");
  r.packed_points = in.size("packed_points");
  r.route_class =
      in.choice("route_class",
                std::vector<lab::RouteClass>{lab::RouteClass::Short, lab::RouteClass::Medium, lab::RouteClass::Long},
                [](lab::RouteClass c) { return std::string(lab::toString(c)); });
  r.scout_home_run = in.flag("scout_home_run");
  r.scout_homed = in.flag("scout_homed");
  r.scout_home_steps = in.count("scout_home_steps");
  w.records = in.size("wire_records");
  w.raw_points = in.size("wire_raw_points");
  w.scout_steps = in.count("wire_scout_steps");
  w.raw_csv = in.size("wire_raw_csv");
  w.packed_message = in.size("wire_packed_message");
  w.compact = in.size("wire_compact");
  w.trajectory = in.size("wire_trajectory");
  r.scout_blind_ticks = in.count("scout_blind_ticks");
  const int followers = static_cast<int>(in.integer("followers", 0, 4));
  for (int i = 0; i < followers; ++i)
  {
    lab::FollowerOutcome f;
    f.kind = in.choice("follower",
                       std::vector<lab::FollowerKind>{lab::FollowerKind::Route, lab::FollowerKind::None,
                                                      lab::FollowerKind::Walk, lab::FollowerKind::Replay},
                       [](lab::FollowerKind k) { return std::string(lab::toString(k)); });
    f.success = in.flag("success");
    f.steps = in.count("steps");
    f.lost_ticks = in.count("lost_ticks");
    f.success_in_remaining = in.flag("success_in_remaining");
    f.home_run = in.flag("home_run");
    f.homed = in.flag("homed");
    f.home_steps = in.count("home_steps");
    f.search.in_view = in.count("search_in_view");
    f.search.behind = in.count("search_behind");
    f.search.hidden = in.count("search_hidden");
    f.search.out_of_range = in.count("search_out_of_range");
    f.off_route_ticks = in.count("off_route_ticks");
    f.blind_ticks = in.count("blind_ticks");
    r.followers.push_back(f);
  }
  in.end();
  return row;
}
}  // namespace

std::pair<int, int> parseShard(const std::string& option, const std::string& text)
{
  const size_t slash = text.find('/');
  if (slash == std::string::npos)
    throw cli::UsageError(option + " '" + text + "': expected K/N, e.g. 2/3");
  const long count = cli::parseInt(option + " count", text.substr(slash + 1), 1, lab::kMaxTrials);
  const long index = cli::parseInt(option + " part", text.substr(0, slash), 1, count);
  return {static_cast<int>(index), static_cast<int>(count)};
}

Fields fileDigests(const Fields& files)
{
  Fields out;
  for (const auto& [key, path] : files)
  {
    std::ifstream in(path, std::ios::binary);
    if (!in)
      throw std::runtime_error(path + ": cannot open the file");
    uint64_t h = 14695981039346656037ull;
    for (char ch; in.get(ch);)
      h = (h ^ static_cast<unsigned char>(ch)) * 1099511628211ull;
    if (in.bad())
      throw std::runtime_error(path + ": cannot read the file");
    out.emplace_back(key, cli::format("%016llx", static_cast<unsigned long long>(h)));
  }
  return out;
}

void checkDigests(const ShardManifest& shard, const Fields& now)
{
  for (const auto& [key, value] : now)
  {
    const auto it = std::find_if(shard.fields.begin(), shard.fields.end(),
                                 [&key = key](const auto& kv) { return kv.first == key; });
    if (it == shard.fields.end() || it->second != value)
      throw std::runtime_error(shard.dir + ": field '" + key + "' is '" + (it == shard.fields.end() ? "" : it->second) +
                               "', but the file now reads '" + value + "' (it changed since the shards ran)");
  }
}

bool isDigestField(const std::string& key)
{
  return key.compare(0, 7, "digest-") == 0;
}

std::string manifestText(const ShardManifest& m)
{
  std::string out = std::string(kManifestTitle) + "\nshard: " + shardText(m.index, m.count) + "\n";
  for (const auto& [key, value] : m.fields)
  {
    if (value.find_first_of("\r\n") != std::string::npos)
      throw std::invalid_argument("--" + key + ": a value with a line break cannot be recorded in a shard");
    out += key + ": " + value + "\n";
  }
  return out;
}

ShardManifest readManifest(const std::string& dir)
{
  const std::string file = dir + "/shard.txt";
  std::ifstream in(file);
  if (!in)
    throw std::runtime_error(file + ": cannot open the file (not a shard's folder?)");
  ShardManifest m;
  m.dir = dir;
  std::string line;
  if (!getLine(in, line, file, 1) || line != kManifestTitle)
    throw std::runtime_error(file + " line 1: expected '" + kManifestTitle + "'");
  bool has_shard = false;
  for (size_t n = 2; getLine(in, line, file, n); ++n)
  {
    // A manifest holds the batch's options: a few dozen lines.
    if (n > 1000)
      throw std::runtime_error(file + ": more than 1000 lines (the limit)");
    const size_t colon = line.find(": ");
    if (colon == std::string::npos)
      throw std::runtime_error(file + " line " + std::to_string(n) + ": expected 'field: value'");
    const std::string key = line.substr(0, colon), value = line.substr(colon + 2);
    if (key == "shard")
    {
      try
      {
        std::tie(m.index, m.count) = parseShard("field 'shard'", value);
      }
      catch (const std::exception& e)
      {
        throw std::runtime_error(file + " line " + std::to_string(n) + ": " + e.what());
      }
      has_shard = true;
    }
    else
    {
      m.fields.emplace_back(key, value);
    }
  }
  if (in.bad())
    throw std::runtime_error(file + ": read error");
  if (!has_shard)
    throw std::runtime_error(file + ": field 'shard' missing");
  return m;
}

void checkShards(std::vector<ShardManifest>& shards)
{
  if (shards.empty())
    throw cli::UsageError("merge needs the shards' folders");
  const ShardManifest& first = shards.front();
  for (const ShardManifest& s : shards)
  {
    if (s.count != first.count)
      throw std::runtime_error(s.dir + ": field 'shard' is " + shardText(s.index, s.count) + ", but " + first.dir +
                               " is one of " + std::to_string(first.count));
    std::map<std::string, std::string> mine(s.fields.begin(), s.fields.end());
    std::map<std::string, std::string> theirs(first.fields.begin(), first.fields.end());
    for (const auto& [key, value] : theirs)
    {
      auto it = mine.find(key);
      if (it == mine.end())
        throw std::runtime_error(s.dir + ": field '" + key + "' missing, but " + first.dir + " has '" + value + "'");
      if (it->second != value)
        throw std::runtime_error(s.dir + ": field '" + key + "' is '" + it->second + "', but " + first.dir + " has '" +
                                 value + "'");
    }
    for (const auto& [key, value] : mine)
    {
      if (!theirs.count(key))
        throw std::runtime_error(s.dir + ": field '" + key + "' is '" + value + "', but " + first.dir + " has none");
    }
  }
  std::stable_sort(shards.begin(), shards.end(),
                   [](const ShardManifest& a, const ShardManifest& b) { return a.index < b.index; });
  for (size_t i = 1; i < shards.size(); ++i)
  {
    if (shards[i].index == shards[i - 1].index)
      throw std::runtime_error(shards[i].dir + ": field 'shard' is " + shardText(shards[i].index, first.count) +
                               ", as in " + shards[i - 1].dir + " (a part given twice)");
  }
  for (int k = 1; k <= first.count; ++k)
  {
    if (static_cast<size_t>(k) > shards.size() || shards[static_cast<size_t>(k) - 1].index != k)
      throw std::runtime_error("field 'shard': part " + shardText(k, first.count) +
                               " missing (no folder given has it)");
  }
}

std::string rowsHeader()
{
  return "batch,kind,seed,topology,scout_found,scout_steps,raw_points,packed_points,route_class,scout_home_run,"
         "scout_homed,scout_home_steps,wire_records,wire_raw_points,wire_scout_steps,wire_raw_csv,wire_packed_message,"
         "wire_compact,wire_trajectory,scout_blind_ticks,followers,then per follower: "
         "follower;success;steps;lost_ticks;success_in_remaining;home_run;homed;home_steps;search_in_view;"
         "search_behind;search_hidden;search_out_of_range;off_route_ticks;blind_ticks\n";
}

std::string rowsText(const std::string& batch, const std::vector<lab::TrialRow>& rows,
                     const std::vector<lab::WorldKind>& kinds)
{
  std::string out;
  for (const lab::TrialRow& row : rows)
  {
    size_t kind = 0;
    while (kind < kinds.size() && kinds[kind].name() != row.kind.name())
      ++kind;
    out += rowLine(batch, kind, row);
  }
  return out;
}

std::vector<std::vector<lab::TrialRow>> mergeRows(const std::vector<ShardManifest>& shards,
                                                  const std::vector<BatchShape>& shapes,
                                                  const std::vector<lab::WorldKind>& kinds, uint64_t first_seed)
{
  std::vector<std::vector<lab::TrialRow>> out(shapes.size());
  std::vector<std::vector<char>> filled(shapes.size());
  for (size_t b = 0; b < shapes.size(); ++b)
  {
    out[b].resize(shapes[b].trials * kinds.size());
    filled[b].assign(out[b].size(), 0);
  }
  for (const ShardManifest& s : shards)
  {
    const std::string file = s.dir + "/rows.csv";
    std::ifstream in(file);
    if (!in)
      throw std::runtime_error(file + ": cannot open the file");
    std::string line;
    if (!getLine(in, line, file, 1) || line + "\n" != rowsHeader())
      throw std::runtime_error(file + " line 1: not the rows header");
    std::vector<size_t> counts(shapes.size(), 0);
    for (size_t n = 2; getLine(in, line, file, n); ++n)
    {
      RowReader reader(file, n, line);
      const std::string& name = reader.text("batch");
      size_t b = 0;
      while (b < shapes.size() && shapes[b].name != name)
        ++b;
      if (b == shapes.size())
        reader.fail("batch", "'" + name + "' is no batch of this configuration");
      const auto kind = static_cast<size_t>(reader.integer("kind", 0, static_cast<int64_t>(kinds.size()) - 1));
      lab::TrialRow row = readRow(reader);
      const auto [lo, hi] = lab::shardTrials(shapes[b].trials, s.index, s.count);
      if (row.result.seed < first_seed + lo || row.result.seed >= first_seed + hi)
        reader.fail("seed", std::to_string(row.result.seed) + " is not in shard " + shardText(s.index, s.count) +
                                " (seeds " + std::to_string(first_seed + lo) + ".." +
                                std::to_string(first_seed + hi - 1) + ")");
      const size_t at = kind * shapes[b].trials + (row.result.seed - first_seed);
      if (filled[b][at])
        reader.fail("seed", std::to_string(row.result.seed) + " of kind " + std::to_string(kind) + " given twice");
      row.kind = kinds[kind];
      out[b][at] = std::move(row);
      filled[b][at] = 1;
      ++counts[b];
    }
    if (in.bad())
      throw std::runtime_error(file + ": read error");
    for (size_t b = 0; b < shapes.size(); ++b)
    {
      const auto [lo, hi] = lab::shardTrials(shapes[b].trials, s.index, s.count);
      if (counts[b] != (hi - lo) * kinds.size())
        throw std::runtime_error(file + ": field 'batch': '" + shapes[b].name + "' has " + std::to_string(counts[b]) +
                                 " rows, shard " + shardText(s.index, s.count) + " runs " +
                                 std::to_string((hi - lo) * kinds.size()));
    }
  }
  return out;
}

}  // namespace tools
}  // namespace lm_nav
