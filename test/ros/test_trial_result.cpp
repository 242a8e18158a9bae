// A trial's figures survive the TrialResult message both ways, and a message that contradicts
// itself is refused by field.
#include <gtest/gtest.h>

#include "lm_nav/lab/world_io.h"
#include "lm_nav/ros/conversions.h"
#include "lm_nav/ros/trial_result.h"
#include "lm_nav_test/error_of.h"

namespace
{
lm_nav::lab::TrialResult figuresOnly(lm_nav::lab::TrialResult r)
{
  r.scout = lm_nav::core::ScoutRun();
  r.scout_home = lm_nav::core::Episode();
  r.wire = lm_nav::core::WireCost();
  for (auto& f : r.followers)
    f.run = f.home = lm_nav::core::Episode();
  return r;
}

TEST(TrialResultMsg, RoundTripGivesTheSameCsvRows)
{
  const lm_nav::core::World world = lm_nav::lab::loadWorld(LM_NAV_CONFIG_DIR "/worlds/default.yaml");
  lm_nav::core::TrialParams params;
  params.homing = true;
  int found = 0, missed = 0;
  for (uint64_t seed = 1; seed <= 12; ++seed)
  {
    const lm_nav::lab::TrialResult r = figuresOnly(lm_nav::lab::runTrial(world, params, seed));
    (r.scout_found ? found : missed) += 1;
    const lm_nav::TrialResult msg = lm_nav::toMsg(r, {"follower"}, true);
    EXPECT_EQ(msg.csv, lm_nav::lab::trialCsvHeader() + "\n" + lm_nav::lab::trialCsvRows(r, "trial"));
    const lm_nav::lab::TrialResult back = lm_nav::fromMsg(msg);
    EXPECT_EQ(lm_nav::lab::trialCsvRows(back, "k", ",x"), lm_nav::lab::trialCsvRows(r, "k", ",x")) << seed;
    EXPECT_EQ(back.scout_home_run, r.scout_home_run);
    ASSERT_EQ(back.followers.size(), r.followers.size());
    for (size_t k = 0; k < r.followers.size(); ++k)
      EXPECT_EQ(back.followers[k].home_run, r.followers[k].home_run);
  }
  EXPECT_GT(found, 0);
}

TEST(TrialResultMsg, ARouteClassThatContradictsTheStepsIsRefused)
{
  lm_nav::lab::TrialResult r;
  r.scout_found = true;
  r.scout_steps = 10;
  r.route_class = lm_nav::lab::routeClassOf(10);
  lm_nav::TrialResult msg = lm_nav::toMsg(r, {}, true);
  msg.route_class = "long";
  EXPECT_EQ(lm_nav::test::errorOf<lm_nav::MessageError>([&] { lm_nav::fromMsg(msg); }),
            "route_class = 'long': 10 scout steps make a short route");
}
}  // namespace
