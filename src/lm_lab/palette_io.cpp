#include "lm_nav/lab/palette_io.h"

#include <sys/stat.h>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>
#include <vector>

#include "lm_nav/core/param_text.h"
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

class PaletteReader
{
public:
  explicit PaletteReader(std::string file) : file_(std::move(file))
  {
  }

  vision::Palette read(const YAML::Node& root) const
  {
    if (!root.IsMap())
      fail("", "expected a mapping with 'landmarks' and 'objects'");
    onlyKeys(root, "landmarks", "objects", "");
    const YAML::Node landmarks = root["landmarks"];
    const YAML::Node objects = root["objects"];
    // Counted before any entry is read: the limit holds before anything is allocated.
    for (const auto& [n, key] : {std::pair<YAML::Node, const char*>{landmarks, "landmarks"}, {objects, "objects"}})
    {
      if (!n.IsSequence())
        fail(key, "expected a list of {name, rgb}");
    }
    const std::string too_many = vision::Palette::countProblem(landmarks.size() + objects.size());
    if (!too_many.empty())
      fail("", too_many);
    try
    {
      return vision::Palette::fromColours(entries(landmarks, "landmarks"), entries(objects, "objects"));
    }
    catch (const vision::PaletteError& e)
    {
      fail(e.field(), e.problem());
    }
  }

private:
  /// Exactly the keys `a` and `b`, each once (yaml-cpp keeps a repeated key and reads the first).
  void onlyKeys(const YAML::Node& map, const std::string& a, const std::string& b, const std::string& prefix) const
  {
    bool seen_a = false, seen_b = false;
    for (const auto& kv : map)
    {
      const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : "";
      bool& seen = k == a ? seen_a : seen_b;
      if (k != a && k != b)
        fail("", "unknown field '" + prefix + k.substr(0, 64) + "'");
      if (seen)
        fail(prefix + k, "given twice");
      seen = true;
    }
    if (!seen_a || !seen_b)
      fail("", "missing field '" + prefix + (seen_a ? b : a) + "'");
  }

  [[noreturn]] void fail(const std::string& field, const std::string& problem) const
  {
    throw PaletteFileError(file_, field, problem);
  }

  std::vector<vision::PaletteColour> entries(const YAML::Node& list, const std::string& key) const
  {
    std::vector<vision::PaletteColour> out;
    for (size_t i = 0; i < list.size(); ++i)
    {
      const std::string path = key + "[" + std::to_string(i) + "]";
      const YAML::Node e = list[i];
      if (!e.IsMap())
        fail(path, "expected {name, rgb: [r, g, b]}");
      onlyKeys(e, "name", "rgb", path + ".");
      if (!e["name"].IsScalar())
        fail(path + ".name", "expected a string");
      out.push_back(vision::PaletteColour{e["name"].Scalar(), rgb(e["rgb"], path + ".rgb")});
    }
    return out;
  }

  Rgb rgb(const YAML::Node& n, const std::string& path) const
  {
    if (!n.IsSequence() || n.size() != 3)
      fail(path, "expected [r, g, b], each 0..255");
    uint8_t c[3];
    for (size_t k = 0; k < 3; ++k)
    {
      const std::string s = n[k].IsScalar() ? n[k].Scalar() : "";
      const auto v = parseIntIn(s, 0, 255);
      if (!v)
        fail(path, "expected [r, g, b], each 0..255; got '" + s.substr(0, 64) + "'");
      c[k] = static_cast<uint8_t>(*v);
    }
    return Rgb{c[0], c[1], c[2]};
  }

  std::string file_;
};
}  // namespace

PaletteFileError::PaletteFileError(const std::string& file, const std::string& field, const std::string& problem)
  : std::runtime_error(compose(file, field, problem))
{
}

vision::Palette parsePalette(const std::string& yaml_text, const std::string& source)
{
  YamlLimits limits;
  limits.max_bytes = kMaxPaletteFileBytes;
  // A palette of 1 MiB in flow style has fewer nodes than this; no limit on its lists' lengths
  // beyond the bytes.
  limits.max_nodes = kMaxPaletteFileBytes / 4;
  YAML::Node root;
  try
  {
    root = loadYaml(yaml_text, limits);
  }
  catch (const YamlInputError& e)
  {
    throw PaletteFileError(source, e.field(), e.problem());
  }
  if (!root || root.IsNull())
    throw PaletteFileError(source, "", "the file is empty");
  try
  {
    return PaletteReader(source).read(root);
  }
  catch (const YAML::Exception& e)
  {
    throw PaletteFileError(source, "", e.msg);
  }
}

vision::Palette loadPalette(const std::string& path)
{
  try
  {
    return parsePalette(readYamlFile(path, kMaxPaletteFileBytes), path);
  }
  catch (const YamlInputError& e)
  {
    throw PaletteFileError(path, e.field(), e.problem());
  }
}

}  // namespace lab
}  // namespace lm_nav
