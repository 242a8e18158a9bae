#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>

#include "../error_of.h"
#include "lm_nav/core/mission_run.h"
#include "lm_nav/lab/baselines.h"
#include "lm_nav/lab/experiment.h"
#include "lm_nav/lab/generator.h"
#include "lm_nav/lab/presets.h"
#include "lm_nav/lab/studies.h"
#include "lm_nav/lab/trial.h"
#include "lm_nav/lab/world_io.h"

namespace
{
using lm_nav::lab::FollowerKind;

const std::string kConfig = LM_NAV_CONFIG_DIR;
const std::string kFixtures = LM_NAV_TEST_FIXTURES;

lm_nav::core::World defaultWorld()
{
  return lm_nav::lab::loadWorld(kConfig + "/worlds/default.yaml");
}

TEST(Baselines, ReplayWithoutSlipRetracesTheScoutExactly)
{
  const lm_nav::core::World w = defaultWorld();
  int checked = 0;
  for (uint64_t seed = 1; seed <= 6; ++seed)
  {
    const auto r = lm_nav::lab::runTrial(w, lm_nav::core::TrialParams(), seed, {FollowerKind::Replay});
    if (!r.scout_found)
      continue;
    ++checked;
    const auto& f = r.followers.at(0);
    EXPECT_TRUE(f.success) << "seed " << seed;
    EXPECT_EQ(f.steps, r.scout_steps) << "seed " << seed;
    ASSERT_EQ(f.run.trajectory.size(), r.scout.trajectory.size());
    for (size_t i = 0; i < f.run.trajectory.size(); ++i)
    {
      ASSERT_EQ(f.run.trajectory[i].x, r.scout.trajectory[i].x) << "seed " << seed << " step " << i;
      ASSERT_EQ(f.run.trajectory[i].y, r.scout.trajectory[i].y) << "seed " << seed << " step " << i;
      ASSERT_EQ(f.run.trajectory[i].heading_deg, r.scout.trajectory[i].heading_deg);
    }
  }
  EXPECT_GE(checked, 3);
}

TEST(Baselines, ReplayDriftsWithSlipWhileTheScoutIsUnchangedInKind)
{
  const lm_nav::core::World w = defaultWorld();
  lm_nav::core::TrialParams p;
  p.sim.slip = 0.1;
  int drifted = 0, found = 0;
  for (uint64_t seed = 1; seed <= 8; ++seed)
  {
    const auto r = lm_nav::lab::runTrial(w, p, seed, {FollowerKind::Replay});
    if (!r.scout_found)
      continue;
    ++found;
    const auto& t = r.followers.at(0).run.trajectory;
    drifted += t.size() != r.scout.trajectory.size() || t.back().x != r.scout.trajectory.back().x ||
               t.back().y != r.scout.trajectory.back().y;
  }
  ASSERT_GE(found, 3);
  EXPECT_EQ(drifted, found) << "open-loop replay cannot undo a slip";
}

TEST(Baselines, EveryFollowerIsIndependentOfTheOthers)
{
  const lm_nav::core::World w = defaultWorld();
  const auto all =
      lm_nav::lab::runTrial(w, lm_nav::core::TrialParams(), 3,
                            {FollowerKind::Route, FollowerKind::None, FollowerKind::Walk, FollowerKind::Replay});
  for (FollowerKind k : {FollowerKind::Route, FollowerKind::None, FollowerKind::Walk, FollowerKind::Replay})
  {
    const auto one = lm_nav::lab::runTrial(w, lm_nav::core::TrialParams(), 3, {k});
    ASSERT_NE(all.follower(k), nullptr);
    EXPECT_EQ(all.follower(k)->steps, one.followers.at(0).steps) << toString(k);
    EXPECT_EQ(all.follower(k)->success, one.followers.at(0).success) << toString(k);
  }
  // The empty-route follower searches; the walker is a second scout of its own.
  EXPECT_GT(all.follower(FollowerKind::None)->lost_ticks, 0);
  EXPECT_EQ(all.follower(FollowerKind::Walk)->run.trace.front().automaton, "Walk");
  EXPECT_FALSE(all.follower(FollowerKind::None)->home_run) << "a baseline has no route to home by";
}

TEST(Baselines, SuccessInRemainingUsesWhatTheScoutLeft)
{
  const lm_nav::core::World w = defaultWorld();
  for (uint64_t seed = 1; seed <= 10; ++seed)
  {
    const auto r = lm_nav::lab::runTrial(w, lm_nav::core::TrialParams(), seed);
    for (const auto& f : r.followers)
      EXPECT_EQ(f.success_in_remaining, f.success && f.steps <= 1000 - r.scout_steps) << seed;
  }
}

TEST(Baselines, FollowerListsAreCheckedByName)
{
  EXPECT_EQ(lm_nav::lab::parseFollowerKinds("route,replay"),
            (std::vector<FollowerKind>{FollowerKind::Route, FollowerKind::Replay}));
  auto error = [](const std::string& s)
  { return lm_nav::test::errorOf<std::invalid_argument>([&] { lm_nav::lab::parseFollowerKinds(s); }); };
  EXPECT_EQ(error("route,ghost"), "unknown follower 'ghost' (expected route, none, walk or replay)");
  EXPECT_EQ(error("none,none"), "follower 'none' is listed twice");
  EXPECT_EQ(error(""), "unknown follower '' (expected route, none, walk or replay)");
}

TEST(Slip, AMoveThatSlipsDoesNotHappenAndTheRobotIsNotTold)
{
  lm_nav::core::World w(20, 20, lm_nav::core::Topology::Bounded);
  w.setHome(lm_nav::core::Home{{10, 10}, 90.0, "nest"});
  lm_nav::core::SimParams sp;
  sp.slip = 1.0;
  lm_nav::core::Simulator sim(w, sp, lm_nav::core::Rng(1));
  const int id = sim.addRobot(lm_nav::core::poseAt({10, 10}, 90.0));
  sim.apply(id, lm_nav::core::Action::GoFwd);
  EXPECT_EQ(sim.pose(id).y, 10.5);
  EXPECT_FALSE(sim.observe(id).bump);
  std::set<double> headings;
  for (int i = 0; i < 40; ++i)
  {
    const double before = sim.pose(id).heading_deg;
    sim.apply(id, lm_nav::core::Action::GoLeft);
    double turned = sim.pose(id).heading_deg - before;
    turned = std::fmod(turned + 360.0, 360.0);
    headings.insert(turned);
  }
  EXPECT_EQ(headings, (std::set<double>{0.0, 90.0})) << "a slipped turn is 0 or 2 steps of 45 degrees";
  sp.slip = 1.5;
  EXPECT_EQ(lm_nav::test::errorOf<std::invalid_argument>([&] { sp.validate(); }),
            "parameter 'slip' = 1.500000: must be in [0, 1]");
}

TEST(Follower, SpentMarkingDecidesWhetherAReachedMoveToStartsAgain)
{
  lm_nav::core::World w(40, 60, lm_nav::core::Topology::Bounded);
  w.setHome(lm_nav::core::Home{{20, 5}, 90.0, "nest"});
  w.addLandmark({{27, 22}, "C", {}});
  w.setTarget({"food", {20, 55}});
  const lm_nav::core::PackedRoute route({{1, lm_nav::core::Direction::FR, 15, lm_nav::core::Direction::F, "C"}},
                                        "food");
  for (const bool spent : {true, false})
  {
    lm_nav::core::TrialParams p;
    p.follower.spent = spent;
    p.follower.backtrack_after = 0;  // backtracking acts on a spent record again, by design
    const auto e = lm_nav::core::runFollower(w, p,
                                             {route.plan(lm_nav::core::FrontSides::Bypass), "food", w.target()->cell,
                                              lm_nav::core::poseAt(w.home().cell, 90.0), 300, 2});
    size_t t = 0;
    while (t < e.trace.size() && !(e.trace[t].automaton == "MoveTo" && e.trace[t].state == "T"))
      ++t;
    ASSERT_LT(t + 1, e.trace.size()) << "MoveTo never reached C";
    // The tick after: a spent record is not acted on, so the robot searches; otherwise MoveTo
    // starts again on the same record, still in view.
    size_t again = 0;
    for (size_t k = t + 1; k < e.trace.size(); ++k)
      again += e.trace[k].automaton == "MoveTo";
    if (spent)
      EXPECT_EQ(again, 0u);
    else
      EXPECT_GT(again, 0u);
  }
}

TEST(Follower, ThePapersPlainCircleStaysInASmallBox)
{
  // around_growth = 0: AroundL/AroundR on the spot; with no landmark in view the follower circles
  // within a few cells of where it started, for the whole budget.
  lm_nav::core::World w(60, 60, lm_nav::core::Topology::Bounded);
  w.setHome(lm_nav::core::Home{{30, 30}, 90.0, "nest"});
  w.setTarget({"food", {55, 55}});
  lm_nav::core::TrialParams p;
  p.follower.behaviours.around_growth = 0;
  const auto e = lm_nav::core::runFollower(
      w, p, {{}, "food", w.target()->cell, lm_nav::core::poseAt(w.home().cell, 90.0), 400, 1});
  EXPECT_FALSE(e.done);
  EXPECT_EQ(e.steps, 400);
  EXPECT_EQ(e.search_ticks, 401) << "every tick, the last observation included, is a search";
  for (const auto& pose : e.trajectory)
    EXPECT_LT(std::hypot(pose.x - 30.5, pose.y - 30.5), 6.0);
  p.follower.behaviours.around_growth = 3;
  const auto spiral = lm_nav::core::runFollower(
      w, p, {{}, "food", w.target()->cell, lm_nav::core::poseAt(w.home().cell, 90.0), 400, 1});
  double far = 0;
  for (const auto& pose : spiral.trajectory)
    far = std::max(far, std::hypot(pose.x - 30.5, pose.y - 30.5));
  EXPECT_GT(far, 10.0) << "the spiral widens";
}

TEST(Presets, ThePapersPresetIsTheReadingDocReproductionGives)
{
  lm_nav::core::TrialParams p;
  lm_nav::lab::applyParamFile(p, lm_nav::lab::presetPath("paper", kConfig));
  // Where the paper is silent, the readings Table 3 allows (doc/reproduction.md): never a robot
  // stopped by a reached landmark or circling on the spot for ever, the full budget.
  EXPECT_TRUE(p.full_budget);
  EXPECT_TRUE(p.follower.spent) << "MoveTo's end releases its record";
  EXPECT_EQ(p.follower.behaviours.around, lm_nav::core::AroundShape::Spiral);
  EXPECT_GT(p.follower.behaviours.around_growth, 0) << "a widening circle";
  EXPECT_FALSE(p.follower.search_last_side) << "AroundL or AroundR at random";
  // Sight by distance alone, in the sensors (and, through useSensors, the generator).
  EXPECT_FALSE(p.sim.sensors.occlusion);
  lm_nav::lab::GeneratorParams gp;
  lm_nav::lab::useSensors(gp, p.sim.sensors);
  EXPECT_FALSE(gp.occlusion);
  // Table 2 as written, the paper's look-ahead, none of lm_nav's follower rules.
  EXPECT_FALSE(p.follower.side_bypass);
  EXPECT_EQ(p.follower.max_skip, -1);
  EXPECT_FALSE(p.follower.bypass_final_arc);
  EXPECT_TRUE(lm_nav::lab::ablationRules(p).empty()) << "no rule beyond the paper is in use";
  EXPECT_EQ(p.follower.cappedReflex().turn_max, p.scout.reflex.turn_max) << "one Reflex for both robots";
  EXPECT_EQ(p.follower.cappedReflex().back_max, p.scout.reflex.back_max);
  lm_nav::core::TrialParams q;
  lm_nav::lab::applyParamFile(q, lm_nav::lab::presetPath("lm_nav", kConfig));
  EXPECT_EQ(lm_nav::core::trialParamSpec(q), lm_nav::core::trialParamSpec(lm_nav::core::TrialParams()))
      << "the lm_nav preset is the defaults";
  EXPECT_TRUE(q.sim.sensors.occlusion);
  EXPECT_EQ(lm_nav::lab::presetNames(kConfig), (std::vector<std::string>{"lm_nav", "paper"}));
}

TEST(Presets, AnExperimentsWorldsAreCoveredForItsSensors)
{
  // occlusion=no in the trial makes the generator's coverage test by distance alone too: the
  // batch's worlds are the ones generateWorld gives with occlusion off, not on.
  lm_nav::lab::ExperimentParams ep;
  ep.trials_per_kind = 1;
  ep.kinds = {lm_nav::lab::WorldKind{true, lm_nav::lab::LandmarkLayout::Irregular, {}}};
  ep.trial.sim.sensors.occlusion = false;
  const auto t = lm_nav::lab::experimentTrial(ep, 0, nullptr);
  lm_nav::lab::GeneratorParams gp;
  gp.obstacles = true;
  gp.layout = lm_nav::lab::LandmarkLayout::Irregular;
  gp.topology = t.topology;
  gp.occlusion = false;
  lm_nav::core::Rng rng(t.seed);
  EXPECT_EQ(lm_nav::lab::worldToYaml(*t.world), lm_nav::lab::worldToYaml(lm_nav::lab::generateWorld(gp, rng)));
  gp.occlusion = true;
  lm_nav::core::Rng rng2(t.seed);
  EXPECT_NE(lm_nav::lab::worldToYaml(*t.world), lm_nav::lab::worldToYaml(lm_nav::lab::generateWorld(gp, rng2)))
      << "with line of sight the generator adds landmarks for coverage";
}

TEST(Presets, EachBadFileIsRefusedNamingTheFileAndField)
{
  const std::string dir = kFixtures + "/presets/invalid/";
  auto error = [](const std::string& path)
  {
    lm_nav::core::TrialParams p;
    return lm_nav::test::errorOf<std::runtime_error>([&] { lm_nav::lab::applyParamFile(p, path); });
  };
  EXPECT_EQ(error(dir + "unknown_key.yaml"),
            dir + "unknown_key.yaml: field 'no_such_parameter': unknown trial parameter 'no_such_parameter'");
  EXPECT_EQ(error(dir + "bad_value.yaml"),
            dir + "bad_value.yaml: field 'spent': parameter 'spent' = 'perhaps': expected yes or no");
  EXPECT_EQ(error(dir + "repeated_key.yaml"), dir + "repeated_key.yaml: field 'slip': given twice");
  EXPECT_EQ(error(dir + "not_a_scalar.yaml"),
            dir + "not_a_scalar.yaml: field 'reflex_fwd_max': expected a single value");
  EXPECT_EQ(error(dir + "missing.yaml"), dir + "missing.yaml: cannot open the file");
}

TEST(Sweeps, ValuesGoToTheirParameters)
{
  lm_nav::lab::ExperimentParams p;
  auto q = lm_nav::lab::withSweepValue(p, "slip", "0.2");
  EXPECT_DOUBLE_EQ(q.trial.sim.slip, 0.2);
  q = lm_nav::lab::withSweepValue(p, "obstacle_density", "0.025");
  EXPECT_DOUBLE_EQ(q.world.obstacle_density, 0.025);
  q = lm_nav::lab::withSweepValue(p, "target_distance", "80-95");
  EXPECT_DOUBLE_EQ(q.world.target_min_distance, 80);
  EXPECT_DOUBLE_EQ(q.world.target_max_distance, 95);
  EXPECT_EQ(q.topology, lm_nav::lab::TopologyMix::Bounded);
  q = lm_nav::lab::withSweepValue(p, "view_range", "10");
  EXPECT_EQ(q.world.spacing, 10) << "a denser lattice for a shorter view";
  const auto [key, values] = lm_nav::lab::parseSweep("view_range=10,15,20");
  EXPECT_EQ(key, "view_range");
  EXPECT_EQ(values, (std::vector<std::string>{"10", "15", "20"}));
  auto error = [&p](const std::string& k, const std::string& v)
  { return lm_nav::test::errorOf<std::invalid_argument>([&] { lm_nav::lab::withSweepValue(p, k, v); }); };
  EXPECT_EQ(error("target_distance", "80"), "sweep 'target_distance' value '80': expected LO-HI, e.g. 20-40");
  EXPECT_EQ(lm_nav::test::errorOf<std::invalid_argument>([] { lm_nav::lab::parseSweep("slip"); }),
            "sweep 'slip': expected KEY=V1,V2,...");
  EXPECT_EQ(lm_nav::test::errorOf<std::invalid_argument>([] { lm_nav::lab::parseSweep("slip=0,,1"); }),
            "sweep 'slip=0,,1': an empty value");
}
TEST(Ablation, EachRuleInUseIsRemovedAloneOnTheSameSeeds)
{
  lm_nav::lab::ExperimentParams p;
  p.kinds.resize(1);
  p.trials_per_kind = 3;
  p.first_seed = 7;
  p.followers = {FollowerKind::Route, FollowerKind::None};
  p.trial.follower.target_lookback = 0;  // this rule is not in use: nothing to remove
  std::vector<std::string> named;
  const auto ablation = lm_nav::lab::runAblation(p,
                                                 [&named](const std::string& what)
                                                 {
                                                   named.push_back(what);
                                                   return std::function<void(size_t, size_t)>();
                                                 });
  std::vector<std::string> keys;
  for (const auto& d : ablation)
  {
    keys.push_back(d.key);
    ASSERT_EQ(d.rows.size(), 3u) << d.key;
    EXPECT_EQ(d.rows[0].result.seed, 7u) << "the same seeds";
    EXPECT_EQ(d.rows[0].result.followers.size(), 1u) << "the route follower only";
    for (const auto& rule : lm_nav::lab::followerRules())
    {
      if (rule.key == d.key)
      {
        EXPECT_EQ(d.paper, rule.off);
      }
    }
    EXPECT_NE(d.ours, d.paper) << d.key << " was in use";
  }
  EXPECT_EQ(ablation.front().ours, "30") << "home_walk_cap as the batch had it";
  EXPECT_EQ(ablation.back().ours, "2") << "reflex_turn_cap as the batch had it";
  // search_last_side is off by default, target_lookback switched off above.
  EXPECT_EQ(keys, (std::vector<std::string>{"home_walk_cap", "search_keeps_phase", "wall_follow", "backtrack_after",
                                            "retry_other_side", "side_bypass", "reflex_back_cap", "reflex_turn_cap"}));
  EXPECT_EQ(named.size(), keys.size());
  const auto rows = lm_nav::lab::runExperiment(p);
  const std::string table = lm_nav::lab::ablationTable(rows, ablation, true);
  EXPECT_NE(table.find("| (all rules) |"), std::string::npos);
  EXPECT_NE(table.find("| backtrack to an earlier record | `backtrack_after=0` |"), std::string::npos) << table;
  EXPECT_NE(table.find("| retry search on the other side | `retry_other_side=no` |"), std::string::npos) << table;
  EXPECT_NE(table.find("| bypass FL/FR on their side | `side_bypass=no` |"), std::string::npos) << table;
  EXPECT_NE(table.find("| follower Reflex turn cap | `reflex_turn_cap=0` |"), std::string::npos) << table;
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 3 + 8);
  EXPECT_TRUE(lm_nav::lab::runAblation(p, {}).size() == 8u) << "no progress callback is fine";
  // The bounded cut is off by default (no limit): set, it is removed in turn like any other rule.
  p.trial.follower.max_skip = 5;
  const auto bounded = lm_nav::lab::ablationRules(p.trial);
  ASSERT_EQ(bounded.size(), 9u);
  EXPECT_EQ(bounded.back().key, "max_skip");
  EXPECT_EQ(bounded.back().ours, "5");
  EXPECT_EQ(bounded.back().paper, "-1");
}
}  // namespace

namespace
{
TEST(Follower, HomeWalkGoesStraightUntilTheScoutsFirstSighting)
{
  // The route's first sighting began at step 6: the follower walks 5 ticks straight out of home
  // before anything else, and not at all with the rule off.
  lm_nav::core::World w(40, 60, lm_nav::core::Topology::Bounded);
  w.setHome(lm_nav::core::Home{{20, 5}, 90.0, "nest"});
  w.addLandmark({{20, 40}, "far", {}});
  w.setTarget({"food", {20, 55}});
  const lm_nav::core::PackedRoute route({{6, lm_nav::core::Direction::F, 30, lm_nav::core::Direction::F, "far"}},
                                        "food");
  for (const int cap : {30, 3, 0})
  {
    lm_nav::core::TrialParams p;
    p.follower.home_walk_cap = cap;
    p.sim.sensors.view_range = 10;  // "far" is out of view from home
    const auto e = lm_nav::core::runFollower(w, p,
                                             {route.plan(lm_nav::core::FrontSides::Bypass), "food", w.target()->cell,
                                              lm_nav::core::poseAt(w.home().cell, 90.0), 10, 1});
    const size_t walked = static_cast<size_t>(std::min(cap, 5));
    for (size_t i = 0; i < walked; ++i)
    {
      EXPECT_EQ(e.trace[i].automaton, "HomeWalk") << "cap " << cap << " tick " << i;
      EXPECT_EQ(e.trace[i].action, lm_nav::core::Action::GoFwd);
    }
    EXPECT_NE(e.trace[walked].automaton, "HomeWalk") << "cap " << cap;
    EXPECT_DOUBLE_EQ(e.trajectory[walked].y, 5.5 + static_cast<double>(walked));
  }
}

TEST(Follower, TheSpiralKeepsWideningWhileTheFollowerReturnsToTheSameRecord)
{
  // A follower that keeps coming back to one bypassed landmark: with the phase kept, its search
  // reaches farther than with every return restarting the smallest circle.
  lm_nav::core::World w(80, 80, lm_nav::core::Topology::Bounded);
  w.setHome(lm_nav::core::Home{{40, 30}, 90.0, "nest"});
  w.addLandmark({{40, 40}, "X", {}});
  w.setTarget({"food", {75, 75}});
  const lm_nav::core::PackedRoute route({{1, lm_nav::core::Direction::F, 20, lm_nav::core::Direction::R, "X"}}, "food");
  double reach[2] = {0, 0};
  for (const bool keep : {false, true})
  {
    lm_nav::core::TrialParams p;
    p.follower.search_keeps_phase = keep;
    p.sim.sensors.view_range = 12;
    const auto e = lm_nav::core::runFollower(w, p,
                                             {route.plan(lm_nav::core::FrontSides::Bypass), "food", w.target()->cell,
                                              lm_nav::core::poseAt(w.home().cell, 90.0), 600, 2});
    for (const auto& pose : e.trajectory)
      reach[keep] = std::max(reach[keep], std::hypot(pose.x - 40.5, pose.y - 40.5));
  }
  EXPECT_GT(reach[1], reach[0] + 3.0) << "kept " << reach[1] << ", restarted " << reach[0];
}
TEST(Follower, BacktrackActsOnASpentRecordAgainOnlyAfterTheLostTicks)
{
  // Record 0 ("a") and record 1 ("b") are both in view from home: the follower acts on "b" (the
  // later one), reaches it (spent) and is lost, with nothing later on the route. Only backtracking
  // acts on a record at or before "b" again, and not before backtrack_after ticks since.
  lm_nav::core::World w(40, 60, lm_nav::core::Topology::Bounded);
  w.setHome(lm_nav::core::Home{{20, 5}, 90.0, "nest"});
  w.addLandmark({{12, 8}, "a", {}});
  w.addLandmark({{20, 14}, "b", {}});
  w.setTarget({"food", {35, 55}});
  const lm_nav::core::PackedRoute route({{1, lm_nav::core::Direction::FL, 2, lm_nav::core::Direction::FL, "a"},
                                         {3, lm_nav::core::Direction::F, 10, lm_nav::core::Direction::F, "b"}},
                                        "food");
  for (const int after : {0, 20, 60, 100000})
  {
    lm_nav::core::TrialParams p;
    p.follower.backtrack_after = after;
    const auto e = lm_nav::core::runFollower(w, p,
                                             {route.plan(lm_nav::core::FrontSides::Bypass), "food", w.target()->cell,
                                              lm_nav::core::poseAt(w.home().cell, 90.0), 300, 3});
    size_t reached = 0;
    while (reached < e.trace.size() && !(e.trace[reached].automaton == "MoveTo" && e.trace[reached].state == "T"))
      ++reached;
    ASSERT_LT(reached, e.trace.size()) << "after " << after << ": MoveTo never reached b";
    ASSERT_EQ(e.trace[reached].current_point, 1) << "the later record first";
    size_t again = reached + 1;
    while (again < e.trace.size() && e.trace[again].automaton != "MoveTo")
      ++again;
    if (after == 0 || after == 100000)
      EXPECT_EQ(again, e.trace.size()) << "after " << after << ": never acted on again";
    else
    {
      ASSERT_LT(again, e.trace.size()) << "after " << after << ": acted on again";
      EXPECT_GE(again - reached, static_cast<size_t>(after)) << "not before the lost ticks";
      EXPECT_LE(e.trace[again].current_point, 1);
    }
  }
}

TEST(Follower, WallFollowingGetsRoundAWallBetweenItAndASeenTarget)
{
  // The target is in view straight ahead beyond a wide wall (no occlusion, so it stays seen).
  // Following the wall takes the follower round its end; Reflex alone only bounces off it.
  lm_nav::core::World w(60, 60, lm_nav::core::Topology::Bounded);
  w.setHome(lm_nav::core::Home{{30, 5}, 90.0, "nest"});
  w.setObstacleBlocks({{18, 15, 25, 1}});
  w.setTarget({"food", {30, 28}});
  int steps[3] = {0, 0, 0};
  bool followed[3] = {false, false, false};
  const int limits[3] = {0, 1, 200};
  for (int i = 0; i < 3; ++i)
  {
    lm_nav::core::TrialParams p;
    p.sim.sensors.occlusion = false;
    p.sim.sensors.view_range = 30;
    p.follower.wall_follow = limits[i];
    const auto e = lm_nav::core::runFollower(
        w, p, {{}, "food", w.target()->cell, lm_nav::core::poseAt(w.home().cell, 90.0), 400, 5});
    steps[i] = e.done ? e.steps : 100000;
    for (const auto& t : e.trace)
      followed[i] = followed[i] || t.automaton.rfind("WallFollow", 0) == 0;
  }
  EXPECT_FALSE(followed[0]) << "off: Reflex only";
  EXPECT_TRUE(followed[1]);
  EXPECT_TRUE(followed[2]);
  EXPECT_LT(steps[2], 120) << "round a 25-cell wall by following it";
  EXPECT_LT(steps[2], steps[0]) << "Reflex alone: " << steps[0];
}

TEST(Follower, NewRuleParametersAreChecked)
{
  using lm_nav::test::errorOf;
  lm_nav::core::FollowerParams p;
  p.backtrack_after = -1;
  EXPECT_EQ(errorOf<std::invalid_argument>([&] { p.validate(); }), "parameter 'backtrack_after' = -1: must be >= 0");
  p = lm_nav::core::FollowerParams();
  p.wall_follow = -1;
  EXPECT_EQ(errorOf<std::invalid_argument>([&] { p.validate(); }), "parameter 'wall_follow' = -1: must be >= 0");
  p = lm_nav::core::FollowerParams();
  p.wall_hug = 0;
  EXPECT_EQ(errorOf<std::invalid_argument>([&] { p.validate(); }), "parameter 'wall_hug' = 0: must be >= 1");
}
}  // namespace

namespace
{
/// Every tick a route behaviour drove, what the record it acted on ends with, as "automaton:dir".
std::set<std::string> actedOn(const lm_nav::lab::TrialResult& r, lm_nav::core::FrontSides sides)
{
  std::set<std::string> seen;
  const auto plan = r.scout.packed.plan(sides);
  for (const auto& t : r.follower(FollowerKind::Route)->run.trace)
  {
    if (t.automaton != "MoveTo" && t.automaton != "BypassLeft" && t.automaton != "BypassRight")
      continue;
    const auto& record = r.scout.packed.records().at(plan.at(static_cast<size_t>(t.current_point)).record);
    seen.insert(t.automaton + ":" + lm_nav::core::toString(record.last_dir));
  }
  return seen;
}

TEST(SideBypass, ARecordLastSeenFrontLeftOrRightIsBypassedOnThatSide)
{
  const lm_nav::core::World w = defaultWorld();
  std::set<std::string> on, off;
  for (uint64_t seed = 1; seed <= 12; ++seed)
  {
    lm_nav::core::TrialParams p;
    p.homing = false;
    ASSERT_TRUE(p.follower.side_bypass) << "lm_nav's default";
    const auto with = lm_nav::lab::runTrial(w, p, seed);
    p.follower.side_bypass = false;
    const auto without = lm_nav::lab::runTrial(w, p, seed);
    if (!with.scout_found)
      continue;
    for (const std::string& s : actedOn(with, lm_nav::core::FrontSides::Bypass))
      on.insert(s);
    for (const std::string& s : actedOn(without, lm_nav::core::FrontSides::MoveTo))
      off.insert(s);
  }
  // A landmark last seen F is rare (with 45-degree turns it leaves the view ahead only when hidden
  // or left behind by a step back): MoveTo:F may or may not show in these runs.
  on.erase("MoveTo:F");
  off.erase("MoveTo:F");
  EXPECT_EQ(on, (std::set<std::string>{"BypassLeft:FR", "BypassLeft:R", "BypassRight:FL", "BypassRight:L"}))
      << "each side rule seen, none other";
  EXPECT_EQ(off, (std::set<std::string>{"BypassLeft:R", "BypassRight:L", "MoveTo:FL", "MoveTo:FR"}))
      << "the paper's Table 2";
}
}  // namespace

namespace
{
TEST(ReportText, SuccessOfAGroupAndTheRowsOfAReport)
{
  lm_nav::lab::GroupStats s;
  EXPECT_EQ(lm_nav::lab::successText(s), "-") << "a group without a route has no success to print";
  s.trials = 10;
  s.failure_pct.mean = 10.0;
  s.failure_pct.ci95 = 2.54;
  EXPECT_EQ(lm_nav::lab::successText(s), "90.0 +- 2.5");
  EXPECT_EQ(lm_nav::lab::successText(s, "±"), "90.0 ± 2.5");
  const std::vector<lm_nav::lab::WorldKind> kinds(2);
  const auto rows = lm_nav::lab::kindsThenAll(kinds);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0], &kinds[0]);
  EXPECT_EQ(rows[1], &kinds[1]);
  EXPECT_EQ(rows[2], nullptr) << "all kinds together, last";
  EXPECT_EQ(lm_nav::lab::kindsThenAll({}), std::vector<const lm_nav::lab::WorldKind*>{nullptr});
}
}  // namespace
