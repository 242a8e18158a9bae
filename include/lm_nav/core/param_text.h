// Parameters given as text (command lines, presets): parsing with errors that name the parameter.
#ifndef LM_NAV_CORE_PARAM_TEXT_H
#define LM_NAV_CORE_PARAM_TEXT_H

#include <functional>
#include <string>

namespace lm_nav
{
namespace core
{
/// Each throws std::invalid_argument "parameter '<key>' = '<value>': expected ...".
int parseIntParam(const std::string& key, const std::string& value);
double parseDoubleParam(const std::string& key, const std::string& value);
/// yes/no, true/false, 1/0.
bool parseYesNoParam(const std::string& key, const std::string& value);

/// Splits "key=value,key=value" and calls set(key, value) for each item; throws
/// std::invalid_argument naming an item that is not key=value.
void forEachKeyValue(const std::string& spec, const std::function<void(const std::string&, const std::string&)>& set);

}  // namespace core
}  // namespace lm_nav

#endif  // LM_NAV_CORE_PARAM_TEXT_H
