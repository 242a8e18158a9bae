// lm_trial: one headless trial (scout, follower, homing) on a world file or a generated world.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "cli.h"
#include "config_dir.h"
#include "lm_nav/lab/generator.h"
#include "lm_nav/lab/output_files.h"
#include "lm_nav/lab/presets.h"
#include "lm_nav/lab/render.h"
#include "lm_nav/lab/trial.h"
#include "lm_nav/lab/trial_render.h"
#include "lm_nav/lab/world_io.h"

namespace
{
const char* kDescription =
    R"(Runs one trial: the scout random-walks from home until it finds the target, its packed route
goes to a follower that starts at home with the same heading, and (unless homing=no) both go
home by the reversed route afterwards. Give exactly one of --world and --generate.)";

const char* kFooter = R"(Outputs are written only when the whole trial has run and every check has passed, all together
(an existing file is replaced atomically, a symbolic link written through, a folder refused).
Limits: seeds below 2^64; worlds as lm_world's.
Exit status: 0 the first follower reached the target, 1 it did not, 2 bad arguments or input, or
an output that cannot be written (then no output is changed).
)";

std::string traceCsv(const lm_nav::lab::TrialResult& r)
{
  std::ostringstream out;
  out << "robot,tick,automaton,state,action,current_point,x,y,heading_deg\n";
  // Each tick with the pose at which it was observed (ground truth, for the reader: the robot had
  // only its observation).
  auto dump = [&out](const std::string& robot, const std::vector<lm_nav::core::TraceEntry>& trace,
                     const std::vector<lm_nav::core::Pose>& trajectory)
  {
    if (trajectory.size() < trace.size())
      throw std::logic_error(robot + ": " + std::to_string(trajectory.size()) + " poses for " +
                             std::to_string(trace.size()) + " ticks");
    for (size_t i = 0; i < trace.size(); ++i)
    {
      const auto& e = trace[i];
      const auto& p = trajectory[i];
      out << robot << ',' << e.tick << ',' << e.automaton << ',' << e.state << ',' << lm_nav::core::toString(e.action)
          << ',' << e.current_point << ',' << lm_nav::cli::format("%.3f,%.3f,%.3f", p.x, p.y, p.heading_deg) << '\n';
    }
  };
  dump("scout", r.scout.trace, r.scout.trajectory);
  for (const auto& f : r.followers)
  {
    // The route follower keeps its plain name; a baseline is named by its kind.
    const std::string name = f.kind == lm_nav::lab::FollowerKind::Route ? "follower" : toString(f.kind);
    dump(name, f.run.trace, f.run.trajectory);
    if (f.home_run)
      dump(name + "_home", f.home.trace, f.home.trajectory);
  }
  dump("scout_home", r.scout_home.trace, r.scout_home.trajectory);
  return out.str();
}

std::string summary(const std::string& world_name, const lm_nav::core::World& world,
                    const lm_nav::core::TrialParams& params, const lm_nav::lab::TrialResult& r)
{
  using lm_nav::cli::format;
  std::string out = format("world: %s, %d x %d %s, %zu landmarks\n", world_name.c_str(), world.width(), world.height(),
                           lm_nav::core::toString(world.topology()), world.landmarks().size());
  out += format("scout: %s after %d steps; raw route %zu triples, packed %zu records (%.1f %%); %s route\n",
                r.scout_found ? "found the target" : "did not find the target", r.scout_steps, r.raw_points,
                r.packed_points, r.raw_points ? 100.0 * r.packed_points / r.raw_points : 0.0,
                lm_nav::lab::toString(r.route_class));
  for (const auto& f : r.followers)
  {
    out += format("follower %s: %s after %d steps (%.0f %% of the scout's), %d searching, cut=%s, budget %s\n",
                  toString(f.kind), f.success ? "reached the target" : "did not reach the target", f.steps,
                  100.0 * f.steps / std::max(1, r.scout_steps), f.lost_ticks,
                  lm_nav::core::toString(params.follower.cut), params.full_budget ? "full" : "remainder");
  }
  if (r.scout_found && params.homing)
  {
    out += format("homing: scout %s (%d steps)", r.scout_homed ? "home" : "not home", r.scout_home_steps);
    for (const auto& f : r.followers)
    {
      if (f.home_run)
        out += format(", follower %s (%d steps)", f.homed ? "home" : "not home", f.home_steps);
    }
    out += "\n";
  }
  return out;
}

/// The preset, then --params over it; a bad spec is a usage error that names the option.
lm_nav::core::TrialParams trialParams(const std::optional<std::string>& preset, const std::optional<std::string>& spec)
{
  lm_nav::core::TrialParams params;
  if (preset)
    lm_nav::lab::applyParamFile(params, lm_nav::lab::presetPath(*preset, lm_nav::tools::configDir()));
  try
  {
    lm_nav::core::applyTrialSpec(params, spec.value_or(""));
  }
  catch (const std::invalid_argument& e)
  {
    throw lm_nav::cli::UsageError(std::string("--params: ") + e.what());
  }
  return params;
}

std::vector<lm_nav::lab::FollowerKind> followerKinds(const std::string& list)
{
  try
  {
    return lm_nav::lab::parseFollowerKinds(list);
  }
  catch (const std::invalid_argument& e)
  {
    throw lm_nav::cli::UsageError(std::string("--followers: ") + e.what());
  }
}

/// The world the trial's own seed generates, its sensors' range the trial's.
lm_nav::core::World generatedWorld(const std::string& spec, const lm_nav::core::TrialParams& params, uint64_t seed)
{
  lm_nav::lab::GeneratorParams gp;
  try
  {
    lm_nav::lab::applyGeneratorSpec(gp, spec);
  }
  catch (const std::invalid_argument& e)
  {
    throw lm_nav::cli::UsageError(std::string("--generate: ") + e.what());
  }
  lm_nav::lab::useSensors(gp, params.sim.sensors);
  lm_nav::core::Rng rng(seed);
  return lm_nav::lab::generateWorld(gp, rng);
}
}  // namespace

int main(int argc, char** argv)
{
  using lm_nav::cli::UsageError;
  try
  {
    lm_nav::cli::CommandLine cl("lm_trial", kDescription, kFooter);
    uint64_t seed = 1;
    std::optional<std::string> world_file, generate, preset, params_spec, followers_list, png, csv, trace;
    cl.root()
        .text("world", "FILE", world_file, "a world file (YAML)")
        .text("generate", "SPEC", generate,
              "a generated world, e.g. obstacles=yes,landmarks=irregular,topology=bounded\n"
              "(keys as in lm_world generate); the world is generated from the seed")
        .seed("seed", "S", seed, "the trial seed (default 1): same seed, same trial")
        .text("preset", "P", preset,
              "a parameter preset applied before --params: paper or lm_nav (config/presets),\n"
              "or a YAML file of key: value lines")
        .text("params", "SPEC", params_spec,
              "trial parameters key=value,... (max_ticks, full_budget, homing, reach, cut,\n"
              "spent, bypass_final_arc, view_range, occlusion, turn_step, bearing_noise,\n"
              "distance_noise, colour_confusion, slip, walk_*, reflex_*, moveto_reach,\n"
              "bypass_far, bypass_clearance, around_fwd, around_turn, around_growth, and the\n"
              "follower's rules: side_bypass, backtrack_after, ...; config/params.yaml lists all)")
        .text("followers", "LIST", followers_list,
              "followers run on the scout's route, in order (default route): route (the\n"
              "method), none (the same follower, empty route), walk (a fresh random walk),\n"
              "replay (the scout's actions replayed open-loop)")
        .text("png", "FILE", png, "the world with the scout's (orange) and the first follower's (blue) trajectories")
        .text("csv", "FILE", csv, "the trial's figures as CSV (header and one row per follower)")
        .text("trace", "FILE", trace,
              "the automaton trace of every robot as CSV, each tick with the pose it was\n"
              "taken at (x, y, heading_deg)");
    if (!cl.parse(argc, argv))
      return 0;
    if (world_file.has_value() == generate.has_value())
      throw UsageError("give exactly one of --world FILE and --generate SPEC");
    const lm_nav::core::TrialParams params = trialParams(preset, params_spec);
    const std::vector<lm_nav::lab::FollowerKind> followers = followerKinds(followers_list.value_or("route"));
    const std::string world_name = world_file ? *world_file : "generated (" + *generate + ")";
    const lm_nav::core::World world =
        world_file ? lm_nav::lab::loadTrialWorld(*world_file) : generatedWorld(*generate, params, seed);

    const lm_nav::lab::TrialResult r = lm_nav::lab::runTrial(world, params, seed, followers);
    // Every output is prepared first and committed together once every check has passed.
    lm_nav::lab::OutputFiles files;
    if (csv)
      files.add(*csv, lm_nav::lab::trialCsvHeader() + "\n" + lm_nav::lab::trialCsvRows(r, "trial"));
    if (trace)
      files.add(*trace, traceCsv(r));
    if (png)
    {
      const size_t slash = world_name.find_last_of('/');
      const std::string name = slash == std::string::npos ? world_name : world_name.substr(slash + 1);
      files.add(*png,
                lm_nav::lab::encodePng(lm_nav::lab::renderTrial(world, r, name + ", seed " + std::to_string(seed))));
    }
    files.commit(summary(world_name, world, params, r));
    return !r.followers.empty() && r.followers.front().success ? 0 : 1;
  }
  catch (const UsageError& e)
  {
    std::cerr << "lm_trial: " << e.what() << "\n(see lm_trial --help)\n";
    return 2;
  }
  catch (const std::exception& e)
  {
    std::cerr << "lm_trial: " << e.what() << "\n";
    return 2;
  }
}
