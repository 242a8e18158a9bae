#include "lm_nav/core/param_table.h"

#include <cstdio>
#include <limits>

namespace lm_nav
{
namespace core
{
namespace
{
const char* typeName(ParamType t)
{
  switch (t)
  {
    case ParamType::Int:
      return "an integer";
    case ParamType::Double:
      return "a number";
    case ParamType::YesNo:
      return "a boolean";
    case ParamType::Choice:
    case ParamType::Text:
      return "a string";
  }
  return "?";
}

const char* valueTypeName(const ParamValue& v)
{
  static const char* const names[] = {"a boolean", "an integer", "a number", "a string"};
  return names[v.index()];
}

[[noreturn]] void wrongType(const std::string& key, ParamType want, const ParamValue& got)
{
  throw std::invalid_argument(
      paramError(key, std::string("expected ") + typeName(want) + ", got " + valueTypeName(got)));
}
}  // namespace

int paramInt(const std::string& key, const ParamValue& v)
{
  const auto* i = std::get_if<int64_t>(&v);
  if (!i)
    wrongType(key, ParamType::Int, v);
  if (*i < std::numeric_limits<int>::min() || *i > std::numeric_limits<int>::max())
    throw std::invalid_argument(paramError(key, *i, "out of range"));
  return static_cast<int>(*i);
}

double paramDouble(const std::string& key, const ParamValue& v)
{
  if (const auto* i = std::get_if<int64_t>(&v))
    return static_cast<double>(*i);
  const auto* d = std::get_if<double>(&v);
  if (!d)
    wrongType(key, ParamType::Double, v);
  return *d;
}

bool paramYesNo(const std::string& key, const ParamValue& v)
{
  const auto* b = std::get_if<bool>(&v);
  if (!b)
    wrongType(key, ParamType::YesNo, v);
  return *b;
}

const std::string& paramText(const std::string& key, const ParamValue& v)
{
  const auto* s = std::get_if<std::string>(&v);
  if (!s)
    wrongType(key, ParamType::Text, v);
  return *s;
}

const std::string& paramChoice(const std::string& key, const ParamValue& v, const std::vector<std::string>& choices)
{
  const std::string& s = paramText(key, v);
  for (const std::string& c : choices)
  {
    if (s == c)
      return c;
  }
  std::string list;
  for (size_t i = 0; i < choices.size(); ++i)
    list += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + choices[i];
  throw std::invalid_argument(paramTextError(key, s, "expected " + list));
}

ParamValue parseParamText(const std::string& key, ParamType type, const std::string& text)
{
  switch (type)
  {
    case ParamType::Int:
      return static_cast<int64_t>(parseIntParam(key, text));
    case ParamType::Double:
      return parseDoubleParam(key, text);
    case ParamType::YesNo:
      return parseYesNoParam(key, text);
    case ParamType::Choice:
    case ParamType::Text:
      return text;
  }
  return text;
}

std::string paramNumberText(double v)
{
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.10g", v);
  return buf;
}

}  // namespace core
}  // namespace lm_nav
