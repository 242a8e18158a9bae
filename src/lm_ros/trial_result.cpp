#include "lm_nav/ros/trial_result.h"

#include "lm_nav/ros/conversions.h"

namespace lm_nav
{
FollowerResult toMsg(const lab::FollowerOutcome& o, const std::string& robot)
{
  FollowerResult f;
  f.robot = robot;
  f.spawned = true;
  f.steps = static_cast<uint32_t>(o.steps);
  f.success = o.success;
  f.success_in_remaining = o.success_in_remaining;
  f.lost_ticks = static_cast<uint32_t>(o.lost_ticks);
  f.home_run = o.home_run;
  f.homed = o.homed;
  f.home_steps = static_cast<uint32_t>(o.home_steps);
  return f;
}

TrialResult toMsg(const lab::TrialResult& r, const std::vector<std::string>& followers, bool has_scout)
{
  TrialResult msg;
  msg.seed = r.seed;
  msg.scout_found = r.scout_found;
  msg.scout_steps = static_cast<uint32_t>(r.scout_steps);
  msg.raw_points = static_cast<uint32_t>(r.raw_points);
  msg.packed_points = static_cast<uint32_t>(r.packed_points);
  msg.route_class = lab::toString(r.route_class);
  msg.scout_home_run = r.scout_home_run;
  msg.scout_homed = r.scout_homed;
  msg.scout_home_steps = static_cast<uint32_t>(r.scout_home_steps);
  for (size_t k = 0; k < r.followers.size(); ++k)
    msg.followers.push_back(toMsg(r.followers[k], k < followers.size() ? followers[k] : ""));
  // As lm_trial --csv: no follower row when the trial's scout found no route.
  lab::TrialResult rows = r;
  if (has_scout && !rows.scout_found)
    rows.followers.clear();
  msg.csv = lab::trialCsvHeader() + "\n" + lab::trialCsvRows(rows, "trial");
  return msg;
}

lab::TrialResult fromMsg(const TrialResult& msg)
{
  lab::TrialResult r;
  r.seed = msg.seed;
  r.scout_found = msg.scout_found;
  r.scout_steps = static_cast<int>(msg.scout_steps);
  r.raw_points = msg.raw_points;
  r.packed_points = msg.packed_points;
  r.route_class = lab::routeClassOf(r.scout_steps);
  if (msg.route_class != lab::toString(r.route_class))
    throw MessageError("route_class = '" + msg.route_class + "': " + std::to_string(msg.scout_steps) +
                       " scout steps make a " + lab::toString(r.route_class) + " route");
  r.scout_home_run = msg.scout_home_run;
  r.scout_homed = msg.scout_homed;
  r.scout_home_steps = static_cast<int>(msg.scout_home_steps);
  // As runTrial: no follower outcome when the scout found no route.
  if (!r.scout_found)
    return r;
  for (const FollowerResult& f : msg.followers)
  {
    if (!f.spawned)
      continue;  // a follower whose scout found no route: no outcome, as headless
    lab::FollowerOutcome o;
    o.kind = lab::FollowerKind::Route;
    o.steps = static_cast<int>(f.steps);
    o.success = f.success;
    o.success_in_remaining = f.success_in_remaining;
    o.lost_ticks = static_cast<int>(f.lost_ticks);
    o.home_run = f.home_run;
    o.homed = f.homed;
    o.home_steps = static_cast<int>(f.home_steps);
    r.followers.push_back(o);
  }
  return r;
}

std::string robotsCsv(const TrialResult& msg)
{
  std::string out =
      "robot,role,scout,spawned,reached,steps,raw_points,packed_points,route_class,lost_ticks,home_run,homed,"
      "home_steps\n";
  auto b = [](bool v) { return v ? std::string("1") : std::string("0"); };
  for (const ScoutResult& s : msg.scouts)
    out += s.robot + ",scout,," + b(s.spawned) + "," + b(s.found) + "," + std::to_string(s.steps) + "," +
           std::to_string(s.raw_points) + "," + std::to_string(s.packed_points) + "," + s.route_class + ",0," +
           b(s.home_run) + "," + b(s.homed) + "," + std::to_string(s.home_steps) + "\n";
  for (const FollowerResult& f : msg.followers)
    out += f.robot + ",follower," + f.scout + "," + b(f.spawned) + "," + b(f.success) + "," + std::to_string(f.steps) +
           ",0,0,," + std::to_string(f.lost_ticks) + "," + b(f.home_run) + "," + b(f.homed) + "," +
           std::to_string(f.home_steps) + "\n";
  return out;
}

}  // namespace lm_nav
