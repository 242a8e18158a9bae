#include "lm_nav/lab/palette_io.h"

#include <sys/stat.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>
#include <vector>

#include "lm_nav/core/param_text.h"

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

/// Counts documents without building them.
class DocumentCounter : public YAML::EventHandler
{
public:
  void OnDocumentStart(const YAML::Mark&) override
  {
  }
  void OnDocumentEnd() override
  {
  }
  void OnNull(const YAML::Mark&, YAML::anchor_t) override
  {
  }
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override
  {
  }
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override
  {
  }
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override
  {
  }
  void OnSequenceEnd() override
  {
  }
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override
  {
  }
  void OnMapEnd() override
  {
  }
};

/// How many documents the text holds, counted up to 2. Not YAML::LoadAll: yaml-cpp 0.7's never
/// ends on some malformed text (a leading ','), whose parser yields document after document.
size_t documents(const std::string& text)
{
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentCounter counter;
  size_t n = 0;
  while (n < 2 && parser.HandleNextDocument(counter))
    ++n;
  return n;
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
  if (yaml_text.size() > static_cast<size_t>(kMaxPaletteFileBytes))
    throw PaletteFileError(source, "",
                           "has " + std::to_string(yaml_text.size()) + " bytes (the limit is " +
                               std::to_string(kMaxPaletteFileBytes) + ")");
  YAML::Node root;
  size_t docs = 0;
  try
  {
    docs = documents(yaml_text);
    root = YAML::Load(yaml_text);
  }
  catch (const YAML::ParserException& e)
  {
    throw PaletteFileError(source, "",
                           "YAML syntax error at line " + std::to_string(e.mark.line + 1) + ", column " +
                               std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
  if (docs > 1)
    throw PaletteFileError(source, "", "has more than one YAML document");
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
  struct stat st
  {
  };
  if (::stat(path.c_str(), &st) != 0)
    throw PaletteFileError(path, "", "cannot open the file");
  if (!S_ISREG(st.st_mode))
    throw PaletteFileError(path, "", "is not a regular file");
  if (st.st_size > kMaxPaletteFileBytes)
    throw PaletteFileError(
        path, "",
        "has " + std::to_string(st.st_size) + " bytes (the limit is " + std::to_string(kMaxPaletteFileBytes) + ")");
  std::ifstream in(path);
  if (!in)
    throw PaletteFileError(path, "", "cannot open the file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parsePalette(ss.str(), path);
}

}  // namespace core
}  // namespace lm_nav
