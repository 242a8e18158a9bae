#include "cli_args.h"

#include <cmath>
#include <cstdlib>

namespace lm_nav
{
namespace cli
{
Args::Args(int argc, char** argv, int first, const std::set<std::string>& options, const std::set<std::string>& flags)
{
  for (int i = first; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a.size() > 2 && a.compare(0, 2, "--") == 0)
    {
      std::string name = a.substr(2);
      std::optional<std::string> inline_value;
      const size_t eq = name.find('=');
      if (eq != std::string::npos)
      {
        inline_value = name.substr(eq + 1);
        name = name.substr(0, eq);
      }
      if (flags.count(name))
      {
        if (inline_value)
          throw UsageError("--" + name + " takes no value");
        flags_.insert(name);
      }
      else if (options.count(name))
      {
        if (inline_value)
          values_[name] = *inline_value;
        else if (i + 1 < argc)
          values_[name] = argv[++i];
        else
          throw UsageError("--" + name + " needs a value");
      }
      else
      {
        throw UsageError("unknown option '" + a + "'");
      }
    }
    else
    {
      positional_.push_back(a);
    }
  }
}

bool Args::flag(const std::string& name) const
{
  return flags_.count(name) > 0;
}

std::optional<std::string> Args::get(const std::string& name) const
{
  const auto it = values_.find(name);
  if (it == values_.end())
    return std::nullopt;
  return it->second;
}

std::string Args::get(const std::string& name, const std::string& fallback) const
{
  return get(name).value_or(fallback);
}

long Args::getInt(const std::string& name, long fallback) const
{
  const auto v = get(name);
  if (!v)
    return fallback;
  char* end = nullptr;
  const long out = std::strtol(v->c_str(), &end, 10);
  if (v->empty() || *end != '\0')
    throw UsageError("--" + name + " '" + *v + "': expected an integer");
  return out;
}

uint64_t Args::getSeed(const std::string& name, uint64_t fallback) const
{
  const auto v = get(name);
  if (!v)
    return fallback;
  char* end = nullptr;
  const unsigned long long out = std::strtoull(v->c_str(), &end, 10);
  if (v->empty() || *end != '\0' || (*v)[0] == '-')
    throw UsageError("--" + name + " '" + *v + "': expected a non-negative integer");
  return out;
}

double Args::getDouble(const std::string& name, double fallback) const
{
  const auto v = get(name);
  if (!v)
    return fallback;
  char* end = nullptr;
  const double out = std::strtod(v->c_str(), &end);
  if (v->empty() || *end != '\0' || !std::isfinite(out))
    throw UsageError("--" + name + " '" + *v + "': expected a number");
  return out;
}

}  // namespace cli
}  // namespace lm_nav
