#include "cli_args.h"

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>

#include "lm_nav/core/param_text.h"

namespace lm_nav
{
namespace cli
{
namespace
{
std::string number(double v)
{
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}
}  // namespace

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

long Args::getInt(const std::string& name, long fallback, long lo, long hi) const
{
  const auto v = get(name);
  if (!v)
    return fallback;
  const auto out = core::parseInt64(*v);
  if (!out)
    throw UsageError("--" + name + " '" + *v + "': expected an integer");
  if (*out < lo || *out > hi)
    throw UsageError("--" + name + " " + *v + ": must be in " + std::to_string(lo) + ".." + std::to_string(hi));
  return static_cast<long>(*out);
}

uint64_t Args::getSeed(const std::string& name, uint64_t fallback) const
{
  const auto v = get(name);
  if (!v)
    return fallback;
  const auto out = core::parseUint64(*v);
  if (!out)
    throw UsageError("--" + name + " '" + *v + "': expected a non-negative integer" +
                     (!v->empty() && v->find_first_not_of("0123456789") == std::string::npos ? " below 2^64" : ""));
  return *out;
}

double Args::getDouble(const std::string& name, double fallback, double lo, double hi) const
{
  const auto v = get(name);
  if (!v)
    return fallback;
  char* end = nullptr;
  const double out = std::strtod(v->c_str(), &end);
  if (v->empty() || *end != '\0' || !std::isfinite(out))
    throw UsageError("--" + name + " '" + *v + "': expected a number");
  if (!(out > lo && out <= hi))
    throw UsageError("--" + name + " " + *v + ": must be > " + number(lo) + " and <= " + number(hi));
  return out;
}

std::string format(const char* fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  va_list again;
  va_copy(again, ap);
  const int n = std::vsnprintf(nullptr, 0, fmt, ap);
  va_end(ap);
  std::string out(n > 0 ? static_cast<size_t>(n) : 0, '\0');
  if (n > 0)
    std::vsnprintf(out.data(), out.size() + 1, fmt, again);
  va_end(again);
  return out;
}

}  // namespace cli
}  // namespace lm_nav
