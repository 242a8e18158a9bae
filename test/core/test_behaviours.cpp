#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "../error_of.h"
#include "lm_nav/core/behaviours.h"

using lm_nav::core::Action;
using lm_nav::core::Direction;
using lm_nav::core::Observation;

namespace
{
Observation clear()
{
  return Observation();
}

Observation blocked(bool left, bool right)
{
  Observation o;
  o.obstacle_left = left;
  o.obstacle_right = right;
  return o;
}

Observation seeing(const std::string& colour, Direction d, double distance, bool object = false)
{
  Observation o;
  lm_nav::core::SeenObject s;
  s.colour = colour;
  s.direction = d;
  s.distance = distance;
  (object ? o.objects : o.landmarks).push_back(s);
  return o;
}

std::string actions(lm_nav::core::Behaviour& b, const std::vector<Observation>& inputs, std::string* states = nullptr)
{
  std::string out;
  for (const Observation& o : inputs)
  {
    out += std::string(lm_nav::core::toString(b.step(o))) + " ";
    if (states)
      *states += b.stateName() + " ";
  }
  return out;
}

TEST(Walk, RunsAndTurnsForTheDrawnCounts)
{
  lm_nav::core::WalkParams p;
  p.run_min = p.run_max = 3;
  p.turn_min = p.turn_max = 2;
  lm_nav::core::Rng rng(1);
  lm_nav::core::Walk walk(p, rng);
  std::string states;
  std::vector<Action> seq;
  for (int i = 0; i < 15; ++i)
    seq.push_back(walk.step(clear())), states += walk.stateName() + " ";
  for (int cycle = 0; cycle < 3; ++cycle)
  {
    const int o = cycle * 5;
    EXPECT_EQ(seq[o], Action::GoFwd);
    EXPECT_EQ(seq[o + 1], Action::GoFwd);
    EXPECT_EQ(seq[o + 2], Action::GoFwd);
    EXPECT_TRUE(seq[o + 3] == Action::GoLeft || seq[o + 3] == Action::GoRight);
    EXPECT_EQ(seq[o + 4], seq[o + 3]) << "a turn keeps its direction";
  }
  EXPECT_EQ(states.substr(0, 12), "Run Run Run ");
  EXPECT_FALSE(walk.finished());
}

TEST(Walk, TurnDirectionsAreRandomButSeeded)
{
  lm_nav::core::WalkParams p;
  auto run = [&](uint64_t seed)
  {
    lm_nav::core::Rng rng(seed);
    lm_nav::core::Walk walk(p, rng);
    std::string s;
    for (int i = 0; i < 400; ++i)
      s += lm_nav::core::toString(walk.step(clear()));
    return s;
  };
  EXPECT_EQ(run(3), run(3));
  EXPECT_NE(run(3), run(4));
  const std::string s = run(3);
  EXPECT_NE(s.find("goleft"), std::string::npos);
  EXPECT_NE(s.find("goright"), std::string::npos);
}

TEST(Reflex, BacksTurnsAwayGoesOnThenEnds)
{
  lm_nav::core::ReflexParams p;
  p.back_min = p.back_max = 1;
  p.turn_min = p.turn_max = 2;
  p.fwd_min = p.fwd_max = 2;
  lm_nav::core::Rng rng(1);
  lm_nav::core::Reflex reflex(p, rng);
  std::string states;
  EXPECT_EQ(actions(reflex, {blocked(true, false), clear(), clear(), clear(), clear()}, &states),
            "goback goright goright gofwd gofwd ");
  EXPECT_EQ(states, "Back TurnRight TurnRight Forward T ");
  EXPECT_TRUE(reflex.finished());
  reflex.reset();
  states.clear();
  EXPECT_EQ(actions(reflex, {blocked(false, true), clear(), clear(), clear(), clear()}, &states),
            "goback goleft goleft gofwd gofwd ");
  EXPECT_EQ(states, "Back TurnLeft TurnLeft Forward T ");
}

TEST(Reflex, BlockedAgainStartsOver)
{
  lm_nav::core::ReflexParams p;
  p.back_min = p.back_max = 2;
  p.turn_min = p.turn_max = 1;
  p.fwd_min = p.fwd_max = 3;
  lm_nav::core::Rng rng(1);
  lm_nav::core::Reflex reflex(p, rng);
  std::string states;
  EXPECT_EQ(actions(reflex, {blocked(true, false), clear(), clear(), clear(), blocked(false, true), clear()}, &states),
            "goback goback goright gofwd goback goback ");
  EXPECT_EQ(states, "Back Back TurnRight Forward Back Back ");
}

TEST(Reflex, BothSidesBlockedTurnsEitherWay)
{
  lm_nav::core::ReflexParams p;
  p.back_min = p.back_max = 1;
  bool left = false, right = false;
  for (uint64_t seed = 1; seed < 40; ++seed)
  {
    lm_nav::core::Rng rng(seed);
    lm_nav::core::Reflex reflex(p, rng);
    reflex.step(blocked(true, true));
    const Action a = reflex.step(clear());
    left = left || a == Action::GoLeft;
    right = right || a == Action::GoRight;
  }
  EXPECT_TRUE(left && right);
  EXPECT_TRUE(lm_nav::core::Reflex::triggered(blocked(true, false)));
  EXPECT_FALSE(lm_nav::core::Reflex::triggered(clear()));
}

TEST(SteerTo, TurnsTowardsThenGoesThenStops)
{
  lm_nav::core::SteerTo move("MoveTo", lm_nav::core::SteerTo::Kind::Landmark, "red", 2.0);
  std::string states;
  EXPECT_EQ(actions(move,
                    {seeing("red", Direction::L, 10), seeing("red", Direction::FL, 10), seeing("red", Direction::FR, 9),
                     seeing("red", Direction::R, 9), seeing("red", Direction::F, 8), seeing("red", Direction::F, 2)},
                    &states),
            "goleft goleft goright goright gofwd stop ");
  EXPECT_EQ(states, "Steer Steer Steer Steer Steer T ");
  // An object, not a landmark, for EndOfPath: a landmark of that colour does not count.
  lm_nav::core::SteerTo end("EndOfPath", lm_nav::core::SteerTo::Kind::Object, "food", 2.0);
  EXPECT_EQ(end.step(seeing("food", Direction::F, 5, true)), Action::GoFwd);
  EXPECT_EQ(end.step(seeing("food", Direction::F, 5, false)), Action::Stop);
  EXPECT_TRUE(end.finished());
}

TEST(Bypass, LeftKeepsTheLandmarkOnTheRight)
{
  lm_nav::core::FollowParams p;
  lm_nav::core::Bypass b(true, "x", p);
  EXPECT_EQ(b.name(), "BypassLeft");
  std::string states;
  EXPECT_EQ(actions(b,
                    {seeing("x", Direction::F, p.bypass_far + 4), seeing("x", Direction::F, p.bypass_far),
                     seeing("x", Direction::FR, 6), seeing("x", Direction::FR, 2), seeing("x", Direction::R, 2),
                     seeing("x", Direction::FL, 9), clear()},
                    &states),
            "gofwd goleft gofwd goleft gofwd goleft gofwd ");
  EXPECT_EQ(states, "Approach Swerve Pass Swerve Pass Swerve T ");
}

TEST(Bypass, RightMirrors)
{
  lm_nav::core::FollowParams p;
  lm_nav::core::Bypass b(false, "x", p);
  EXPECT_EQ(b.name(), "BypassRight");
  EXPECT_EQ(actions(b, {seeing("x", Direction::F, p.bypass_far + 4), seeing("x", Direction::F, p.bypass_far),
                        seeing("x", Direction::FL, 6), seeing("x", Direction::FL, 2), seeing("x", Direction::L, 2),
                        seeing("x", Direction::FR, 9), clear()}),
            "gofwd goright gofwd goright gofwd goright gofwd ");
  EXPECT_TRUE(b.finished());
}

TEST(Around, CirclesAndOptionallySpirals)
{
  lm_nav::core::FollowParams p;
  lm_nav::core::Around left(true, p);
  EXPECT_EQ(actions(left, std::vector<Observation>(6, clear())), "gofwd gofwd goleft gofwd gofwd goleft ");
  lm_nav::core::Around right(false, p);
  EXPECT_EQ(actions(right, std::vector<Observation>(3, clear())), "gofwd gofwd goright ");
  p.around_growth = 1;
  p.around_lap_segments = 2;
  lm_nav::core::Around spiral(true, p);
  EXPECT_EQ(actions(spiral, std::vector<Observation>(10, clear())),
            "gofwd gofwd goleft gofwd gofwd goleft gofwd gofwd gofwd goleft ");
}

TEST(WallFollow, TurnsAwayWhenBlockedAndBackTowardsTheWallWhenFree)
{
  // Wall on the right: blocked turns left; free goes on, and every third free tick turns right.
  lm_nav::core::WallFollow right(true, 3);
  EXPECT_EQ(right.name(), "WallFollowR");
  EXPECT_EQ(actions(right, {blocked(false, true), blocked(true, true), clear(), clear(), clear(), blocked(false, true),
                            clear(), clear(), clear()}),
            "goleft goleft gofwd gofwd goright goleft gofwd gofwd goright ");
  EXPECT_FALSE(right.finished()) << "its driver ends it";
  // Wall on the left: the mirror image; either probe counts as the wall.
  lm_nav::core::WallFollow left(false, 3);
  EXPECT_EQ(actions(left, {blocked(true, false), clear(), clear(), clear()}), "goright gofwd gofwd goleft ");
  // The shortest hug turns back towards the wall on every free tick, never forward.
  lm_nav::core::WallFollow tight(true, 1);
  EXPECT_EQ(actions(tight, {blocked(false, true), clear(), clear()}), "goleft goright goright ");
  EXPECT_EQ(lm_nav::test::errorOf<std::invalid_argument>([] { lm_nav::core::WallFollow(true, 0); }),
            "parameter 'wall_hug' = 0: must be >= 1");
}

TEST(BehaviourParams, BadValuesNameTheParameter)
{
  using lm_nav::test::errorOf;
  lm_nav::core::WalkParams w;
  w.run_min = 0;
  EXPECT_EQ(errorOf<std::invalid_argument>([&] { w.validate(); }), "parameter 'walk_run_min' = 0: must be >= 1");
  lm_nav::core::ReflexParams r;
  r.fwd_max = 1;
  EXPECT_EQ(errorOf<std::invalid_argument>([&] { r.validate(); }),
            "parameter 'reflex_fwd_max' = 1: must be >= reflex_fwd_min (2)");
  lm_nav::core::FollowParams f;
  f.bypass_far = -1;
  EXPECT_EQ(errorOf<std::invalid_argument>([&] { f.validate(); }), "parameter 'bypass_far' = -1: must be > 0");
}
}  // namespace
