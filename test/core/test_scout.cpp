#include <gtest/gtest.h>

#include "lm_nav/core/mission_run.h"
#include "lm_nav/core/scout.h"
#include "lm_nav/lab/generator.h"

using lm_nav::core::Action;
using lm_nav::core::Direction;
using lm_nav::core::Observation;

namespace
{
TEST(Scout, ReflexPreemptsWalkAndHandsControlBack)
{
  lm_nav::core::ScoutParams p;
  p.reflex.back_min = p.reflex.back_max = 1;
  p.reflex.turn_min = p.reflex.turn_max = 1;
  p.reflex.fwd_min = p.reflex.fwd_max = 2;
  lm_nav::core::Scout scout(p, lm_nav::core::Rng(1));
  Observation clear, blocked;
  blocked.obstacle_left = true;
  std::string who;
  for (const Observation& o : {clear, clear, blocked, clear, clear, clear, clear})
  {
    scout.step(o);
    who += scout.activeAutomaton() + ":" + scout.activeState() + " ";
  }
  EXPECT_EQ(who.substr(0, 16), "Walk:Run Walk:Ru") << who;
  EXPECT_NE(who.find("Reflex:Back Reflex:TurnRight Reflex:Forward Reflex:T Walk:"), std::string::npos) << who;
  EXPECT_FALSE(scout.done());
}

TEST(Scout, RecordsEverySightingAndPacksOnline)
{
  lm_nav::core::Scout scout(lm_nav::core::ScoutParams(), lm_nav::core::Rng(1));
  auto see = [](int tick, std::vector<std::pair<std::string, Direction>> lms)
  {
    Observation o;
    o.tick = tick;
    for (auto& [c, d] : lms)
    {
      lm_nav::core::SeenObject s;
      s.colour = c;
      s.direction = d;
      s.distance = 10;
      o.landmarks.push_back(s);
    }
    return o;
  };
  scout.step(see(1, {{"a", Direction::FR}}));
  scout.step(see(2, {{"a", Direction::R}, {"b", Direction::F}}));
  scout.step(see(3, {{"b", Direction::FL}}));
  EXPECT_EQ(scout.rawRoute().size(), 4u);
  EXPECT_DOUBLE_EQ(scout.rawRoute()[0].distance, 10.0) << "the raw route keeps the distance";
  const auto packed = scout.packedRoute();
  ASSERT_EQ(packed.size(), 2u);
  EXPECT_EQ(packed.records()[0], (lm_nav::core::RouteRecord{1, Direction::FR, 2, Direction::R, "a"}));
  EXPECT_EQ(packed.records()[1], (lm_nav::core::RouteRecord{2, Direction::F, 3, Direction::FL, "b"}));
  EXPECT_EQ(packed.targetColour(), "food");
}

TEST(Scout, TargetInViewHandsOverToEndOfPathAndStopsWithinReach)
{
  lm_nav::core::Scout scout(lm_nav::core::ScoutParams(), lm_nav::core::Rng(1));
  Observation far;
  lm_nav::core::SeenObject food;
  food.colour = "food";
  food.direction = Direction::FL;
  food.distance = 9;
  far.objects.push_back(food);
  EXPECT_EQ(scout.step(far), Action::GoLeft);
  EXPECT_EQ(scout.activeAutomaton(), "EndOfPath");
  far.objects[0].direction = Direction::F;
  EXPECT_EQ(scout.step(far), Action::GoFwd);
  far.objects[0].distance = 2;
  far.obstacle_left = true;  // arriving wins over Reflex
  EXPECT_EQ(scout.step(far), Action::Stop);
  EXPECT_TRUE(scout.done());
}

TEST(Scout, FindsTheTargetOnSeededWorldsAndPacksItsOwnRawRoute)
{
  int found = 0;
  for (uint64_t seed = 1; seed <= 10; ++seed)
  {
    lm_nav::lab::GeneratorParams gp;
    gp.obstacles = seed % 2 == 0;
    gp.layout = seed % 3 == 0 ? lm_nav::lab::LandmarkLayout::Irregular : lm_nav::lab::LandmarkLayout::Regular;
    lm_nav::core::Rng rng(seed);
    const lm_nav::core::World world = lm_nav::lab::generateWorld(gp, rng);
    const lm_nav::core::ScoutRun run = lm_nav::core::runScout(world, lm_nav::core::TrialParams(), seed);
    found += run.found;
    EXPECT_EQ(run.packed.records(), lm_nav::core::pack(run.raw).records()) << "seed " << seed;
    EXPECT_EQ(run.trajectory.size(), static_cast<size_t>(run.steps) + 1);
    EXPECT_EQ(run.trace.size(), static_cast<size_t>(run.steps) + 1);
    EXPECT_LE(run.steps, 1000);
    if (run.found)
    {
      EXPECT_EQ(run.trace.back().automaton, "EndOfPath");
      EXPECT_EQ(run.trace.back().action, Action::Stop);
      EXPECT_LT(run.packed.size(), run.raw.size());
    }
    // The scout never moves through a blocked cell.
    for (const auto& pose : run.trajectory)
      ASSERT_TRUE(world.isFree(lm_nav::core::World::cellOf(pose.x, pose.y)));
  }
  EXPECT_GE(found, 7);
}

TEST(Scout, SameSeedSameRun)
{
  lm_nav::lab::GeneratorParams gp;
  gp.obstacles = true;
  lm_nav::core::Rng rng(21);
  const lm_nav::core::World world = lm_nav::lab::generateWorld(gp, rng);
  const auto a = lm_nav::core::runScout(world, lm_nav::core::TrialParams(), 5);
  const auto b = lm_nav::core::runScout(world, lm_nav::core::TrialParams(), 5);
  const auto c = lm_nav::core::runScout(world, lm_nav::core::TrialParams(), 6);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.packed.records(), b.packed.records());
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (size_t i = 0; i < a.trajectory.size(); ++i)
    ASSERT_EQ(a.trajectory[i].x, b.trajectory[i].x);
  EXPECT_TRUE(a.steps != c.steps || !(a.packed.records() == c.packed.records()));
}

TEST(Scout, TimesOutWhenTheTargetCannotBeSeen)
{
  // A target walled in on every side is never in view.
  lm_nav::core::World w(30, 30, lm_nav::core::Topology::Bounded);
  w.setHome(lm_nav::core::Home{{2, 2}, 90.0, "nest"});
  w.setObstacleBlocks({{20, 20, 5, 1}, {20, 24, 5, 1}, {20, 21, 1, 3}, {24, 21, 1, 3}});
  w.addLandmark({{10, 10}, "a", {}});
  w.setTarget({"food", {22, 22}});
  lm_nav::core::TrialParams params;
  params.max_ticks = 300;
  const auto run = lm_nav::core::runScout(w, params, 1);
  EXPECT_FALSE(run.found);
  EXPECT_EQ(run.steps, 300);
  EXPECT_EQ(run.trajectory.size(), 301u);
}
}  // namespace
