#include "lm_nav/ros/conversions.h"

#include <ros/param.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <utility>

#include "lm_nav/core/route_codec.h"
#include "lm_nav/ros/names.h"

namespace lm_nav
{
namespace
{
// The messages' direction constants are the core's enumeration order, R to L.
static_assert(Landmark::R == static_cast<int>(core::Direction::R) &&
                  Landmark::L == static_cast<int>(core::Direction::L),
              "Landmark direction constants follow core::Direction");

uint8_t directionMsg(core::Direction d)
{
  return static_cast<uint8_t>(d);
}

core::Direction directionFrom(uint8_t value, const std::string& field)
{
  if (value > Landmark::L)
    throw MessageError(field + ": unknown direction " + std::to_string(value) + " (expected 0-4: R, FR, F, FL or L)");
  return static_cast<core::Direction>(value);
}

Landmark toMsg(const core::SeenObject& o)
{
  Landmark m;
  m.colour = o.colour;
  m.bearing = o.bearing_deg;
  m.direction = directionMsg(o.direction);
  m.distance = o.distance;
  return m;
}

core::SeenObject fromMsg(const Landmark& m, const std::string& field)
{
  if (const std::string bad = core::colourProblem(m.colour); !bad.empty())
    throw MessageError(field + ".colour " + bad);
  core::SeenObject o;
  o.colour = m.colour;
  o.bearing_deg = m.bearing;
  o.direction = directionFrom(m.direction, field + ".direction");
  o.distance = m.distance;
  return o;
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
  if (m.tick > static_cast<uint32_t>(INT32_MAX))
    throw MessageError("tick: " + std::to_string(m.tick) + " is above 2147483647");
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

uint8_t toMsg(core::Action a)
{
  switch (a)
  {
    case core::Action::Stop:
      return Command::STOP;
    case core::Action::GoFwd:
      return Command::GOFWD;
    case core::Action::GoBack:
      return Command::GOBACK;
    case core::Action::GoLeft:
      return Command::GOLEFT;
    case core::Action::GoRight:
      return Command::GORIGHT;
  }
  return Command::STOP;
}

core::Action actionFromMsg(uint8_t action)
{
  for (core::Action a :
       {core::Action::Stop, core::Action::GoFwd, core::Action::GoBack, core::Action::GoLeft, core::Action::GoRight})
  {
    if (toMsg(a) == action)
      return a;
  }
  throw MessageError("action: unknown action " + std::to_string(action) +
                     " (expected 0-4: STOP, GOFWD, GOBACK, GOLEFT or GORIGHT)");
}

uint8_t toMsg(core::MissionEvent e)
{
  switch (e)
  {
    case core::MissionEvent::None:
      return Command::EVENT_NONE;
    case core::MissionEvent::Found:
      return Command::EVENT_FOUND;
    case core::MissionEvent::Home:
      return Command::EVENT_HOME;
    case core::MissionEvent::GaveUp:
      return Command::EVENT_GAVE_UP;
  }
  return Command::EVENT_NONE;
}

core::MissionEvent eventFromMsg(uint8_t event)
{
  for (core::MissionEvent e :
       {core::MissionEvent::None, core::MissionEvent::Found, core::MissionEvent::Home, core::MissionEvent::GaveUp})
  {
    if (toMsg(e) == event)
      return e;
  }
  throw MessageError("event: unknown event " + std::to_string(event) +
                     " (expected 0-3: EVENT_NONE, EVENT_FOUND, EVENT_HOME or EVENT_GAVE_UP)");
}

Command commandMsg(const core::MissionStep& step, uint32_t tick)
{
  Command c;
  c.tick = tick;
  c.action = toMsg(step.action);
  c.automaton = step.automaton;
  c.state = step.state;
  c.current_point = step.current_point;
  c.event = toMsg(step.event);
  c.searching = step.searching;
  return c;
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
    e.first_dir = directionMsg(r.first_dir);
    e.last_step = static_cast<uint32_t>(r.last_step);
    e.last_dir = directionMsg(r.last_dir);
    e.colour = r.colour;
    m.entries.push_back(e);
  }
  return m;
}

core::PackedRoute fromMsg(const PackedRoute& m)
{
  // The route format's colour grammar, as every reader of a colour checks it.
  if (const std::string bad = core::colourProblem(m.target_colour); !bad.empty())
    throw MessageError("target_colour " + bad);
  std::vector<core::RouteRecord> records;
  for (size_t i = 0; i < m.entries.size(); ++i)
  {
    const RouteEntry& e = m.entries[i];
    const std::string field = "entries[" + std::to_string(i) + "]";
    core::RouteRecord r;
    // Steps are ints in the core: a larger one would wrap, so it is refused.
    for (const auto& [value, name] :
         {std::make_pair(e.first_step, ".first_step"), std::make_pair(e.last_step, ".last_step")})
    {
      if (value > static_cast<uint32_t>(INT32_MAX))
        throw MessageError(field + name + ": step " + std::to_string(value) + " is above 2147483647");
    }
    r.first_step = static_cast<int>(e.first_step);
    r.first_dir = directionFrom(e.first_dir, field + ".first_dir");
    r.last_step = static_cast<int>(e.last_step);
    r.last_dir = directionFrom(e.last_dir, field + ".last_dir");
    if (const std::string bad = core::colourProblem(e.colour); !bad.empty())
      throw MessageError(field + ".colour " + bad);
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

std::vector<core::PlanStep> planOf(const PackedRoute& msg, const core::FollowerParams& params)
{
  return core::followerPlan(fromMsg(msg), params, msg.reversed);
}

nav_msgs::OccupancyGrid mapMsg(const core::World& world, const Frames& frames)
{
  nav_msgs::OccupancyGrid grid;
  grid.header.frame_id = frames.map;
  grid.info.resolution = static_cast<float>(frames.cell_size);
  grid.info.width = static_cast<uint32_t>(world.width());
  grid.info.height = static_cast<uint32_t>(world.height());
  grid.info.origin.orientation.w = 1.0;
  grid.data.resize(static_cast<size_t>(grid.info.width) * grid.info.height);
  for (int y = 0; y < world.height(); ++y)
  {
    for (int x = 0; x < world.width(); ++x)
      grid.data[static_cast<size_t>(y) * world.width() + x] = world.blocksMovement({x, y}) ? 100 : 0;
  }
  return grid;
}

namespace
{
/// A marker on the map at a cell's centre, in metres: `size` wide, `height` tall, standing on the
/// ground.
visualization_msgs::Marker cellMarker(const Frames& frames, const core::Cell& c, const std::string& ns, int id,
                                      int type, double size, double height, const core::Rgb& colour, float alpha)
{
  const double s = frames.cell_size;
  visualization_msgs::Marker m;
  m.header.frame_id = frames.map;
  m.ns = ns;
  m.id = id;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.position.x = (c.x + 0.5) * s;
  m.pose.position.y = (c.y + 0.5) * s;
  m.pose.position.z = 0.5 * height * s;
  m.pose.orientation.w = 1.0;
  m.scale.x = m.scale.y = size * s;
  m.scale.z = height * s;
  m.color.r = static_cast<float>(colour.r / 255.0);
  m.color.g = static_cast<float>(colour.g / 255.0);
  m.color.b = static_cast<float>(colour.b / 255.0);
  m.color.a = alpha;
  return m;
}

/// A name `dy` cells above a cell (below, negative) as seen from the top, facing the viewer, in
/// black: legible on the map's grey.
visualization_msgs::Marker label(const Frames& frames, const core::Cell& c, const std::string& ns, int id,
                                 const std::string& text, double dy = 2.0)
{
  visualization_msgs::Marker m =
      cellMarker(frames, c, ns, id, visualization_msgs::Marker::TEXT_VIEW_FACING, 1.0, 2.2, {0, 0, 0}, 1.0f);
  m.pose.position.y += dy * frames.cell_size;
  m.pose.position.z = 3.0 * frames.cell_size;
  m.text = text;
  return m;
}

constexpr core::Rgb kTargetColour{230, 25, 25};
constexpr core::Rgb kNestColour{0, 170, 170};  // not the follower path's blue
constexpr core::Rgb kFoodColour{255, 140, 0};  // lm_world's pictures' orange
}  // namespace

visualization_msgs::MarkerArray landmarkMarkers(const core::World& world, const Frames& frames)
{
  visualization_msgs::MarkerArray markers;
  auto add = [&](const visualization_msgs::Marker& m) { markers.markers.push_back(m); };
  for (size_t i = 0; i < world.landmarks().size(); ++i)
  {
    const core::Landmark& lm = world.landmarks()[i];
    const int id = static_cast<int>(i);
    add(cellMarker(frames, lm.cell, "landmarks", id, visualization_msgs::Marker::CYLINDER, 1.6, 2.0, lm.display, 1.0f));
    add(label(frames, lm.cell, "landmark_names", id, lm.colour));
  }
  // The target and the nest unlike any landmark: a tall red block, and a flat teal disc.
  if (world.target())
  {
    add(cellMarker(frames, world.target()->cell, "target", 0, visualization_msgs::Marker::CUBE, 2.4, 3.0, kTargetColour,
                   1.0f));
    add(label(frames, world.target()->cell, "target", 1, "target: " + world.target()->colour));
  }
  add(cellMarker(frames, world.home().cell, "home", 0, visualization_msgs::Marker::CYLINDER, 5.0, 0.2, kNestColour,
                 1.0f));
  add(label(frames, world.home().cell, "home", 1, "nest", -3.5));  // below: a landmark's name may be above
  return markers;
}

visualization_msgs::MarkerArray routeMarkers(const core::World& world, const std::vector<std::string>& route,
                                             const std::vector<std::string>& current, const Frames& frames)
{
  visualization_msgs::MarkerArray markers;
  visualization_msgs::Marker clear;
  clear.header.frame_id = frames.map;
  clear.action = visualization_msgs::Marker::DELETEALL;
  markers.markers.push_back(clear);
  int id = 0;
  for (const core::Landmark& lm : world.landmarks())
  {
    // A yellow ring under each landmark the route names; a wide magenta one under each a follower
    // is at (its current record).
    if (std::find(route.begin(), route.end(), lm.colour) != route.end())
      markers.markers.push_back(cellMarker(frames, lm.cell, "route", id++, visualization_msgs::Marker::CYLINDER, 3.2,
                                           0.1, {255, 215, 0}, 0.9f));
    if (std::find(current.begin(), current.end(), lm.colour) != current.end())
      markers.markers.push_back(cellMarker(frames, lm.cell, "current_record", id++,
                                           visualization_msgs::Marker::CYLINDER, 6.0, 0.05, {230, 0, 230}, 1.0f));
  }
  return markers;
}

visualization_msgs::MarkerArray foodMarkers(const core::World& world, const Frames& frames)
{
  visualization_msgs::MarkerArray markers;
  visualization_msgs::Marker clear;
  clear.header.frame_id = frames.map;
  clear.action = visualization_msgs::Marker::DELETEALL;
  markers.markers.push_back(clear);
  for (size_t i = 0; i < world.sources().size(); ++i)
  {
    const core::FoodSource& f = world.sources()[i];
    if (f.amount <= 0)
      continue;
    const int id = static_cast<int>(i);
    visualization_msgs::Marker m =
        cellMarker(frames, f.cell, "food", id, visualization_msgs::Marker::CUBE, 1.8, 1.8, kFoodColour, 1.0f);
    // A cube on its corner, seen from the top: the diamond lm_world's pictures draw.
    m.pose.orientation.z = std::sin(M_PI / 8.0);
    m.pose.orientation.w = std::cos(M_PI / 8.0);
    markers.markers.push_back(m);
    // Below: a landmark next to it has its name above.
    markers.markers.push_back(label(frames, f.cell, "food_units", id, "food: " + std::to_string(f.amount), -2.0));
  }
  return markers;
}

visualization_msgs::MarkerArray robotMarkers(const std::vector<std::string>& robots, int scouts, const Frames& frames)
{
  visualization_msgs::MarkerArray markers;
  for (size_t i = 0; i < robots.size(); ++i)
  {
    const bool scout = static_cast<int>(i) < scouts;
    visualization_msgs::Marker m =
        cellMarker(frames, core::Cell{0, 0}, "robots", static_cast<int>(i), visualization_msgs::Marker::CYLINDER, 1.2,
                   0.6, scout ? core::Rgb{255, 210, 0} : core::Rgb{20, 80, 255}, 1.0f);
    m.header.frame_id = frames.baseOf(robots[i]);
    m.pose.position.x = m.pose.position.y = 0.0;  // at the robot, wherever tf has it
    m.frame_locked = true;
    markers.markers.push_back(m);
    visualization_msgs::Marker name = label(frames, core::Cell{0, 0}, "robot_names", static_cast<int>(i), robots[i]);
    name.header.frame_id = m.header.frame_id;
    name.pose.position.x = 0.0;
    name.pose.position.y = 1.5 * frames.cell_size;
    name.frame_locked = true;
    markers.markers.push_back(name);
  }
  return markers;
}

}  // namespace lm_nav
