#include "lm_nav/ros/conversions.h"

#include <sstream>

namespace lm_nav
{
namespace
{
core::Direction directionFrom(const std::string& text, const std::string& field)
{
  const auto d = core::parseDirection(text);
  if (!d)
    throw MessageError(field + ": unknown direction '" + text + "' (expected R, FR, F, FL or L)");
  return *d;
}

Landmark toMsg(const core::SeenObject& o)
{
  Landmark m;
  m.colour = o.colour;
  m.bearing = o.bearing_deg;
  m.direction = core::toString(o.direction);
  m.distance = o.distance;
  return m;
}

core::SeenObject fromMsg(const Landmark& m, const std::string& field)
{
  if (m.colour.empty())
    throw MessageError(field + ".colour is empty");
  core::SeenObject o;
  o.colour = m.colour;
  o.bearing_deg = m.bearing;
  o.direction = directionFrom(m.direction, field + ".direction");
  o.distance = m.distance;
  return o;
}

/// Text of an XmlRpc parameter value, as setTrialParam() parses it.
std::string paramText(XmlRpc::XmlRpcValue& v, const std::string& name)
{
  std::ostringstream os;
  switch (v.getType())
  {
    case XmlRpc::XmlRpcValue::TypeBoolean:
      return static_cast<bool>(v) ? "yes" : "no";
    case XmlRpc::XmlRpcValue::TypeInt:
      return std::to_string(static_cast<int>(v));
    case XmlRpc::XmlRpcValue::TypeDouble:
      os.precision(17);
      os << static_cast<double>(v);
      return os.str();
    case XmlRpc::XmlRpcValue::TypeString:
      return static_cast<std::string>(v);
    default:
      throw std::invalid_argument("parameter '" + name + "': expected a number, a string or a boolean");
  }
}
}  // namespace

Observation toMsg(const core::Observation& obs)
{
  Observation m;
  m.tick = static_cast<uint32_t>(obs.tick);
  for (const auto& o : obs.landmarks)
    m.landmarks.push_back(toMsg(o));
  for (const auto& o : obs.objects)
    m.objects.push_back(toMsg(o));
  m.obstacle_left = obs.obstacle_left;
  m.obstacle_right = obs.obstacle_right;
  m.bump = obs.bump;
  return m;
}

core::Observation fromMsg(const Observation& m)
{
  core::Observation obs;
  obs.tick = static_cast<int>(m.tick);
  for (size_t i = 0; i < m.landmarks.size(); ++i)
    obs.landmarks.push_back(fromMsg(m.landmarks[i], "landmarks[" + std::to_string(i) + "]"));
  for (size_t i = 0; i < m.objects.size(); ++i)
    obs.objects.push_back(fromMsg(m.objects[i], "objects[" + std::to_string(i) + "]"));
  obs.obstacle_left = m.obstacle_left;
  obs.obstacle_right = m.obstacle_right;
  obs.bump = m.bump;
  return obs;
}

core::Action actionFromString(const std::string& s)
{
  for (core::Action a :
       {core::Action::Stop, core::Action::GoFwd, core::Action::GoBack, core::Action::GoLeft, core::Action::GoRight})
  {
    if (s == core::toString(a))
      return a;
  }
  throw MessageError("action: unknown action '" + s + "' (expected gofwd, goback, goleft, goright or stop)");
}

PackedRoute toMsg(const core::PackedRoute& route, bool reversed, size_t raw_points, int scout_steps,
                  const std::string& id)
{
  PackedRoute m;
  m.id = id;
  m.target_colour = route.targetColour();
  m.reversed = reversed;
  m.raw_points = static_cast<uint32_t>(raw_points);
  m.scout_steps = static_cast<uint32_t>(scout_steps);
  for (const core::RouteRecord& r : route.records())
  {
    RouteEntry e;
    e.first_step = static_cast<uint32_t>(r.first_step);
    e.first_dir = core::toString(r.first_dir);
    e.last_step = static_cast<uint32_t>(r.last_step);
    e.last_dir = core::toString(r.last_dir);
    e.colour = r.colour;
    m.entries.push_back(e);
  }
  return m;
}

core::PackedRoute fromMsg(const PackedRoute& m)
{
  if (m.target_colour.empty())
    throw MessageError("target_colour is empty");
  std::vector<core::RouteRecord> records;
  for (size_t i = 0; i < m.entries.size(); ++i)
  {
    const RouteEntry& e = m.entries[i];
    const std::string field = "entries[" + std::to_string(i) + "]";
    core::RouteRecord r;
    r.first_step = static_cast<int>(e.first_step);
    r.first_dir = directionFrom(e.first_dir, field + ".first_dir");
    r.last_step = static_cast<int>(e.last_step);
    r.last_dir = directionFrom(e.last_dir, field + ".last_dir");
    if (e.colour.empty())
      throw MessageError(field + ".colour is empty");
    r.colour = e.colour;
    if (r.last_step < r.first_step)
      throw MessageError(field + ": last_step " + std::to_string(r.last_step) + " is before first_step " +
                         std::to_string(r.first_step));
    if (!records.empty() && r.last_step < records.back().last_step)
      throw MessageError(field + ": entries are not sorted by last_step (" + std::to_string(r.last_step) + " after " +
                         std::to_string(records.back().last_step) + ")");
    records.push_back(r);
  }
  return core::PackedRoute(records, m.target_colour);
}

std::vector<core::PlanStep> planOf(const PackedRoute& msg)
{
  const core::PackedRoute route = fromMsg(msg);
  return msg.reversed ? route.reversedPlan() : route.plan();
}

core::TrialParams readTrialParams(const ros::NodeHandle& pnh)
{
  core::TrialParams p;
  for (const std::string& key : core::trialParamKeys())
  {
    XmlRpc::XmlRpcValue v;
    if (!pnh.getParam(key, v))
      continue;
    const std::string name = "~" + key;
    const std::string text = paramText(v, name);
    try
    {
      core::setTrialParam(p, key, text);
    }
    catch (const std::invalid_argument& e)
    {
      std::string what = e.what();
      const std::string plain = "parameter '" + key + "'";
      if (what.compare(0, plain.size(), plain) == 0)
        what = "parameter '" + name + "'" + what.substr(plain.size());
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

}  // namespace lm_nav
