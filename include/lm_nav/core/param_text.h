// Parameters given as text (command lines, presets): parsing with errors that name the parameter.
#ifndef LM_NAV_CORE_PARAM_TEXT_H
#define LM_NAV_CORE_PARAM_TEXT_H

#include <cstdint>
#include <functional>
#include <optional>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace lm_nav
{
namespace core
{
/// Decimal integers, checked: an optional '-' and digits only (no spaces, no '+', no base prefix);
/// nullopt for anything else and for a value outside the type's range, never a wrapped or
/// saturated one.
std::optional<int64_t> parseInt64(const std::string& text);
std::optional<uint64_t> parseUint64(const std::string& text);
/// A finite decimal number: an optional '-', digits with at most one '.', an optional exponent
/// (e, an optional sign, digits); no spaces, no '+', no hexadecimal, no inf or nan. The one number
/// grammar of every reader (parameters, world files, presets, command lines).
std::optional<double> parseNumber(const std::string& text);
/// As parseInt64, nullopt also outside [lo, hi].
std::optional<int64_t> parseIntIn(const std::string& text, int64_t lo, int64_t hi);

/// Every message about a parameter names it one way: "parameter '<key>'" (a ROS node's private
/// parameter as '~name'). paramError gives "parameter 'key': rule"; with a number,
/// "parameter 'key' = 1.5: rule" (the value as a stream writes it); paramTextError quotes a text
/// value, "parameter 'key' = 'text': rule".
std::string paramName(const std::string& key);
std::string paramError(const std::string& key, const std::string& rule);
std::string paramTextError(const std::string& key, const std::string& text, const std::string& rule);
template <typename T, typename = std::enable_if_t<std::is_arithmetic<T>::value && !std::is_same<T, bool>::value>>
std::string paramError(const std::string& key, T value, const std::string& rule)
{
  std::ostringstream os;
  os << paramName(key) << " = " << value << ": " << rule;
  return os.str();
}

/// Each throws std::invalid_argument "parameter '<key>' = '<value>': expected ...".
int parseIntParam(const std::string& key, const std::string& value);
double parseDoubleParam(const std::string& key, const std::string& value);
/// yes/no, true/false, 1/0.
bool parseYesNoParam(const std::string& key, const std::string& value);

/// The items of a `separator`-separated list, empty ones included ("" gives one empty item): the one
/// splitting of the lists parameters and command lines take.
std::vector<std::string> splitList(const std::string& text, char separator = ',');

/// Splits "key=value,key=value" and calls set(key, value) for each item; throws
/// std::invalid_argument naming an item that is not key=value, or a key given twice.
void forEachKeyValue(const std::string& spec, const std::function<void(const std::string&, const std::string&)>& set);

}  // namespace core
}  // namespace lm_nav

#endif  // LM_NAV_CORE_PARAM_TEXT_H
