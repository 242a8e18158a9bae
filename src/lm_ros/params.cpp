#include "lm_nav/ros/params.h"

#include <ros/console.h>
#include <ros/names.h>
#include <ros/param.h>
#include <sys/stat.h>

#include <optional>
#include <set>
#include <stdexcept>
#include <utility>
#include <variant>

#include "lm_nav/core/param_text.h"
#include "lm_nav/core/route_codec.h"

namespace lm_nav
{
std::string privateName(const std::string& key)
{
  return "~" + key;
}

core::ParamValue paramValue(const XmlRpc::XmlRpcValue& value, const std::string& name)
{
  // XmlRpcValue's conversions are not const.
  XmlRpc::XmlRpcValue v = value;
  switch (v.getType())
  {
    case XmlRpc::XmlRpcValue::TypeBoolean:
      return static_cast<bool>(v);
    case XmlRpc::XmlRpcValue::TypeInt:
      return static_cast<int64_t>(static_cast<int>(v));
    case XmlRpc::XmlRpcValue::TypeDouble:
      return static_cast<double>(v);
    case XmlRpc::XmlRpcValue::TypeString:
      return static_cast<std::string>(v);
    default:
      throw std::invalid_argument(core::paramError(name, "expected a number, a string or a boolean"));
  }
}

namespace
{
/// The typed value of ~key, or nothing when it is not set.
std::optional<core::ParamValue> read(const ros::NodeHandle& pnh, const std::string& key)
{
  XmlRpc::XmlRpcValue v;
  if (!pnh.getParam(key, v))
    return std::nullopt;
  return paramValue(v, privateName(key));
}
}  // namespace

int readInt(const ros::NodeHandle& pnh, const std::string& key, int fallback)
{
  const auto v = read(pnh, key);
  return v ? core::paramInt(privateName(key), *v) : fallback;
}

double readNumber(const ros::NodeHandle& pnh, const std::string& key, double fallback)
{
  const auto v = read(pnh, key);
  return v ? core::paramDouble(privateName(key), *v) : fallback;
}

bool readBool(const ros::NodeHandle& pnh, const std::string& key, bool fallback)
{
  const auto v = read(pnh, key);
  return v ? core::paramYesNo(privateName(key), *v) : fallback;
}

std::string readString(const ros::NodeHandle& pnh, const std::string& key, const std::string& fallback)
{
  const auto v = read(pnh, key);
  return v ? core::paramText(privateName(key), *v) : fallback;
}

core::TrialParams readTrialParams(const ros::NodeHandle& pnh)
{
  core::TrialParams p;
  for (const std::string& key : core::trialParamKeys())
  {
    const auto v = read(pnh, key);
    if (!v)
      continue;
    try
    {
      core::setTrialParam(p, key, *v);
    }
    catch (const std::invalid_argument& e)
    {
      // The core names the key as the table does; a node's message names it as set, "~key".
      std::string what = e.what();
      const std::string plain = core::paramName(key);
      if (what.compare(0, plain.size(), plain) == 0)
        what = core::paramName(privateName(key)) + what.substr(plain.size());
      throw std::invalid_argument(what);
    }
  }
  try
  {
    p.validate();
  }
  catch (const std::invalid_argument& e)
  {
    throw std::invalid_argument(std::string(e.what()) + " (set under " + pnh.getNamespace() + ")");
  }
  return p;
}

std::vector<std::string> unknownParams(const ros::NodeHandle& pnh, const std::vector<std::string>& own)
{
  std::set<std::string> known(own.begin(), own.end());
  for (const std::string& key : core::trialParamKeys())
    known.insert(key);
  const std::string prefix = pnh.getNamespace() + "/";
  std::vector<std::string> all;
  ros::param::getParamNames(all);
  std::set<std::string> unknown;
  for (const std::string& name : all)
  {
    if (name.compare(0, prefix.size(), prefix) != 0)
      continue;
    const std::string key = name.substr(prefix.size(), name.find('/', prefix.size()) - prefix.size());
    if (!known.count(key))
      unknown.insert(key);
  }
  return {unknown.begin(), unknown.end()};
}

void warnUnknownParams(const ros::NodeHandle& pnh, const std::vector<std::string>& own)
{
  for (const std::string& key : unknownParams(pnh, own))
    ROS_WARN("%s: unknown %s ignored", pnh.getNamespace().c_str(), core::paramName(privateName(key)).c_str());
}

uint64_t readSeed(const ros::NodeHandle& pnh, const std::string& key)
{
  const auto v = read(pnh, key);
  if (!v)
    return 1;
  // XML-RPC integers stop at 2^31 - 1: a larger seed (the tools take any below 2^64) comes as text.
  if (const auto* text = std::get_if<std::string>(&*v))
  {
    const std::optional<uint64_t> seed = core::parseUint64(*text);
    if (!seed)
      throw std::invalid_argument(
          core::paramTextError(privateName(key), *text, "expected a decimal integer in 0..18446744073709551615"));
    return *seed;
  }
  const int seed = core::paramInt(privateName(key), *v);
  if (seed < 0)
    throw std::invalid_argument(core::paramError(privateName(key), seed, "must be >= 0"));
  return static_cast<uint64_t>(seed);
}

uint32_t readRobotIndex(const ros::NodeHandle& pnh)
{
  const int index = readInt(pnh, "robot_index", 0);
  if (index < 0)
    throw std::invalid_argument(core::paramError("~robot_index", index, "must be >= 0"));
  return static_cast<uint32_t>(index);
}

core::MissionGoals readGoals(const ros::NodeHandle& pnh)
{
  core::MissionGoals g;
  for (const auto& [key, colour] :
       {std::make_pair("target_colour", &g.target_colour), std::make_pair("nest_colour", &g.nest_colour)})
  {
    *colour = readString(pnh, key, *colour);
    const std::string bad = core::colourError(*colour);
    if (!bad.empty())
      throw std::invalid_argument(core::paramError(privateName(key), bad));
  }
  return g;
}

std::string readLandmarksFrom(const ros::NodeHandle& pnh)
{
  XmlRpc::XmlRpcValue v;
  if (!pnh.getParam("landmarks_from", v))
    return "";
  if (v.getType() != XmlRpc::XmlRpcValue::TypeString)
    throw std::invalid_argument(core::paramError("~landmarks_from", "expected a topic name (a string)"));
  const std::string topic = static_cast<std::string>(v);
  std::string why;
  if (!topic.empty() && !ros::names::validate(topic, why))
    throw std::invalid_argument(core::paramTextError("~landmarks_from", topic, why));
  return topic;
}

std::vector<std::string> readNames(const ros::NodeHandle& pnh, const std::string& key, std::vector<std::string> names)
{
  XmlRpc::XmlRpcValue v;
  if (!pnh.getParam(key, v))
    return names;
  const std::string name = privateName(key);
  if (v.getType() != XmlRpc::XmlRpcValue::TypeArray)
    throw std::invalid_argument(core::paramError(name, "expected a list of names"));
  names.clear();
  for (int i = 0; i < v.size(); ++i)
  {
    const std::string item = core::paramName(name) + " item " + std::to_string(i);
    if (v[i].getType() != XmlRpc::XmlRpcValue::TypeString)
      throw std::invalid_argument(item + ": expected a name");
    const std::string text = static_cast<std::string>(v[i]);
    if (text.empty() || text.find('/') != std::string::npos)
      throw std::invalid_argument(item + " = '" + text + "': expected a plain name");
    names.push_back(text);
  }
  return names;
}

void checkOutputPath(const std::string& key, const std::string& path, bool folder)
{
  const auto refuse = [&](const std::string& why)
  { return std::invalid_argument(core::paramTextError(privateName(key), path, why)); };
  struct stat st;
  if (::stat(path.c_str(), &st) == 0)
  {
    if (folder && !S_ISDIR(st.st_mode))
      throw refuse("exists and is not a folder");
    if (!folder && S_ISDIR(st.st_mode))
      throw refuse("is a folder, not a file");
    return;
  }
  const size_t slash = path.find_last_of('/');
  const std::string parent = slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
  if (::stat(parent.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
    throw refuse("the folder '" + parent + "' does not exist");
}

}  // namespace lm_nav
