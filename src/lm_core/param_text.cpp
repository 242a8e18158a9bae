#include "lm_nav/core/param_text.h"

#include <cmath>
#include <stdexcept>

namespace lm_nav
{
namespace core
{
int parseIntParam(const std::string& key, const std::string& v)
{
  size_t used = 0;
  int out = 0;
  try
  {
    out = std::stoi(v, &used);
  }
  catch (const std::exception&)
  {
    used = 0;
  }
  if (used == 0 || used != v.size())
    throw std::invalid_argument("parameter '" + key + "' = '" + v + "': expected an integer");
  return out;
}

double parseDoubleParam(const std::string& key, const std::string& v)
{
  size_t used = 0;
  double out = 0;
  try
  {
    out = std::stod(v, &used);
  }
  catch (const std::exception&)
  {
    used = 0;
  }
  if (used == 0 || used != v.size() || !std::isfinite(out))
    throw std::invalid_argument("parameter '" + key + "' = '" + v + "': expected a number");
  return out;
}

bool parseYesNoParam(const std::string& key, const std::string& v)
{
  if (v == "yes" || v == "true" || v == "1")
    return true;
  if (v == "no" || v == "false" || v == "0")
    return false;
  throw std::invalid_argument("parameter '" + key + "' = '" + v + "': expected yes or no");
}

void forEachKeyValue(const std::string& spec, const std::function<void(const std::string&, const std::string&)>& set)
{
  size_t start = 0;
  while (start <= spec.size())
  {
    size_t end = spec.find(',', start);
    if (end == std::string::npos)
      end = spec.size();
    const std::string item = spec.substr(start, end - start);
    if (!item.empty())
    {
      const size_t eq = item.find('=');
      if (eq == std::string::npos || eq == 0)
        throw std::invalid_argument("parameter item '" + item + "': expected key=value");
      set(item.substr(0, eq), item.substr(eq + 1));
    }
    start = end + 1;
  }
}

}  // namespace core
}  // namespace lm_nav
