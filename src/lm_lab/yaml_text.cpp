#include "lm_nav/lab/yaml_text.h"

#include <sys/stat.h>
#include <yaml-cpp/eventhandler.h>

#include <cerrno>
#include <cstdio>
#include <sstream>

namespace lm_nav
{
namespace lab
{
namespace
{
/// Counts what the text holds as the parser goes, and stops it (by throwing) at the first limit
/// passed, before a node is built.
class Counter : public YAML::EventHandler
{
public:
  explicit Counter(const YamlLimits& limits) : limits_(limits)
  {
  }

  void OnDocumentStart(const YAML::Mark&) override
  {
    if (++documents_ > 1)
      throw YamlInputError("", "has more than one YAML document");
    stack_.clear();
  }
  void OnDocumentEnd() override
  {
  }
  void OnNull(const YAML::Mark&, YAML::anchor_t) override
  {
    node("");
  }
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override
  {
    node("");
  }
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string& value) override
  {
    node(value);
  }
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override
  {
    open(false);
  }
  void OnSequenceEnd() override
  {
    close();
  }
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override
  {
    open(true);
  }
  void OnMapEnd() override
  {
    close();
  }

private:
  struct Level
  {
    bool map;
    bool next_is_key = true;
    int64_t items = 0;
    const YamlLimits::List* counted = nullptr;  ///< the limit on this list's items
  };

  /// A node starts: one more of the total, and an item of the list it is in.
  const YamlLimits::List* count(const std::string& scalar)
  {
    if (++nodes_ > limits_.max_nodes)
      throw YamlInputError("", "holds more than " + std::to_string(limits_.max_nodes) + " YAML nodes (the limit)");
    if (stack_.empty())
      return nullptr;
    Level& up = stack_.back();
    if (up.counted && ++up.items > up.counted->max_items)
      throw YamlInputError(up.counted->key, "more than " + std::to_string(up.counted->max_items) + " " +
                                                up.counted->noun + " (the limit)");
    const YamlLimits::List* value_of = nullptr;
    if (up.map)
    {
      // At the top level a key names the list its value may be.
      if (up.next_is_key && stack_.size() == 1)
        key_ = scalar;
      else if (!up.next_is_key && stack_.size() == 1)
        value_of = listFor(key_);
      up.next_is_key = !up.next_is_key;
    }
    return value_of;
  }
  const YamlLimits::List* listFor(const std::string& key) const
  {
    for (const YamlLimits::List& l : limits_.lists)
    {
      if (l.key == key)
        return &l;
    }
    return nullptr;
  }
  void node(const std::string& scalar)
  {
    count(scalar);
  }
  void open(bool map)
  {
    const YamlLimits::List* list = count("");
    Level level{map};
    level.counted = map ? nullptr : list;
    stack_.push_back(level);
  }
  void close()
  {
    if (!stack_.empty())
      stack_.pop_back();
  }

  const YamlLimits& limits_;
  std::vector<Level> stack_;
  std::string key_;
  int64_t nodes_ = 0;
  int documents_ = 0;
};

/// The one message of an input over its byte limit, whether it is a file or a text.
[[noreturn]] void tooLarge(int64_t bytes, int64_t max_bytes)
{
  throw YamlInputError("", "has " + std::to_string(bytes) + " bytes (the limit is " + std::to_string(max_bytes) + ")");
}

[[noreturn]] void syntaxError(const YAML::ParserException& e)
{
  throw YamlInputError("", "YAML syntax error at line " + std::to_string(e.mark.line + 1) + ", column " +
                               std::to_string(e.mark.column + 1) + ": " + e.msg);
}
}  // namespace

std::string readYamlFile(const std::string& path, int64_t max_bytes)
{
  struct stat st
  {
  };
  if (::stat(path.c_str(), &st) != 0)
    throw YamlInputError("", "cannot open the file");
  if (!S_ISREG(st.st_mode))
    throw YamlInputError("", "is not a regular file");
  if (st.st_size > max_bytes)
    tooLarge(st.st_size, max_bytes);
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f)
    throw YamlInputError("", "cannot open the file");
  std::string text(static_cast<size_t>(st.st_size), '\0');
  const size_t got = std::fread(text.data(), 1, text.size(), f);
  // Read up to the size stat gave: a file that grew since is refused, not read past its limit.
  const bool more = got == text.size() && std::fgetc(f) != EOF;
  const bool failed = std::ferror(f) != 0;
  std::fclose(f);
  if (failed)
    throw YamlInputError("", "cannot read the file");
  text.resize(got);
  if (more)
    throw YamlInputError("", "grew while it was read (more than " + std::to_string(got) + " bytes)");
  return text;
}

YAML::Node loadYaml(const std::string& text, const YamlLimits& limits)
{
  if (static_cast<int64_t>(text.size()) > limits.max_bytes)
    tooLarge(static_cast<int64_t>(text.size()), limits.max_bytes);
  try
  {
    std::istringstream in(text);
    YAML::Parser parser(in);
    Counter counter(limits);
    // Not YAML::LoadAll: yaml-cpp 0.7's never ends on some malformed text (a leading ','), whose
    // parser yields document after document; the counter stops at the second.
    while (parser.HandleNextDocument(counter))
    {
    }
    return YAML::Load(text);
  }
  catch (const YAML::ParserException& e)
  {
    syntaxError(e);
  }
}

}  // namespace lab
}  // namespace lm_nav
