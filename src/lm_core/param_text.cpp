#include "lm_nav/core/param_text.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace lm_nav
{
namespace core
{
std::optional<uint64_t> parseUint64(const std::string& text)
{
  if (text.empty() || text.size() > 20)
    return std::nullopt;
  uint64_t v = 0;
  for (char c : text)
  {
    if (c < '0' || c > '9')
      return std::nullopt;
    const uint64_t d = static_cast<uint64_t>(c - '0');
    if (v > (UINT64_MAX - d) / 10)
      return std::nullopt;
    v = v * 10 + d;
  }
  return v;
}

std::optional<int64_t> parseInt64(const std::string& text)
{
  const bool negative = !text.empty() && text[0] == '-';
  const auto magnitude = parseUint64(negative ? text.substr(1) : text);
  if (!magnitude)
    return std::nullopt;
  const uint64_t limit = negative ? static_cast<uint64_t>(INT64_MAX) + 1 : static_cast<uint64_t>(INT64_MAX);
  if (*magnitude > limit)
    return std::nullopt;
  if (negative)
    return *magnitude == limit ? INT64_MIN : -static_cast<int64_t>(*magnitude);
  return static_cast<int64_t>(*magnitude);
}

std::optional<double> parseNumber(const std::string& text)
{
  size_t i = text.size() > 0 && text[0] == '-' ? 1 : 0;
  const auto digits = [&]
  {
    const size_t from = i;
    while (i < text.size() && text[i] >= '0' && text[i] <= '9')
      ++i;
    return i - from;
  };
  size_t mantissa = digits();
  if (i < text.size() && text[i] == '.')
  {
    ++i;
    mantissa += digits();
  }
  if (mantissa == 0)
    return std::nullopt;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E'))
  {
    ++i;
    if (i < text.size() && (text[i] == '-' || text[i] == '+'))
      ++i;
    if (digits() == 0)
      return std::nullopt;
  }
  if (i != text.size())
    return std::nullopt;
  const double v = std::strtod(text.c_str(), nullptr);
  if (!std::isfinite(v))
    return std::nullopt;
  return v;
}

std::optional<int64_t> parseIntIn(const std::string& text, int64_t lo, int64_t hi)
{
  const auto v = parseInt64(text);
  if (!v || *v < lo || *v > hi)
    return std::nullopt;
  return v;
}

std::string paramName(const std::string& key)
{
  return "parameter '" + key + "'";
}

std::string paramError(const std::string& key, const std::string& rule)
{
  return paramName(key) + ": " + rule;
}

std::string paramTextError(const std::string& key, const std::string& text, const std::string& rule)
{
  return paramName(key) + " = '" + text + "': " + rule;
}

int parseIntParam(const std::string& key, const std::string& v)
{
  const auto out = parseIntIn(v, INT32_MIN, INT32_MAX);
  if (!out)
    throw std::invalid_argument(
        paramTextError(key, v, parseInt64(v) ? "expected a 32-bit integer" : "expected an integer"));
  return static_cast<int>(*out);
}

double parseDoubleParam(const std::string& key, const std::string& v)
{
  const auto out = parseNumber(v);
  if (!out)
    throw std::invalid_argument(paramTextError(key, v, "expected a number"));
  return *out;
}

bool parseYesNoParam(const std::string& key, const std::string& v)
{
  if (v == "yes" || v == "true" || v == "1")
    return true;
  if (v == "no" || v == "false" || v == "0")
    return false;
  throw std::invalid_argument(paramTextError(key, v, "expected yes or no"));
}

std::vector<std::string> splitList(const std::string& text, char separator)
{
  std::vector<std::string> items;
  size_t start = 0;
  for (;;)
  {
    const size_t end = text.find(separator, start);
    items.push_back(text.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos)
      return items;
    start = end + 1;
  }
}

void forEachKeyValue(const std::string& spec, const std::function<void(const std::string&, const std::string&)>& set)
{
  // A key given twice is refused: which one would count is a guess either way.
  std::vector<std::string> seen;
  for (const std::string& item : splitList(spec))
  {
    if (item.empty())
      continue;
    const size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0)
      throw std::invalid_argument("parameter item '" + item + "': expected key=value");
    const std::string key = item.substr(0, eq);
    if (std::find(seen.begin(), seen.end(), key) != seen.end())
      throw std::invalid_argument(paramName(key) + " given twice");
    seen.push_back(key);
    set(key, item.substr(eq + 1));
  }
}

}  // namespace core
}  // namespace lm_nav
