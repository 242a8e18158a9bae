// Parameters given as text (command lines, presets): parsing with errors that name the parameter.
#ifndef LM_NAV_CORE_PARAM_TEXT_H
#define LM_NAV_CORE_PARAM_TEXT_H

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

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

/// Each throws std::invalid_argument "parameter '<key>' = '<value>': expected ...".
int parseIntParam(const std::string& key, const std::string& value);
double parseDoubleParam(const std::string& key, const std::string& value);
/// yes/no, true/false, 1/0.
bool parseYesNoParam(const std::string& key, const std::string& value);

/// Splits "key=value,key=value" and calls set(key, value) for each item; throws
/// std::invalid_argument naming an item that is not key=value, or a key given twice.
void forEachKeyValue(const std::string& spec, const std::function<void(const std::string&, const std::string&)>& set);

}  // namespace core
}  // namespace lm_nav

#endif  // LM_NAV_CORE_PARAM_TEXT_H
