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
#include "lm_nav/core/route_codec.h"
#include "lm_nav/lab/limits.h"
#include "lm_nav/lab/output_files.h"
#include "lm_nav/lab/yaml_text.h"

namespace lm_nav
{
namespace lab
{
using namespace core;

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
    const auto v = parseNumber(s);
    if (!v)
      fail(path, "expected a number, got '" + s + "'");
    return *v;
  }

  std::string asString(const YAML::Node& n, const std::string& path) const
  {
    if (!n.IsScalar())
      fail(path, "expected a string");
    if (n.Scalar().empty())
      fail(path, "is empty");
    return n.Scalar();
  }

  /// A colour in the route format's grammar (colourProblem), so that every route can carry it.
  std::string asColour(const YAML::Node& n, const std::string& path) const
  {
    const std::string c = asString(n, path);
    const std::string bad = colourError(c);
    if (!bad.empty())
      fail(path, bad);
    return c;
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

/// A world file's sections, read in the order their checks depend on: the grid, home (no block may
/// cover it), the obstacle blocks, the landmarks (not on a block or home), the target (on none),
/// the food sources (on none, nor on the target).
class WorldReader
{
public:
  WorldReader(const YAML::Node& root, const std::string& file) : root_(root), r_(file)
  {
  }

  World read()
  {
    if (!root_.IsMap())
      r_.fail("", "expected a mapping at the top level");
    r_.onlyKeys(root_, {"width", "height", "topology", "home", "target", "sources", "landmarks", "obstacles"}, "");
    World w = grid();
    readHome(w);
    const std::vector<ObstacleBlock> blocks = obstacles(w);
    // The real home before the blocks: the world's default home is not the file's.
    w.setHome(home_);
    w.setObstacleBlocks(blocks);
    landmarks(w);
    // A colony's world holds food sources; a trial's, its target (one or the other, or both).
    if (!root_["sources"] || root_["target"])
      w.setTarget(target(w));
    sources(w);
    return w;
  }

private:
  World grid()
  {
    width_ = r_.asInt(r_.require(root_, "width", "width"), "width");
    if (width_ < 1 || width_ > kMaxWorldSide)
      r_.fail("width", "must be in 1.." + std::to_string(kMaxWorldSide) + ", got " + std::to_string(width_));
    height_ = r_.asInt(r_.require(root_, "height", "height"), "height");
    if (height_ < 1 || height_ > kMaxWorldSide)
      r_.fail("height", "must be in 1.." + std::to_string(kMaxWorldSide) + ", got " + std::to_string(height_));
    if (width_ * height_ > kMaxWorldCells)
      r_.fail("", std::to_string(width_) + " x " + std::to_string(height_) + " = " + std::to_string(width_ * height_) +
                      " cells is more than the limit of " + std::to_string(kMaxWorldCells));
    const std::string topo_text = r_.asString(r_.require(root_, "topology", "topology"), "topology");
    const auto topology = parseTopology(topo_text);
    if (!topology)
      r_.fail("topology", "unknown value '" + topo_text + "' (expected bounded or torus)");
    grid_ = std::to_string(width_) + " x " + std::to_string(height_) + " grid";
    return World(static_cast<int>(width_), static_cast<int>(height_), *topology);
  }

  void onGrid(const World& w, Cell c, const std::string& path) const
  {
    if (!w.inside(c))
      r_.fail(path, cellText(c) + " is off the " + grid_);
  }

  void readHome(const World& w)
  {
    const YAML::Node node = r_.require(root_, "home", "home");
    r_.requireMap(node, "home");
    r_.onlyKeys(node, {"cell", "heading", "nest_colour"}, "home.");
    home_.cell = r_.asCell(r_.require(node, "cell", "home.cell"), "home.cell");
    onGrid(w, home_.cell, "home.cell");
    if (node["heading"])
    {
      // Degrees; beyond a turn either way is a typing error, and 2^63 would leave the grid.
      home_.heading_deg = r_.asDouble(node["heading"], "home.heading");
      if (home_.heading_deg < -360.0 || home_.heading_deg > 360.0)
        r_.fail("home.heading", "value " + node["heading"].Scalar() + " is outside -360..360");
    }
    if (node["nest_colour"])
      home_.nest_colour = r_.asColour(node["nest_colour"], "home.nest_colour");
  }

  std::vector<ObstacleBlock> obstacles(const World& w) const
  {
    std::vector<ObstacleBlock> blocks;
    const YAML::Node obs = root_["obstacles"];
    if (!obs)
      return blocks;
    if (!obs.IsSequence())
      r_.fail("obstacles", "expected a list of [x, y, w, h]");
    if (static_cast<int64_t>(obs.size()) > kMaxObstacleBlocks)
      r_.fail("obstacles",
              std::to_string(obs.size()) + " blocks is more than the limit of " + std::to_string(kMaxObstacleBlocks));
    int64_t block_cells = 0;
    for (size_t i = 0; i < obs.size(); ++i)
    {
      const std::string path = "obstacles[" + std::to_string(i) + "]";
      const ObstacleBlock b = blockSize(obs[i], path);
      // The limit is on what the blocks would cover, checked before any block is placed.
      block_cells += static_cast<int64_t>(b.w) * b.h;
      if (block_cells > kMaxBlockCells)
        r_.fail(path, "the blocks up to this one cover " + std::to_string(block_cells) +
                          " cells, more than the limit of " + std::to_string(kMaxBlockCells));
      if (!w.inside(Cell{b.x, b.y}))
        r_.fail(path, "corner " + cellText(Cell{b.x, b.y}) + " is off the " + grid_);
      for (Cell c : w.blockCells(b))
      {
        if (c == home_.cell)
          r_.fail("home.cell", cellText(c) + " is inside obstacle block " + path);
      }
      blocks.push_back(b);
    }
    return blocks;
  }

  ObstacleBlock blockSize(const YAML::Node& n, const std::string& path) const
  {
    const std::vector<int> v = r_.asInts(n, 4, path, "[x, y, w, h]", INT32_MIN, INT32_MAX);
    const ObstacleBlock b{v[0], v[1], v[2], v[3]};
    if (b.w < 1 || b.h < 1)
      r_.fail(path, "size must be at least 1 x 1, got " + std::to_string(b.w) + " x " + std::to_string(b.h));
    // A block wraps on a torus and is clipped when bounded: no side longer than the grid's.
    if (b.w > width_ || b.h > height_)
      r_.fail(path, "size " + std::to_string(b.w) + " x " + std::to_string(b.h) + " is larger than the " + grid_);
    return b;
  }

  void landmarks(World& w)
  {
    const YAML::Node lms = r_.require(root_, "landmarks", "landmarks");
    if (!lms.IsSequence())
      r_.fail("landmarks", "expected a list");
    if (static_cast<int64_t>(lms.size()) > kMaxLandmarks)
      r_.fail("landmarks",
              std::to_string(lms.size()) + " landmarks is more than the limit of " + std::to_string(kMaxLandmarks));
    const Occupancy occupied(w);
    for (size_t i = 0; i < lms.size(); ++i)
    {
      const std::string path = "landmarks[" + std::to_string(i) + "]";
      const Landmark lm = landmark(w, lms[i], path);
      const std::string there = occupied.what(lm.cell);
      if (!there.empty())
        r_.fail(path + ".cell", cellText(lm.cell) + " " + there);
      if (lm.cell == home_.cell)
        r_.fail(path + ".cell", cellText(lm.cell) + " is home");
      colours_[lm.colour] = i;
      w.addLandmark(lm);
    }
  }

  /// One landmark's own fields, its colour unique; where it stands is checked by the caller.
  Landmark landmark(const World& w, const YAML::Node& n, const std::string& path) const
  {
    r_.requireMap(n, path);
    r_.onlyKeys(n, {"colour", "cell", "display"}, path + ".");
    Landmark lm;
    lm.colour = r_.asColour(r_.require(n, "colour", path + ".colour"), path + ".colour");
    lm.cell = r_.asCell(r_.require(n, "cell", path + ".cell"), path + ".cell");
    onGrid(w, lm.cell, path + ".cell");
    const auto dup = colours_.find(lm.colour);
    if (dup != colours_.end())
      r_.fail(path + ".colour",
              "duplicate colour '" + lm.colour + "' (also landmarks[" + std::to_string(dup->second) + "])");
    if (lm.colour == home_.nest_colour)
      r_.fail(path + ".colour", "colour '" + lm.colour + "' is the nest's colour (home.nest_colour)");
    lm.display = Rgb{128, 128, 128};
    if (const YAML::Node d = n["display"])
    {
      const std::vector<int> rgb = r_.asInts(d, 3, path + ".display", "[r, g, b]", 0, 255);
      lm.display = Rgb{static_cast<uint8_t>(rgb[0]), static_cast<uint8_t>(rgb[1]), static_cast<uint8_t>(rgb[2])};
    }
    return lm;
  }

  Target target(const World& w) const
  {
    const YAML::Node t = r_.require(root_, "target", "target");
    r_.requireMap(t, "target");
    r_.onlyKeys(t, {"colour", "cell"}, "target.");
    Target target;
    target.colour = r_.asColour(r_.require(t, "colour", "target.colour"), "target.colour");
    target.cell = r_.asCell(r_.require(t, "cell", "target.cell"), "target.cell");
    onGrid(w, target.cell, "target.cell");
    const auto same = colours_.find(target.colour);
    if (same != colours_.end())
      r_.fail("target.colour",
              "colour '" + target.colour + "' is also the colour of landmarks[" + std::to_string(same->second) + "]");
    if (target.colour == home_.nest_colour)
      r_.fail("target.colour", "colour '" + target.colour + "' is the nest's colour (home.nest_colour)");
    const std::string there = Occupancy(w).what(target.cell);
    if (!there.empty())
      r_.fail("target.cell", cellText(target.cell) + " " + there);
    if (target.cell == home_.cell)
      r_.fail("target.cell", cellText(target.cell) + " is home");
    return target;
  }

  void sources(World& w)
  {
    const YAML::Node list = root_["sources"];
    if (!list)
      return;
    if (!list.IsSequence() || list.size() == 0)
      r_.fail("sources", "expected a list of {colour, cell, amount}, at least one");
    if (list.size() > static_cast<size_t>(kMaxFoodSources))
      r_.fail("sources", std::to_string(list.size()) + " food sources is more than the limit of " +
                             std::to_string(kMaxFoodSources));
    for (size_t i = 0; i < list.size(); ++i)
    {
      const std::string path = "sources[" + std::to_string(i) + "]";
      r_.requireMap(list[i], path);
      r_.onlyKeys(list[i], {"colour", "cell", "amount"}, path + ".");
      FoodSource f;
      f.colour = r_.asColour(r_.require(list[i], "colour", path + ".colour"), path + ".colour");
      f.cell = r_.asCell(r_.require(list[i], "cell", path + ".cell"), path + ".cell");
      onGrid(w, f.cell, path + ".cell");
      const auto same = colours_.find(f.colour);
      if (same != colours_.end())
        r_.fail(path + ".colour",
                "colour '" + f.colour + "' is also the colour of landmarks[" + std::to_string(same->second) + "]");
      if (f.colour == home_.nest_colour)
        r_.fail(path + ".colour", "colour '" + f.colour + "' is the nest's colour (home.nest_colour)");
      if (i > 0 && f.colour != w.sources().front().colour)
        r_.fail(path + ".colour", "colour '" + f.colour + "' differs from sources[0]'s ('" +
                                      w.sources().front().colour + "'): a colony's food is of one colour");
      if (w.target() && f.colour == w.target()->colour)
        r_.fail(path + ".colour", "colour '" + f.colour + "' is the target's (target.colour)");
      const int64_t amount = r_.asInt(r_.require(list[i], "amount", path + ".amount"), path + ".amount");
      if (amount < 1 || amount > kMaxFoodAmount)
        r_.fail(path + ".amount",
                "must be in 1.." + std::to_string(kMaxFoodAmount) + ", got " + std::to_string(amount));
      f.amount = static_cast<int>(amount);
      const std::string there = Occupancy(w).what(f.cell);
      if (!there.empty())
        r_.fail(path + ".cell", cellText(f.cell) + " " + there);
      if (f.cell == home_.cell)
        r_.fail(path + ".cell", cellText(f.cell) + " is home");
      if (w.blocksMovement(f.cell))
        r_.fail(path + ".cell", cellText(f.cell) + " holds the target or another food source");
      w.addSource(f);
    }
  }

  const YAML::Node root_;
  const Reader r_;
  int64_t width_ = 0;
  int64_t height_ = 0;
  std::string grid_;
  Home home_;
  std::map<std::string, size_t> colours_;
};

World build(const YAML::Node& root, const std::string& file)
{
  return WorldReader(root, file).read();
}

std::string fmtNumber(double v)
{
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.15g", v);
  return buf;
}
}  // namespace

WorldFileError::WorldFileError(const std::string& file, const std::string& field, const std::string& problem)
  : FieldError(compose(file, field, problem), field, problem), file_(file)
{
}

World parseWorld(const std::string& yaml_text, const std::string& source)
{
  YamlLimits limits;
  limits.max_bytes = kMaxWorldFileBytes;
  limits.max_nodes = kMaxWorldNodes;
  limits.lists = {{"obstacles", kMaxObstacleBlocks, "obstacle blocks"}, {"landmarks", kMaxLandmarks, "landmarks"}};
  YAML::Node root;
  try
  {
    root = loadYaml(yaml_text, limits);
  }
  catch (const YamlInputError& e)
  {
    throw WorldFileError(source, e.field(), e.problem());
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
  try
  {
    return parseWorld(readYamlFile(path, kMaxWorldFileBytes), path);
  }
  catch (const YamlInputError& e)
  {
    throw WorldFileError(path, e.field(), e.problem());
  }
}

World loadTrialWorld(const std::string& path)
{
  World w = loadWorld(path);
  if (!w.target())
    throw WorldFileError(path, "target", "missing: a trial's world needs one (a world of food sources is a colony's)");
  return w;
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
  // An emptied source is gone: it is not written.
  bool any_source = false;
  for (const FoodSource& f : w.sources())
  {
    if (f.amount < 1)
      continue;
    if (!any_source)
      os << "sources:\n";
    any_source = true;
    os << "  - {colour: " << f.colour << ", cell: [" << f.cell.x << ", " << f.cell.y << "], amount: " << f.amount
       << "}\n";
  }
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

}  // namespace lab
}  // namespace lm_nav
