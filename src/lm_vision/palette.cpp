#include <algorithm>
#include <memory>
#include <stdexcept>
#include <string>

#include "lm_nav/core/route_codec.h"
#include "lm_nav/vision/camera.h"

namespace lm_nav
{
namespace vision
{
namespace
{
constexpr core::Rgb kSkyRgb{170, 200, 235};
constexpr core::Rgb kFloorRgb{96, 84, 72};
constexpr core::Rgb kObstacleRgb{128, 128, 128};
/// Table colours are at least this far (Euclidean, RGB) from the sky, floor and obstacle colours.
constexpr int kBackgroundClearance = 60;

int distance2(core::Rgb a, core::Rgb b)
{
  const int dr = a.r - b.r, dg = a.g - b.g, db = a.b - b.b;
  return dr * dr + dg * dg + db * db;
}

/// The fixed table: the 6 x 6 x 6 levels of 0, 51, .., 255, less the greys and those near the
/// background, ordered so that each next colour is the farthest from those before it (a world with
/// few landmarks gets the most distinct colours).
std::vector<core::Rgb> buildTable()
{
  std::vector<core::Rgb> candidates;
  for (int r = 0; r < 6; ++r)
    for (int g = 0; g < 6; ++g)
      for (int b = 0; b < 6; ++b)
      {
        const core::Rgb c{static_cast<uint8_t>(51 * r), static_cast<uint8_t>(51 * g), static_cast<uint8_t>(51 * b)};
        if (r == g && g == b)
          continue;
        const int clear = kBackgroundClearance * kBackgroundClearance;
        if (distance2(c, kSkyRgb) < clear || distance2(c, kFloorRgb) < clear || distance2(c, kObstacleRgb) < clear)
          continue;
        candidates.push_back(c);
      }
  std::vector<core::Rgb> table{core::Rgb{255, 0, 0}};
  candidates.erase(std::remove_if(candidates.begin(), candidates.end(),
                                  [](core::Rgb c) { return c.r == 255 && c.g == 0 && c.b == 0; }),
                   candidates.end());
  std::vector<int> nearest(candidates.size());
  for (size_t i = 0; i < candidates.size(); ++i)
    nearest[i] = distance2(candidates[i], table[0]);
  while (!candidates.empty())
  {
    const size_t far = static_cast<size_t>(std::max_element(nearest.begin(), nearest.end()) - nearest.begin());
    table.push_back(candidates[far]);
    candidates.erase(candidates.begin() + static_cast<long>(far));
    nearest.erase(nearest.begin() + static_cast<long>(far));
    for (size_t i = 0; i < candidates.size(); ++i)
      nearest[i] = std::min(nearest[i], distance2(candidates[i], table.back()));
  }
  return table;
}

const std::vector<core::Rgb>& table()
{
  static const std::vector<core::Rgb> t = buildTable();
  return t;
}

/// Every quantised colour (5 bits a channel, the bin's centre) to its class: entry k + 1 of
/// `colours`, or a background class, whichever is nearest within kMaxDistance.
std::vector<uint8_t> buildLookup(const std::vector<core::Rgb>& colours)
{
  std::vector<uint8_t> lut(32 * 32 * 32, kUnknown);
  for (int r = 0; r < 32; ++r)
    for (int g = 0; g < 32; ++g)
      for (int b = 0; b < 32; ++b)
      {
        const core::Rgb c{static_cast<uint8_t>(8 * r + 4), static_cast<uint8_t>(8 * g + 4),
                          static_cast<uint8_t>(8 * b + 4)};
        int best = Palette::kMaxDistance * Palette::kMaxDistance;
        uint8_t cls = kUnknown;
        for (size_t k = 0; k < colours.size(); ++k)
        {
          const int d = distance2(c, colours[k]);
          if (d < best)
            best = d, cls = static_cast<uint8_t>(k + 1);
        }
        for (const auto& [bg, bg_class] :
             {std::pair<core::Rgb, uint8_t>{kSkyRgb, kSky}, {kFloorRgb, kFloor}, {kObstacleRgb, kObstacle}})
        {
          const int d = distance2(c, bg);
          if (d < best)
            best = d, cls = bg_class;
        }
        lut[static_cast<size_t>(r << 10 | g << 5 | b)] = cls;
      }
  return lut;
}

/// The whole fixed table's lookup, shared by every world's palette.
const std::shared_ptr<const std::vector<uint8_t>>& tableLookup()
{
  static const auto lut = std::make_shared<const std::vector<uint8_t>>(buildLookup(table()));
  return lut;
}

std::string rgbText(core::Rgb c)
{
  return "[" + std::to_string(c.r) + ", " + std::to_string(c.g) + ", " + std::to_string(c.b) + "]";
}
}  // namespace

int Palette::capacity()
{
  return static_cast<int>(table().size());
}

std::string Palette::countProblem(size_t colours)
{
  if (colours <= static_cast<size_t>(capacity()))
    return "";
  return "a palette holds at most " + std::to_string(capacity()) + " colours; this has " + std::to_string(colours);
}

Palette Palette::forWorld(const core::World& world)
{
  Palette p;
  for (const core::Landmark& lm : world.landmarks())
    p.names_.push_back(lm.colour);
  std::sort(p.names_.begin(), p.names_.end());
  p.landmarks_ = static_cast<int>(p.names_.size());
  if (world.target())
    p.names_.push_back(world.target()->colour);
  p.names_.push_back(world.home().nest_colour);
  if (p.size() > capacity())
    throw std::invalid_argument("the camera's palette holds " + std::to_string(capacity()) +
                                " colours; the world has " + std::to_string(p.size()) +
                                " (landmarks, the target and the nest)");
  p.rgbs_.assign(table().begin(), table().begin() + p.size());
  p.lut_ = tableLookup();
  return p;
}

Palette Palette::fromColours(const std::vector<PaletteColour>& landmarks, const std::vector<PaletteColour>& objects)
{
  const std::string too_many = countProblem(landmarks.size() + objects.size());
  if (!too_many.empty())
    throw PaletteError("landmarks", too_many);
  Palette p;
  std::vector<std::string> fields;
  auto add = [&](const std::vector<PaletteColour>& list, const std::string& key)
  {
    for (size_t i = 0; i < list.size(); ++i)
    {
      const std::string field = key + "[" + std::to_string(i) + "]";
      const PaletteColour& c = list[i];
      const std::string bad = core::colourProblem(c.name, false);
      if (!bad.empty())
        throw PaletteError(field + ".name", "colour '" + c.name.substr(0, 64) + "' " + bad);
      const int same = p.entryOf(c.name);
      if (same > 0)
        throw PaletteError(field + ".name", "colour '" + c.name + "' is given twice (also " +
                                                fields[static_cast<size_t>(same - 1)] + ")");
      for (const auto& [bg, what] : {std::pair<core::Rgb, const char*>{kSkyRgb, "the sky"},
                                     {kFloorRgb, "the floor"},
                                     {kObstacleRgb, "the obstacle"}})
      {
        if (distance2(c.rgb, bg) < kMinSeparation * kMinSeparation)
          throw PaletteError(field + ".rgb", rgbText(c.rgb) + " is too near " + what + " colour " + rgbText(bg) +
                                                 " (colours must be at least " + std::to_string(kMinSeparation) +
                                                 " apart)");
      }
      for (size_t k = 0; k < p.rgbs_.size(); ++k)
      {
        if (distance2(c.rgb, p.rgbs_[k]) < kMinSeparation * kMinSeparation)
          throw PaletteError(field + ".rgb", rgbText(c.rgb) + " is too near " + fields[k] + " '" + p.names_[k] + "' " +
                                                 rgbText(p.rgbs_[k]) + " (colours must be at least " +
                                                 std::to_string(kMinSeparation) + " apart)");
      }
      p.names_.push_back(c.name);
      p.rgbs_.push_back(c.rgb);
      fields.push_back(field);
    }
  };
  add(landmarks, "landmarks");
  p.landmarks_ = static_cast<int>(landmarks.size());
  add(objects, "objects");
  p.lut_ = std::make_shared<const std::vector<uint8_t>>(buildLookup(p.rgbs_));
  return p;
}

std::string paletteToYaml(const Palette& palette)
{
  std::string out = "# lm_nav palette: the colours a camera tells apart, RGB 0..255\n";
  for (int pass = 0; pass < 2; ++pass)
  {
    const bool landmarks = pass == 0;
    const int first = landmarks ? 1 : palette.landmarks() + 1;
    const int last = landmarks ? palette.landmarks() : palette.size();
    out += landmarks ? "landmarks:" : "objects:";
    out += first > last ? " []\n" : "\n";
    for (int e = first; e <= last; ++e)
      out += "  - {name: " + palette.name(e) + ", rgb: " + rgbText(palette.rgb(e)) + "}\n";
  }
  return out;
}

int Palette::entryOf(const std::string& name) const
{
  for (size_t k = 0; k < names_.size(); ++k)
  {
    if (names_[k] == name)
      return static_cast<int>(k) + 1;
  }
  return 0;
}

core::Rgb Palette::tableColour(int k)
{
  return table().at(static_cast<size_t>(k - 1));
}

core::Rgb Palette::sky()
{
  return kSkyRgb;
}

core::Rgb Palette::floor()
{
  return kFloorRgb;
}

core::Rgb Palette::obstacle()
{
  return kObstacleRgb;
}

}  // namespace vision
}  // namespace lm_nav
