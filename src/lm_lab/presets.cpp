#include "lm_nav/lab/presets.h"

#include <dirent.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <set>
#include <stdexcept>

#include "lm_nav/lab/yaml_text.h"

namespace lm_nav
{
namespace lab
{
using namespace core;

std::vector<std::pair<std::string, std::string>> loadParamFile(const std::string& path)
{
  YamlLimits limits;
  limits.max_bytes = kMaxParamFileBytes;
  limits.max_nodes = kMaxParamFileNodes;
  YAML::Node root;
  try
  {
    root = loadYaml(readYamlFile(path, limits.max_bytes), limits);
  }
  catch (const YamlInputError& e)
  {
    throw std::runtime_error(path + ": " + e.problem());
  }
  std::vector<std::pair<std::string, std::string>> out;
  if (root.IsNull())
    return out;
  if (!root.IsMap())
    throw std::runtime_error(path + ": expected key: value lines");
  std::set<std::string> seen;
  for (const auto& kv : root)
  {
    const std::string key = kv.first.as<std::string>();
    if (!kv.second.IsScalar())
      throw std::runtime_error(path + ": field '" + key + "': expected a single value");
    if (!seen.insert(key).second)
      throw std::runtime_error(path + ": field '" + key + "': given twice");
    out.emplace_back(key, kv.second.as<std::string>());
  }
  return out;
}

void applyParamFile(TrialParams& params, const std::string& path)
{
  for (const auto& [key, value] : loadParamFile(path))
  {
    try
    {
      setTrialParam(params, key, value);
    }
    catch (const std::invalid_argument& e)
    {
      throw std::runtime_error(path + ": field '" + key + "': " + e.what());
    }
  }
  try
  {
    params.validate();
  }
  catch (const std::invalid_argument& e)
  {
    throw std::runtime_error(path + ": " + e.what());
  }
}

std::string presetPath(const std::string& name, const std::string& config_dir)
{
  const bool is_path =
      name.find('/') != std::string::npos || (name.size() > 5 && name.compare(name.size() - 5, 5, ".yaml") == 0);
  return is_path ? name : config_dir + "/presets/" + name + ".yaml";
}

std::vector<std::string> presetNames(const std::string& config_dir)
{
  std::vector<std::string> names;
  DIR* d = opendir((config_dir + "/presets").c_str());
  if (!d)
    return names;
  while (const dirent* e = readdir(d))
  {
    const std::string n = e->d_name;
    if (n.size() > 5 && n.compare(n.size() - 5, 5, ".yaml") == 0)
      names.push_back(n.substr(0, n.size() - 5));
  }
  closedir(d);
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace lab
}  // namespace lm_nav
