#include "lm_nav/lab/world_io.h"

#include <yaml-cpp/yaml.h>

#include <climits>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "lm_nav/core/param_text.h"
#include "lm_nav/lab/limits.h"
#include "lm_nav/lab/output_files.h"

namespace lm_nav
{
namespace core
{
namespace
{
std::string compose(const std::string& file, const std::string& field, const std::string& problem)
{
  return field.empty() ? file + ": " + problem : file + ": field '" + field + "': " + problem;
}

std::string cellText(Cell c)
{
  return "(" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")";
}

/// Reads typed fields and names the failing one in its error.
class Reader
{
public:
  explicit Reader(std::string file) : file_(std::move(file))
  {
  }

  [[noreturn]] void fail(const std::string& field, const std::string& problem) const
  {
    throw WorldFileError(file_, field, problem);
  }

  YAML::Node require(const YAML::Node& map, const std::string& key, const std::string& path) const
  {
    const YAML::Node n = map[key];
    if (!n || n.IsNull())
      fail("", "missing field '" + path + "'");
    return n;
  }

  void requireMap(const YAML::Node& n, const std::string& path) const
  {
    if (!n.IsMap())
      fail(path, "expected a mapping");
  }

  /// Refuses unknown and repeated keys (yaml-cpp keeps a repeated key and reads the first).
  void onlyKeys(const YAML::Node& map, const std::set<std::string>& keys, const std::string& prefix) const
  {
    std::set<std::string> seen;
    for (const auto& kv : map)
    {
      const std::string k = kv.first.as<std::string>();
      if (!keys.count(k))
        fail("", "unknown field '" + prefix + k + "'");
      if (!seen.insert(k).second)
        fail(prefix + k, "given twice");
    }
  }

  int64_t asInt(const YAML::Node& n, const std::string& path) const
  {
    if (!n.IsScalar())
      fail(path, "expected an integer");
    const std::string s = n.Scalar();
    const auto v = parseInt64(s);
    if (!v)
      fail(path, "expected an integer, got '" + s + "'");
    return *v;
  }

  double asDouble(const YAML::Node& n, const std::string& path) const
  {
    if (!n.IsScalar())
      fail(path, "expected a number");
    const std::string s = n.Scalar();
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0' || !std::isfinite(v))
      fail(path, "expected a number, got '" + s + "'");
    return v;
  }

  std::string asString(const YAML::Node& n, const std::string& path) const
  {
    if (!n.IsScalar())
      fail(path, "expected a string");
    if (n.Scalar().empty())
      fail(path, "is empty");
    return n.Scalar();
  }

  /// `count` integers, each checked against [lo, hi] before it is narrowed.
  std::vector<int> asInts(const YAML::Node& n, size_t count, const std::string& path, const std::string& shape,
                          int64_t lo, int64_t hi) const
  {
    if (!n.IsSequence() || n.size() != count)
      fail(path, "expected " + shape);
    std::vector<int> out;
    for (size_t i = 0; i < count; ++i)
    {
      const YAML::Node e = n[i];
      if (!e.IsScalar())
        fail(path, "expected " + shape);
      const auto v = parseInt64(e.Scalar());
      if (!v)
        fail(path, "expected " + shape + ", got '" + e.Scalar() + "'");
      if (*v < lo || *v > hi)
        fail(path, "value " + e.Scalar() + " is outside " + std::to_string(lo) + ".." + std::to_string(hi));
      out.push_back(static_cast<int>(*v));
    }
    return out;
  }

  /// Cells are range-checked against the grid by the caller; this only keeps them from wrapping.
  Cell asCell(const YAML::Node& n, const std::string& path) const
  {
    const std::vector<int> v = asInts(n, 2, path, "[x, y]", INT32_MIN, INT32_MAX);
    return Cell{v[0], v[1]};
  }

private:
  std::string file_;
};

/// Describes what already stands on a cell, for "is inside ..." messages; empty when free.
class Occupancy
{
public:
  Occupancy(const World& w) : w_(w)
  {
  }
  std::string what(Cell c) const
  {
    if (w_.isObstacle(c))
    {
      const auto& blocks = w_.obstacleBlocks();
      for (size_t i = 0; i < blocks.size(); ++i)
      {
        for (Cell bc : w_.blockCells(blocks[i]))
        {
          if (bc == c)
            return "is inside obstacle block obstacles[" + std::to_string(i) + "]";
        }
      }
    }
    const int lm = w_.landmarkAt(c);
    if (lm >= 0)
      return "is on landmark landmarks[" + std::to_string(lm) + "] ('" + w_.landmarks()[lm].colour + "')";
    return "";
  }

private:
  const World& w_;
};

World build(const YAML::Node& root, const std::string& file)
{
  const Reader r(file);
  if (!root.IsMap())
    r.fail("", "expected a mapping at the top level");
  r.onlyKeys(root, {"width", "height", "topology", "home", "target", "landmarks", "obstacles"}, "");

  const int64_t width = r.asInt(r.require(root, "width", "width"), "width");
  if (width < 1 || width > kMaxWorldSide)
    r.fail("width", "must be in 1.." + std::to_string(kMaxWorldSide) + ", got " + std::to_string(width));
  const int64_t height = r.asInt(r.require(root, "height", "height"), "height");
  if (height < 1 || height > kMaxWorldSide)
    r.fail("height", "must be in 1.." + std::to_string(kMaxWorldSide) + ", got " + std::to_string(height));
  if (width * height > kMaxWorldCells)
    r.fail("", std::to_string(width) + " x " + std::to_string(height) + " = " + std::to_string(width * height) +
                   " cells is more than the limit of " + std::to_string(kMaxWorldCells));
  const std::string topo_text = r.asString(r.require(root, "topology", "topology"), "topology");
  const auto topology = parseTopology(topo_text);
  if (!topology)
    r.fail("topology", "unknown value '" + topo_text + "' (expected bounded or torus)");

  World w(static_cast<int>(width), static_cast<int>(height), *topology);
  const std::string grid = std::to_string(width) + " x " + std::to_string(height) + " grid";
  auto on_grid = [&](Cell c, const std::string& path)
  {
    if (!w.inside(c))
      r.fail(path, cellText(c) + " is off the " + grid);
  };

  // Home first (obstacle blocks may not cover it), parsed but placed after the obstacles are known.
  const YAML::Node home_node = r.require(root, "home", "home");
  r.requireMap(home_node, "home");
  r.onlyKeys(home_node, {"cell", "heading", "nest_colour"}, "home.");
  Home home;
  home.cell = r.asCell(r.require(home_node, "cell", "home.cell"), "home.cell");
  on_grid(home.cell, "home.cell");
  if (home_node["heading"])
    home.heading_deg = r.asDouble(home_node["heading"], "home.heading");
  if (home_node["nest_colour"])
    home.nest_colour = r.asString(home_node["nest_colour"], "home.nest_colour");

  std::vector<ObstacleBlock> blocks;
  if (const YAML::Node obs = root["obstacles"])
  {
    if (!obs.IsSequence())
      r.fail("obstacles", "expected a list of [x, y, w, h]");
    if (static_cast<int64_t>(obs.size()) > kMaxObstacleBlocks)
      r.fail("obstacles",
             std::to_string(obs.size()) + " blocks is more than the limit of " + std::to_string(kMaxObstacleBlocks));
    int64_t block_cells = 0;
    for (size_t i = 0; i < obs.size(); ++i)
    {
      const std::string path = "obstacles[" + std::to_string(i) + "]";
      const std::vector<int> v = r.asInts(obs[i], 4, path, "[x, y, w, h]", INT32_MIN, INT32_MAX);
      ObstacleBlock b{v[0], v[1], v[2], v[3]};
      if (b.w < 1 || b.h < 1)
        r.fail(path, "size must be at least 1 x 1, got " + std::to_string(b.w) + " x " + std::to_string(b.h));
      // A block wraps on a torus and is clipped when bounded: no side longer than the grid's.
      if (b.w > width || b.h > height)
        r.fail(path, "size " + std::to_string(b.w) + " x " + std::to_string(b.h) + " is larger than the " + grid);
      block_cells += static_cast<int64_t>(b.w) * b.h;
      if (block_cells > kMaxBlockCells)
        r.fail(path, "the blocks up to this one cover " + std::to_string(block_cells) +
                         " cells, more than the limit of " + std::to_string(kMaxBlockCells));
      if (!w.inside(Cell{b.x, b.y}))
        r.fail(path, "corner " + cellText(Cell{b.x, b.y}) + " is off the " + grid);
      for (Cell c : w.blockCells(b))
      {
        if (c == home.cell)
          r.fail("home.cell", cellText(c) + " is inside obstacle block " + path);
      }
      blocks.push_back(b);
    }
  }
  // The real home before the blocks: the world's default home is not the file's.
  w.setHome(home);
  w.setObstacleBlocks(blocks);
  const Occupancy occupied(w);

  const YAML::Node lms = r.require(root, "landmarks", "landmarks");
  if (!lms.IsSequence())
    r.fail("landmarks", "expected a list");
  if (static_cast<int64_t>(lms.size()) > kMaxLandmarks)
    r.fail("landmarks",
           std::to_string(lms.size()) + " landmarks is more than the limit of " + std::to_string(kMaxLandmarks));
  std::map<std::string, size_t> colours;
  for (size_t i = 0; i < lms.size(); ++i)
  {
    const std::string path = "landmarks[" + std::to_string(i) + "]";
    r.requireMap(lms[i], path);
    r.onlyKeys(lms[i], {"colour", "cell", "display"}, path + ".");
    Landmark lm;
    lm.colour = r.asString(r.require(lms[i], "colour", path + ".colour"), path + ".colour");
    lm.cell = r.asCell(r.require(lms[i], "cell", path + ".cell"), path + ".cell");
    on_grid(lm.cell, path + ".cell");
    const auto dup = colours.find(lm.colour);
    if (dup != colours.end())
      r.fail(path + ".colour",
             "duplicate colour '" + lm.colour + "' (also landmarks[" + std::to_string(dup->second) + "])");
    if (lm.colour == home.nest_colour)
      r.fail(path + ".colour", "colour '" + lm.colour + "' is the nest's colour (home.nest_colour)");
    const std::string there = occupied.what(lm.cell);
    if (!there.empty())
      r.fail(path + ".cell", cellText(lm.cell) + " " + there);
    if (lm.cell == home.cell)
      r.fail(path + ".cell", cellText(lm.cell) + " is home");
    if (const YAML::Node d = lms[i]["display"])
    {
      const std::vector<int> rgb = r.asInts(d, 3, path + ".display", "[r, g, b]", 0, 255);
      lm.display = Rgb{static_cast<uint8_t>(rgb[0]), static_cast<uint8_t>(rgb[1]), static_cast<uint8_t>(rgb[2])};
    }
    else
    {
      lm.display = Rgb{128, 128, 128};
    }
    colours[lm.colour] = i;
    w.addLandmark(lm);
  }

  const YAML::Node t = r.require(root, "target", "target");
  r.requireMap(t, "target");
  r.onlyKeys(t, {"colour", "cell"}, "target.");
  Target target;
  target.colour = r.asString(r.require(t, "colour", "target.colour"), "target.colour");
  target.cell = r.asCell(r.require(t, "cell", "target.cell"), "target.cell");
  on_grid(target.cell, "target.cell");
  if (colours.count(target.colour))
    r.fail("target.colour", "colour '" + target.colour + "' is also the colour of landmarks[" +
                                std::to_string(colours[target.colour]) + "]");
  if (target.colour == home.nest_colour)
    r.fail("target.colour", "colour '" + target.colour + "' is the nest's colour (home.nest_colour)");
  const std::string there = occupied.what(target.cell);
  if (!there.empty())
    r.fail("target.cell", cellText(target.cell) + " " + there);
  if (target.cell == home.cell)
    r.fail("target.cell", cellText(target.cell) + " is home");
  w.setTarget(target);
  return w;
}

std::string fmtNumber(double v)
{
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.15g", v);
  return buf;
}
}  // namespace

WorldFileError::WorldFileError(const std::string& file, const std::string& field, const std::string& problem)
  : std::runtime_error(compose(file, field, problem)), file_(file), field_(field), problem_(problem)
{
}

World parseWorld(const std::string& yaml_text, const std::string& source)
{
  YAML::Node root;
  try
  {
    root = YAML::Load(yaml_text);
  }
  catch (const YAML::ParserException& e)
  {
    throw WorldFileError(source, "",
                         "YAML syntax error at line " + std::to_string(e.mark.line + 1) + ", column " +
                             std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
  if (!root || root.IsNull())
    throw WorldFileError(source, "", "the file is empty");
  try
  {
    return build(root, source);
  }
  catch (const YAML::Exception& e)
  {
    // Structural surprises yaml-cpp finds before our checks do (e.g. a key that is not a scalar).
    throw WorldFileError(source, "", e.msg);
  }
}

World loadWorld(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
    throw WorldFileError(path, "", "cannot open the file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parseWorld(ss.str(), path);
}

std::string worldToYaml(const World& w)
{
  std::ostringstream os;
  os << "# lm_nav world: x grows east, y north; cells are [x, y]; obstacles are blocks [x, y, w, h]\n";
  os << "width: " << w.width() << "\n";
  os << "height: " << w.height() << "\n";
  os << "topology: " << toString(w.topology()) << "\n";
  const Home& h = w.home();
  os << "home: {cell: [" << h.cell.x << ", " << h.cell.y << "], heading: " << fmtNumber(h.heading_deg)
     << ", nest_colour: " << h.nest_colour << "}\n";
  if (w.target())
    os << "target: {colour: " << w.target()->colour << ", cell: [" << w.target()->cell.x << ", " << w.target()->cell.y
       << "]}\n";
  os << "landmarks:\n";
  for (const Landmark& lm : w.landmarks())
  {
    os << "  - {colour: " << lm.colour << ", cell: [" << lm.cell.x << ", " << lm.cell.y << "], display: ["
       << int(lm.display.r) << ", " << int(lm.display.g) << ", " << int(lm.display.b) << "]}\n";
  }
  if (w.obstacleBlocks().empty())
  {
    os << "obstacles: []\n";
  }
  else
  {
    os << "obstacles:\n";
    for (const ObstacleBlock& b : w.obstacleBlocks())
      os << "  - [" << b.x << ", " << b.y << ", " << b.w << ", " << b.h << "]\n";
  }
  return os.str();
}

void saveWorld(const World& world, const std::string& path)
{
  OutputFiles out;
  out.add(path, worldToYaml(world));
  out.commit();
}

}  // namespace core
}  // namespace lm_nav
