// YAML input read under limits: the file's size before it is read, then one streaming pass that
// counts documents, nodes and the items of named lists before yaml-cpp builds a node (about 3 KB
// of memory a node), so that an oversized input is refused before the memory is taken.
#ifndef LM_NAV_LAB_YAML_TEXT_H
#define LM_NAV_LAB_YAML_TEXT_H

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "lm_nav/core/field_error.h"

namespace lm_nav
{
namespace lab
{
/// What a YAML input may hold.
struct YamlLimits
{
  int64_t max_bytes = 1 << 20;
  /// Scalars, lists and mappings, keys included.
  int64_t max_nodes = 100000;
  /// Items of a list under a top-level key: {key, most items, what an item is ("blocks")}.
  struct List
  {
    std::string key;
    int64_t max_items;
    std::string noun;
  };
  std::vector<List> lists;
};

/// An input refused by a limit or by the YAML syntax: field() is the top-level key at fault (empty
/// when none is), problem() says what is wrong. The readers wrap it in their own error type.
class YamlInputError : public core::FieldError<std::runtime_error>
{
public:
  YamlInputError(const std::string& field, const std::string& problem) : FieldError(problem, field, problem)
  {
  }
};

/// The whole of the regular file `path`; refused unread ("cannot open the file", "is not a regular
/// file", "has N bytes (the limit is M)") beyond `max_bytes`.
std::string readYamlFile(const std::string& path, int64_t max_bytes);

/// The one document of `text`, checked against `limits` before it is built ("has more than one
/// YAML document", "YAML syntax error at line L, column C: ...", "more than N nodes", field K:
/// "more than N blocks (the limit)"). An empty text or document gives a null node.
YAML::Node loadYaml(const std::string& text, const YamlLimits& limits);

}  // namespace lab
}  // namespace lm_nav

#endif  // LM_NAV_LAB_YAML_TEXT_H
