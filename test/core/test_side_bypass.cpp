// The side-bypass rule: a record last seen front left or right is bypassed on that side.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "lm_nav/lab/baselines.h"
#include "lm_nav/lab/trial.h"
#include "lm_nav/lab/world_io.h"

namespace
{
using lm_nav::lab::FollowerKind;

const std::string kConfig = LM_NAV_CONFIG_DIR;

lm_nav::core::World defaultWorld()
{
  return lm_nav::lab::loadWorld(kConfig + "/worlds/default.yaml");
}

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
