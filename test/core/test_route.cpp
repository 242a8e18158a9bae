#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "lm_nav/core/route.h"
#include "lm_nav/lab/route_io.h"
#include "lm_nav_test/error_of.h"

using lm_nav::core::Direction;
using lm_nav::core::RouteBehaviour;
using lm_nav::core::RouteRecord;

namespace
{
const std::string kFixtures = LM_NAV_TEST_FIXTURES;

lm_nav::core::PackedRoute packText(const std::string& text)
{
  std::istringstream in(text);
  return lm_nav::core::pack(lm_nav::lab::readRawTriples(in));
}

TEST(Packing, PaperWorkedExample)
{
  std::ifstream in(kFixtures + "/routes/paper_example.csv");
  ASSERT_TRUE(in.good());
  const auto raw = lm_nav::lab::readRawTriples(in);
  ASSERT_EQ(raw.size(), 16u);
  const lm_nav::core::PackedRoute r = lm_nav::core::pack(raw);
  const std::vector<RouteRecord> expected{{2, Direction::FL, 3, Direction::L, "yellow"},
                                          {1, Direction::FR, 7, Direction::R, "green"},
                                          {5, Direction::FL, 8, Direction::L, "red"},
                                          {7, Direction::F, 9, Direction::F, "blue"}};
  EXPECT_EQ(r.records(), expected);
}

TEST(Packing, ResightingAfterAGapStartsANewRecord)
{
  const auto r = packText("1,R,a\n2,R,a\n4,L,a\n5,L,a\n");
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r.records()[0], (RouteRecord{1, Direction::R, 2, Direction::R, "a"}));
  EXPECT_EQ(r.records()[1], (RouteRecord{4, Direction::L, 5, Direction::L, "a"}));
  // The same colour in two records gives two plan steps, told apart by index.
  const auto plan = r.plan(lm_nav::core::FrontSides::MoveTo);
  ASSERT_EQ(plan.size(), 2u);
  EXPECT_EQ(plan[0].record, 0u);
  EXPECT_EQ(plan[1].record, 1u);
  EXPECT_EQ(plan[0].behaviour, RouteBehaviour::BypassLeft);
  EXPECT_EQ(plan[1].behaviour, RouteBehaviour::BypassRight);
}

TEST(Packing, SeveralLandmarksInOneStep)
{
  const auto r = packText("3,R,a\n3,F,b\n3,L,c\n");
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r.records()[0].colour, "a");
  EXPECT_EQ(r.records()[1].colour, "b");
  EXPECT_EQ(r.records()[2].colour, "c");
  for (const auto& rec : r.records())
  {
    EXPECT_EQ(rec.first_step, 3);
    EXPECT_EQ(rec.last_step, 3);
  }
}

TEST(Packing, TiesInLastStepKeepRecordingOrder)
{
  // b is recorded before a (first seen at 1 vs 2) and both vanish after step 4; c vanishes first.
  const auto r = packText("1,F,b\n2,F,b\n2,R,a\n2,L,c\n3,F,b\n3,R,a\n4,FL,b\n4,FR,a\n");
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r.records()[0].colour, "c");
  EXPECT_EQ(r.records()[1].colour, "b");
  EXPECT_EQ(r.records()[2].colour, "a");
  EXPECT_EQ(r.records()[1].last_dir, Direction::FL);
  EXPECT_EQ(r.records()[2].first_dir, Direction::R);
  EXPECT_EQ(r.records()[2].last_dir, Direction::FR);
}

TEST(Packing, SingleStepEmptyAndNeverSeen)
{
  const auto one = packText("0,F,x\n");
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one.records()[0], (RouteRecord{0, Direction::F, 0, Direction::F, "x"}));
  EXPECT_TRUE(packText("").empty());
  EXPECT_TRUE(packText("# nothing\n\nstep,direction,colour\n").empty());
  lm_nav::core::RoutePacker p;  // a route that never sees a landmark
  EXPECT_EQ(p.rawCount(), 0u);
  EXPECT_TRUE(p.packed().empty());
  for (auto sides : {lm_nav::core::FrontSides::MoveTo, lm_nav::core::FrontSides::Bypass})
  {
    EXPECT_TRUE(p.packed().plan(sides).empty());
    EXPECT_TRUE(p.packed().reversedPlan(sides).empty());
  }
}

TEST(Packing, OnlineRefusesStepsGoingBackwards)
{
  lm_nav::core::RoutePacker p;
  p.add(5, Direction::F, "a");
  EXPECT_THROW(p.add(4, Direction::F, "a"), std::invalid_argument);
  p.add(5, Direction::R, "a");  // the same colour twice in a step continues the sighting
  ASSERT_EQ(p.records().size(), 1u);
  EXPECT_EQ(p.records()[0].last_dir, Direction::R);
}

TEST(Packing, HugeRouteStaysLinear)
{
  // 10^6 triples over 10 landmarks that come and go: the record count follows the sightings.
  lm_nav::core::RoutePacker p;
  const int steps = 100000;
  for (int s = 0; s < steps; ++s)
  {
    for (int k = 0; k < 10; ++k)
    {
      if ((s / (k + 5)) % 2 == 0)
        p.add(s, Direction::F, "lm" + std::to_string(k));
    }
  }
  size_t expected = 0;
  for (int k = 0; k < 10; ++k)
  {
    // Visible in the even-numbered blocks of k + 5 steps: one record per block that starts in range.
    const int blocks = (steps + k + 4) / (k + 5);
    expected += static_cast<size_t>((blocks + 1) / 2);
  }
  EXPECT_EQ(p.records().size(), expected);
  const auto packed = p.packed();
  for (size_t i = 1; i < packed.size(); ++i)
    ASSERT_LE(packed.records()[i - 1].last_step, packed.records()[i].last_step);
}

TEST(Table2, BehaviourOfTheLastDirection)
{
  using lm_nav::core::FrontSides;
  for (FrontSides sides : {FrontSides::MoveTo, FrontSides::Bypass})
  {
    EXPECT_EQ(lm_nav::core::behaviourFor(Direction::R, sides), RouteBehaviour::BypassLeft);
    EXPECT_EQ(lm_nav::core::behaviourFor(Direction::L, sides), RouteBehaviour::BypassRight);
    EXPECT_EQ(lm_nav::core::behaviourFor(Direction::F, sides), RouteBehaviour::MoveTo);
  }
  // The paper's Table 2: FR and FL are MoveTo.
  EXPECT_EQ(lm_nav::core::behaviourFor(Direction::FR, FrontSides::MoveTo), RouteBehaviour::MoveTo);
  EXPECT_EQ(lm_nav::core::behaviourFor(Direction::FL, FrontSides::MoveTo), RouteBehaviour::MoveTo);
  // side_bypass: bypassed on the side over which the landmark left the view.
  EXPECT_EQ(lm_nav::core::behaviourFor(Direction::FR, FrontSides::Bypass), RouteBehaviour::BypassLeft);
  EXPECT_EQ(lm_nav::core::behaviourFor(Direction::FL, FrontSides::Bypass), RouteBehaviour::BypassRight);
}

TEST(Table2, TheBandEdgesOfTheLastDirectionDecideTheBehaviour)
{
  // A landmark last seen at 22 degrees is R, at 23 FR, at 67 FR, at 68 F (method section 3).
  using lm_nav::core::FrontSides;
  const struct
  {
    double bearing;
    RouteBehaviour paper;
    RouteBehaviour sides;
  } cases[] = {{22.0, RouteBehaviour::BypassLeft, RouteBehaviour::BypassLeft},
               {23.0, RouteBehaviour::MoveTo, RouteBehaviour::BypassLeft},
               {67.0, RouteBehaviour::MoveTo, RouteBehaviour::BypassLeft},
               {68.0, RouteBehaviour::MoveTo, RouteBehaviour::MoveTo},
               {122.0, RouteBehaviour::MoveTo, RouteBehaviour::MoveTo},
               {123.0, RouteBehaviour::MoveTo, RouteBehaviour::BypassRight},
               {167.0, RouteBehaviour::MoveTo, RouteBehaviour::BypassRight},
               {168.0, RouteBehaviour::BypassRight, RouteBehaviour::BypassRight}};
  for (const auto& c : cases)
  {
    const Direction d = lm_nav::core::directionFromBearing(c.bearing);
    EXPECT_EQ(lm_nav::core::behaviourFor(d, FrontSides::MoveTo), c.paper) << c.bearing;
    EXPECT_EQ(lm_nav::core::behaviourFor(d, FrontSides::Bypass), c.sides) << c.bearing;
  }
}

TEST(Table2, ReversedPlanReversesAndSwapsSides)
{
  const lm_nav::core::PackedRoute r({{1, Direction::FR, 2, Direction::R, "a"},
                                     {1, Direction::FL, 3, Direction::L, "b"},
                                     {2, Direction::F, 4, Direction::FR, "c"}},
                                    "food");
  const auto fwd = r.plan(lm_nav::core::FrontSides::MoveTo);
  const auto back = r.reversedPlan(lm_nav::core::FrontSides::MoveTo);
  ASSERT_EQ(back.size(), 3u);
  EXPECT_EQ(fwd[0].behaviour, RouteBehaviour::BypassLeft);
  EXPECT_EQ(fwd[1].behaviour, RouteBehaviour::BypassRight);
  EXPECT_EQ(back[0].colour, "c");
  EXPECT_EQ(back[0].behaviour, RouteBehaviour::MoveTo);
  EXPECT_EQ(back[1].colour, "b");
  EXPECT_EQ(back[1].behaviour, RouteBehaviour::BypassLeft);
  EXPECT_EQ(back[2].colour, "a");
  EXPECT_EQ(back[2].behaviour, RouteBehaviour::BypassRight);
  EXPECT_EQ(back[2].record, 0u);
  EXPECT_EQ(r.targetColour(), "food");
  // With side_bypass the FR record is a BypassLeft out, so a BypassRight home.
  const auto sides = r.plan(lm_nav::core::FrontSides::Bypass);
  const auto home = r.reversedPlan(lm_nav::core::FrontSides::Bypass);
  EXPECT_EQ(sides[2].behaviour, RouteBehaviour::BypassLeft);
  EXPECT_EQ(home[0].colour, "c");
  EXPECT_EQ(home[0].behaviour, RouteBehaviour::BypassRight);
  EXPECT_EQ(home[1].behaviour, RouteBehaviour::BypassLeft);
  EXPECT_EQ(home[2].behaviour, RouteBehaviour::BypassRight);
}

TEST(RouteText, RecordsRoundTrip)
{
  std::ifstream in(kFixtures + "/routes/paper_example.csv");
  const auto r = lm_nav::core::pack(lm_nav::lab::readRawTriples(in));
  std::ostringstream out;
  lm_nav::lab::writeRecords(out, r.records());
  std::ifstream golden(kFixtures + "/routes/paper_example.packed.csv");
  std::stringstream g;
  g << golden.rdbuf();
  EXPECT_EQ(out.str(), g.str());
  std::istringstream back(out.str());
  EXPECT_EQ(lm_nav::lab::readRecords(back), r.records());
}

std::string rawError(const std::string& text)
{
  return lm_nav::test::errorOf<lm_nav::lab::RouteFormatError>(
      [&]
      {
        std::istringstream in(text);
        lm_nav::lab::readRawTriples(in);
      });
}

TEST(RouteText, BadRawInputNamesTheLine)
{
  EXPECT_EQ(rawError("1,F,a\n2,B,a\n"), "line 2: unknown direction 'B' (expected R, FR, F, FL or L)");
  EXPECT_EQ(rawError("x,F,a\n"), "line 1: step 'x' is not a number");
  EXPECT_EQ(rawError("# c\n-3,F,a\n"), "line 2: step -3 is negative");
  EXPECT_EQ(rawError("5,F,a\n\n4,F,a\n"), "line 3: step 4 comes after step 5 (steps must not go backwards)");
  EXPECT_EQ(rawError("1,F\n"), "line 1: expected 3 fields step,direction,colour, got 2");
  EXPECT_EQ(rawError("1,F,a,b\n"), "line 1: expected 3 fields step,direction,colour, got 4");
  EXPECT_EQ(rawError("1,F, \n"), "line 1: empty colour");
  EXPECT_EQ(rawError(",F,a\n"), "line 1: empty step");
  EXPECT_EQ(rawError("99999999999,F,a\n"), "line 1: step 99999999999 is too large");
  EXPECT_EQ(rawError("1,F,a\nstep,direction,colour\n"), "line 2: step 'step' is not a number")
      << "a header is only a header on the first content line";
  EXPECT_EQ(rawError(" 1 , FR , a \r\n"), "");
}

TEST(RouteText, BadRecordsNameTheLine)
{
  auto err = [](const std::string& text)
  {
    return lm_nav::test::errorOf<lm_nav::lab::RouteFormatError>(
        [&]
        {
          std::istringstream in(text);
          lm_nav::lab::readRecords(in);
        });
  };
  EXPECT_EQ(err("1,F,3,R,a\n1,F,2,R,b\n"), "line 2: records must be sorted by last_step (2 after 3)");
  EXPECT_EQ(err("4,F,3,R,a\n"), "line 1: last_step 3 is before first_step 4");
  EXPECT_EQ(err("1,F,3,Q,a\n"), "line 1: unknown direction 'Q' (expected R, FR, F, FL or L)");
}
}  // namespace
