// The baseline followers (none, walk, replay) beside the route follower, on the same trials.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "lm_nav/lab/baselines.h"
#include "lm_nav/lab/trial.h"
#include "lm_nav/lab/world_io.h"
#include "lm_nav_test/error_of.h"

namespace
{
using lm_nav::lab::FollowerKind;

const std::string kConfig = LM_NAV_CONFIG_DIR;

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
}  // namespace
