#include "sim_params.h"

#include <algorithm>
#include <stdexcept>

#include "lm_nav/core/param_text.h"
#include "lm_nav/lab/generator.h"
#include "lm_nav/lab/trial.h"
#include "lm_nav/lab/world_io.h"
#include "lm_nav/ros/params.h"

namespace lm_nav
{
namespace
{
core::World loadOrGenerate(const ros::NodeHandle& pnh, const core::SensorParams& sensors)
{
  const std::string file = readString(pnh, "world_file", "");
  const std::string spec = readString(pnh, "generate", "");
  if (file.empty() == spec.empty())
    throw std::invalid_argument("give exactly one of the parameters '~world_file' and '~generate'");
  if (!file.empty())
    return lab::loadTrialWorld(file);
  lab::GeneratorParams gp;
  lab::applyGeneratorSpec(gp, spec);
  lab::useSensors(gp, sensors);
  core::Rng rng(readSeed(pnh, "world_seed"));
  return lab::generateWorld(gp, rng);
}

double nonNegative(const ros::NodeHandle& pnh, const std::string& key, double fallback, bool zero_ok)
{
  const double v = readNumber(pnh, key, fallback);
  if (!(zero_ok ? v >= 0.0 : v > 0.0))
    throw std::invalid_argument(core::paramError(privateName(key), v, zero_ok ? "must be >= 0" : "must be > 0"));
  return v;
}

std::string itemOf(const std::vector<std::string>& items, size_t i)
{
  return core::paramName("~robots") + " item " + std::to_string(i) + " = '" + items[i] + "'";
}

/// One entry's name, role and scout, as written: "name", "name:role" or "name:follower:scout".
RobotEntry parseEntry(const std::string& item, const std::string& where)
{
  std::vector<std::string> parts;
  size_t from = 0;
  for (size_t colon; (colon = item.find(':', from)) != std::string::npos; from = colon + 1)
    parts.push_back(item.substr(from, colon - from));
  parts.push_back(item.substr(from));
  if (parts.size() > 3 || parts[0].empty())
    throw std::invalid_argument(where + ": expected name, name:role or name:follower:scout");
  RobotEntry e;
  e.name = parts[0];
  const std::string role = parts.size() > 1 ? parts[1] : (e.name == "scout" ? "scout" : "follower");
  if (role != "scout" && role != "follower")
    throw std::invalid_argument(where + ": role '" + role + "' is neither 'scout' nor 'follower'");
  e.role = role == "scout" ? core::Role::Scout : core::Role::Follower;
  if (parts.size() == 3 && e.role == core::Role::Scout)
    throw std::invalid_argument(where + ": a scout follows no scout");
  if (parts.size() == 3 && parts[2].empty())
    throw std::invalid_argument(where + ": the scout's name is empty");
  e.scout = parts.size() == 3 ? parts[2] : "";
  return e;
}
}  // namespace

std::vector<RobotEntry> parseRobotEntries(const std::vector<std::string>& items)
{
  std::vector<RobotEntry> entries;
  std::vector<std::string> scouts;
  uint32_t counts[3] = {0, 0, 0};
  for (size_t i = 0; i < items.size(); ++i)
  {
    RobotEntry e = parseEntry(items[i], itemOf(items, i));
    for (const RobotEntry& other : entries)
    {
      if (other.name == e.name)
        throw std::invalid_argument(itemOf(items, i) + ": robot '" + e.name + "' is listed twice");
    }
    e.index = counts[static_cast<int>(e.role)]++;
    if (e.role == core::Role::Scout)
      scouts.push_back(e.name);
    entries.push_back(e);
  }
  for (size_t i = 0; i < entries.size(); ++i)
  {
    RobotEntry& e = entries[i];
    if (e.role == core::Role::Scout)
      continue;
    if (!e.scout.empty() && std::find(scouts.begin(), scouts.end(), e.scout) == scouts.end())
      throw std::invalid_argument(itemOf(items, i) + ": '" + e.scout + "' is not a scout in the list");
    if (e.scout.empty() && scouts.size() > 1)
      throw std::invalid_argument(itemOf(items, i) + ": there are " + std::to_string(scouts.size()) +
                                  " scouts: name the one it follows (name:follower:scout)");
    if (e.scout.empty() && scouts.size() == 1)
      e.scout = scouts[0];
  }
  return entries;
}

SimOptions readSimOptions(const ros::NodeHandle& pnh)
{
  SimOptions o;
  std::vector<std::string> own{"world_file",
                               "generate",
                               "world_seed",
                               "seed",
                               "tick_period",
                               "step_delay",
                               "command_timeout",
                               "linger",
                               "exit_when_over",
                               "wait_for_start",
                               "out",
                               "robots_out",
                               "robots",
                               "wait_for",
                               "robots_are_obstacles",
                               "publish_images",
                               "publish_landmarks"};
  for (const std::string& key : frameParamKeys())
    own.push_back(key);
  warnUnknownParams(pnh, own);
  // With sensing=camera each robot's observations come from its rendered view, as headless.
  o.trial = lab::withSensing(readTrialParams(pnh));
  o.frames = readFrames(pnh);
  o.world = loadOrGenerate(pnh, o.trial.sim.sensors);
  if (!o.world.target())
    throw std::invalid_argument("the world has no target");
  o.seed = readSeed(pnh);
  o.tick_period = nonNegative(pnh, "tick_period", 0.1, false);
  o.step_delay = nonNegative(pnh, "step_delay", 0.0, true);
  o.command_timeout = nonNegative(pnh, "command_timeout", 5.0, false);
  o.linger = nonNegative(pnh, "linger", 1.0, true);
  o.exit_when_over = readBool(pnh, "exit_when_over", true);
  o.wait_for_start = readBool(pnh, "wait_for_start", false);
  o.robots_are_obstacles = readBool(pnh, "robots_are_obstacles", false);
  o.out = readString(pnh, "out", "");
  if (!o.out.empty())
    checkOutputPath("out", o.out, false);
  o.robots_out = readString(pnh, "robots_out", "");
  if (!o.robots_out.empty())
    checkOutputPath("robots_out", o.robots_out, false);
  o.wait_for = readNames(pnh, "wait_for", {});
  const bool camera = o.trial.sim.sensing == core::Sensing::Camera;
  o.publish_images = readBool(pnh, "publish_images", camera);
  o.publish_landmarks = readBool(pnh, "publish_landmarks", true);
  if (o.publish_images && !camera)
    throw std::invalid_argument(
        core::paramError("~publish_images", "needs sensing: camera (only then are frames rendered)"));
  if (!o.publish_landmarks && !o.publish_images)
    throw std::invalid_argument(core::paramName("~publish_landmarks") +
                                " = false: needs ~publish_images (the robots would see no landmarks at all)");
  o.robots = parseRobotEntries(readNames(pnh, "robots", {"scout", "follower"}));
  if (o.robots.empty())
    throw std::invalid_argument(core::paramName("~robots") + " is empty");
  return o;
}

}  // namespace lm_nav
