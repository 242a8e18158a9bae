#include <gtest/gtest.h>

#include "../error_of.h"
#include "lm_nav/ros/conversions.h"

namespace
{
using lm_nav::core::Direction;

lm_nav::core::PackedRoute sampleRoute()
{
  return lm_nav::core::PackedRoute({{2, Direction::FL, 3, Direction::L, "yellow"},
                                    {1, Direction::FR, 7, Direction::R, "green"},
                                    {7, Direction::F, 9, Direction::F, "blue"}},
                                   "food");
}

TEST(Conversions, ObservationRoundTrip)
{
  lm_nav::core::Observation obs;
  obs.tick = 12;
  obs.landmarks = {{"red", 40.5, Direction::FR, 7}, {"blue", 170, Direction::L, 3}};
  obs.objects = {{"food", 90, Direction::F, 2}};
  obs.obstacle_left = true;
  obs.bump = true;
  const lm_nav::Observation msg = lm_nav::toMsg(obs);
  EXPECT_EQ(msg.landmarks[0].direction, "FR");
  const lm_nav::core::Observation back = lm_nav::fromMsg(msg);
  EXPECT_EQ(back.tick, 12);
  ASSERT_EQ(back.landmarks.size(), 2u);
  EXPECT_EQ(back.landmarks[1].colour, "blue");
  EXPECT_EQ(back.landmarks[1].direction, Direction::L);
  EXPECT_DOUBLE_EQ(back.landmarks[0].bearing_deg, 40.5);
  EXPECT_EQ(back.objects[0].colour, "food");
  EXPECT_TRUE(back.obstacle_left && back.bump && !back.obstacle_right);
}

TEST(Conversions, MalformedObservationNamesTheField)
{
  lm_nav::Observation msg;
  msg.landmarks.resize(2);
  msg.landmarks[0].colour = "a";
  msg.landmarks[0].direction = "F";
  msg.landmarks[1].colour = "b";
  msg.landmarks[1].direction = "NE";
  try
  {
    lm_nav::fromMsg(msg);
    FAIL();
  }
  catch (const lm_nav::MessageError& e)
  {
    EXPECT_STREQ(e.what(), "landmarks[1].direction: unknown direction 'NE' (expected R, FR, F, FL or L)");
  }
  msg.landmarks[1].direction = "R";
  msg.landmarks[1].colour = "";
  EXPECT_THROW(lm_nav::fromMsg(msg), lm_nav::MessageError);
}

TEST(Conversions, RouteRoundTripAndPlans)
{
  const auto route = sampleRoute();
  const lm_nav::PackedRoute msg = lm_nav::toMsg(route, false, 16, 9, "route_0001");
  EXPECT_EQ(msg.entries.size(), 3u);
  EXPECT_EQ(msg.raw_points, 16u);
  EXPECT_EQ(msg.scout_steps, 9u);
  EXPECT_EQ(lm_nav::fromMsg(msg).records(), route.records());
  const auto plan = lm_nav::planOf(msg);
  EXPECT_EQ(plan[0].behaviour, lm_nav::core::RouteBehaviour::BypassRight);
  lm_nav::PackedRoute back = msg;
  back.reversed = true;
  const auto homing = lm_nav::planOf(back);
  EXPECT_EQ(homing[0].colour, "blue");
  EXPECT_EQ(homing[2].behaviour, lm_nav::core::RouteBehaviour::BypassLeft);
}

TEST(Conversions, MalformedRoutesAreRefusedByField)
{
  auto error = [](const lm_nav::PackedRoute& m)
  { return lm_nav::test::errorOf<lm_nav::MessageError>([&] { lm_nav::fromMsg(m); }); };
  lm_nav::PackedRoute m = lm_nav::toMsg(sampleRoute(), false, 16, 9);
  m.entries[1].last_dir = "X";
  EXPECT_EQ(error(m), "entries[1].last_dir: unknown direction 'X' (expected R, FR, F, FL or L)");
  m = lm_nav::toMsg(sampleRoute(), false, 16, 9);
  m.entries[2].last_step = 1;
  EXPECT_EQ(error(m), "entries[2]: last_step 1 is before first_step 7");
  m = lm_nav::toMsg(sampleRoute(), false, 16, 9);
  std::swap(m.entries[0], m.entries[2]);
  EXPECT_EQ(error(m), "entries[1]: entries are not sorted by last_step (7 after 9)");
  m = lm_nav::toMsg(sampleRoute(), false, 16, 9);
  m.target_colour.clear();
  EXPECT_EQ(error(m), "target_colour is empty");
  m = lm_nav::toMsg(lm_nav::core::PackedRoute({}, "food"), false, 0, 3);
  EXPECT_EQ(error(m), "") << "an empty route is a valid route";
}

TEST(Conversions, Actions)
{
  EXPECT_EQ(lm_nav::actionFromString("gofwd"), lm_nav::core::Action::GoFwd);
  EXPECT_EQ(lm_nav::actionFromString("stop"), lm_nav::core::Action::Stop);
  EXPECT_THROW(lm_nav::actionFromString("jump"), lm_nav::MessageError);
}
}  // namespace
