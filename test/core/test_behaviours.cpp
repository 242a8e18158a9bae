#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "lm_nav/core/behaviours.h"
#include "lm_nav_test/error_of.h"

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

TEST(Around, ClosedNeverWidensWhateverTheGrowth)
{
  lm_nav::core::FollowParams p;
  p.around = lm_nav::core::AroundShape::Closed;
  p.around_growth = 1;
  p.around_lap_segments = 2;
  lm_nav::core::Around closed(true, p);
  EXPECT_EQ(actions(closed, std::vector<Observation>(9, clear())),
            "gofwd gofwd goleft gofwd gofwd goleft gofwd gofwd goleft ");
}

TEST(Odometry, IntegratesItsOwnActionsAndTakesBackABlockedMove)
{
  lm_nav::core::Odometry o;  // at the origin, heading 90 (y ahead)
  o.update(Action::GoFwd, false, 45.0);
  EXPECT_NEAR(o.x, 0.0, 1e-12);
  EXPECT_NEAR(o.y, 1.0, 1e-12);
  o.update(Action::GoFwd, true, 45.0);
  EXPECT_NEAR(o.y, 1.0, 1e-12) << "a bumped move did not happen";
  o.update(Action::GoLeft, false, 45.0);
  EXPECT_DOUBLE_EQ(o.heading_deg, 135.0);
  o.update(Action::GoBack, false, 45.0);
  EXPECT_NEAR(o.x, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(o.y, 1.0 - std::sqrt(0.5), 1e-12);
  for (int k = 0; k < 4; ++k)
    o.update(Action::GoRight, false, 45.0);
  EXPECT_DOUBLE_EQ(o.heading_deg, 315.0) << "the heading wraps below 0";
  o.update(Action::Stop, false, 45.0);
  EXPECT_DOUBLE_EQ(o.heading_deg, 315.0);
  // An object seen straight ahead, to the right and to the left, at the field of view's edges.
  lm_nav::core::Odometry at;
  double x = 0, y = 0;
  at.locate(90.0, 5.0, x, y);
  EXPECT_NEAR(x, 0.0, 1e-12);
  EXPECT_NEAR(y, 5.0, 1e-12);
  at.locate(0.0, 2.0, x, y);
  EXPECT_NEAR(x, 2.0, 1e-12) << "bearing 0 is straight to the right";
  EXPECT_NEAR(y, 0.0, 1e-12);
  at.locate(180.0, 3.0, x, y);
  EXPECT_NEAR(x, -3.0, 1e-12) << "bearing 180 is straight to the left";
}

/// Drives an AroundPlace with its own actions as a robot without obstacles would: `ticks` poses.
std::vector<std::array<double, 2>> circleRound(bool left, double cx, double cy, int growth, int ticks,
                                               lm_nav::core::Odometry start, double* laps = nullptr,
                                               double* radius = nullptr)
{
  lm_nav::core::FollowParams p;
  p.around = lm_nav::core::AroundShape::Expected;
  p.around_growth = growth;
  lm_nav::core::Odometry odo = start;
  lm_nav::core::AroundPlace around(left, cx, cy, odo, p);
  std::vector<std::array<double, 2>> poses;
  for (int t = 0; t < ticks; ++t)
  {
    const Action a = around.step(clear());
    odo.update(a, false, p.turn_step_deg);
    poses.push_back({odo.x, odo.y});
    EXPECT_NE(around.stateName(), "T") << "it never ends: its driver stops it";
  }
  if (laps)
    *laps = around.laps();
  if (radius)
    *radius = around.radius();
  return poses;
}

TEST(AroundPlace, CirclesTheExpectedPlaceAtTheDistanceItStartedFrom)
{
  // The landmark expected at (10, 0); the robot 6 cells from it, heading 90. Closed (growth 0): it
  // stays on a circle of radius 6 round the place, within the discreteness of 45-degree turns.
  double laps = 0;
  double radius = 0;
  const auto poses = circleRound(true, 10.0, 0.0, 0, 200, lm_nav::core::Odometry{4.0, 0.0, 90.0}, &laps, &radius);
  EXPECT_DOUBLE_EQ(radius, 6.0);
  EXPECT_GE(laps, 3.0) << "it goes round, not off";
  int quadrants = 0;
  for (const auto& q : {std::array<int, 2>{1, 1}, {-1, 1}, {-1, -1}, {1, -1}})
  {
    bool seen = false;
    for (const auto& pose : poses)
      seen = seen || ((pose[0] - 10.0) * q[0] > 1.0 && pose[1] * q[1] > 1.0);
    quadrants += seen;
  }
  EXPECT_EQ(quadrants, 4) << "all round the place";
  for (size_t i = 20; i < poses.size(); ++i)
    EXPECT_NEAR(std::hypot(poses[i][0] - 10.0, poses[i][1]), 6.0, 1.5) << "tick " << i;
}

TEST(AroundPlace, LeftGoesAnticlockwiseRightClockwiseAndGrowthWidensEachLap)
{
  for (const bool left : {true, false})
  {
    const auto poses = circleRound(left, 0.0, 0.0, 0, 30, lm_nav::core::Odometry{5.0, 0.0, left ? 90.0 : 270.0});
    // Anticlockwise round the centre: the angle of the robot round it increases.
    const double turned = std::atan2(poses[5][1], poses[5][0]) - std::atan2(poses[0][1], poses[0][0]);
    EXPECT_EQ(turned > 0, left);
  }
  double laps = 0;
  double radius = 0;
  const auto poses = circleRound(true, 0.0, 0.0, 2, 400, lm_nav::core::Odometry{3.0, 0.0, 90.0}, &laps, &radius);
  EXPECT_DOUBLE_EQ(radius, 3.0 + 2.0 * std::floor(laps)) << laps << " laps";
  EXPECT_GE(laps, 3.0);
  EXPECT_NEAR(std::hypot(poses.back()[0], poses.back()[1]), radius, 2.0);
}

TEST(AroundPlace, OnTheCentreItStartsAtTheSmallestCircle)
{
  double radius = 0;
  const auto poses = circleRound(false, 0.0, 0.0, 0, 100, lm_nav::core::Odometry{}, nullptr, &radius);
  EXPECT_DOUBLE_EQ(radius, lm_nav::core::AroundPlace::kMinRadius);
  double far = 0;
  for (const auto& pose : poses)
    far = std::max(far, std::hypot(pose[0], pose[1]));
  EXPECT_LT(far, lm_nav::core::AroundPlace::kMinRadius + 2.0) << "it does not wander off";
  EXPECT_GT(far, 1.0) << "nor turn on the spot";
}

/// Ticks of a GoalArbiter on `distances` of the goal (negative: out of view): whether it decided it
/// had arrived on each.
std::string arrivals(int arrive_after, const std::vector<double>& distances)
{
  lm_nav::core::Rng rng(1);
  lm_nav::core::GoalArbiter arbiter(lm_nav::core::ReflexParams(), rng, "food", 2.0, arrive_after);
  std::string out;
  for (const double d : distances)
  {
    const Observation o = d < 0 ? clear() : seeing("food", Direction::F, d, true);
    lm_nav::core::Behaviour* b = arbiter.select(o);
    if (b)
      b->step(o);
    out += arbiter.arrived(b, o) ? "A" : ".";
  }
  return out;
}

TEST(GoalArbiter, ArrivesOnTheFirstReadingWithinReachOrAfterEnoughInARow)
{
  EXPECT_EQ(arrivals(1, {5.0, 3.0, 1.9}), "..A");
  // One reading within reach among readings beyond it (a noisy distance) is not arrival.
  EXPECT_EQ(arrivals(3, {5.0, 1.9, 2.6, 1.8, 1.9, 2.0}), ".....A");
  EXPECT_EQ(arrivals(2, {1.5, -1.0, 1.5, 1.5}), "...A") << "out of view breaks the run";
  lm_nav::core::Rng rng(1);
  EXPECT_EQ(lm_nav::test::errorOf<std::invalid_argument>(
                [&] { lm_nav::core::GoalArbiter(lm_nav::core::ReflexParams(), rng, "food", 2.0, 0); }),
            "parameter 'arrive_after' = 0: must be >= 1");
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
  lm_nav::core::FollowParams t;
  t.turn_step_deg = 0;
  EXPECT_EQ(errorOf<std::invalid_argument>([&] { t.validate(); }), "parameter 'turn_step' = 0: must be > 0");
}
}  // namespace
