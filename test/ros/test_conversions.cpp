#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "lm_nav/ros/conversions.h"
#include "lm_nav_test/error_of.h"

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
  EXPECT_EQ(msg.landmarks[0].direction, lm_nav::Landmark::FR);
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
  msg.landmarks[0].direction = lm_nav::Landmark::F;
  msg.landmarks[1].colour = "b";
  msg.landmarks[1].direction = 5;
  try
  {
    lm_nav::fromMsg(msg);
    FAIL();
  }
  catch (const lm_nav::MessageError& e)
  {
    EXPECT_STREQ(e.what(), "landmarks[1].direction: unknown direction 5 (expected 0-4: R, FR, F, FL or L)");
  }
  msg.landmarks[1].direction = lm_nav::Landmark::R;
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
  lm_nav::core::FollowerParams paper_sides;  // FL/FR records moved to, as Table 2 has it
  paper_sides.side_bypass = false;
  const auto plan = lm_nav::planOf(msg, paper_sides);
  EXPECT_EQ(plan[0].behaviour, lm_nav::core::RouteBehaviour::BypassRight);
  lm_nav::PackedRoute back = msg;
  back.reversed = true;
  const auto homing = lm_nav::planOf(back, paper_sides);
  EXPECT_EQ(homing[0].colour, "blue");
  EXPECT_EQ(homing[2].behaviour, lm_nav::core::RouteBehaviour::BypassLeft);
}

TEST(Conversions, MalformedRoutesAreRefusedByField)
{
  auto error = [](const lm_nav::PackedRoute& m)
  { return lm_nav::test::errorOf<lm_nav::MessageError>([&] { lm_nav::fromMsg(m); }); };
  lm_nav::PackedRoute m = lm_nav::toMsg(sampleRoute(), false, 16, 9);
  m.entries[1].last_dir = 255;
  EXPECT_EQ(error(m), "entries[1].last_dir: unknown direction 255 (expected 0-4: R, FR, F, FL or L)");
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

TEST(Conversions, DirectionConstantsAreTable1InOrder)
{
  const lm_nav::core::Direction all[] = {Direction::R, Direction::FR, Direction::F, Direction::FL, Direction::L};
  const uint8_t msg[] = {lm_nav::Landmark::R, lm_nav::Landmark::FR, lm_nav::Landmark::F, lm_nav::Landmark::FL,
                         lm_nav::Landmark::L};
  for (int i = 0; i < 5; ++i)
  {
    lm_nav::core::Observation obs;
    obs.landmarks = {{"x", 90, all[i], 1}};
    EXPECT_EQ(lm_nav::toMsg(obs).landmarks[0].direction, msg[i]);
    EXPECT_EQ(lm_nav::fromMsg(lm_nav::toMsg(obs)).landmarks[0].direction, all[i]);
  }
}

TEST(Conversions, ActionsAndEventsRoundTripAndUnknownOnesAreRefused)
{
  using lm_nav::core::Action;
  using lm_nav::core::MissionEvent;
  for (Action a : {Action::Stop, Action::GoFwd, Action::GoBack, Action::GoLeft, Action::GoRight})
    EXPECT_EQ(lm_nav::actionFromMsg(lm_nav::toMsg(a)), a);
  EXPECT_EQ(lm_nav::toMsg(Action::GoFwd), lm_nav::Command::GOFWD);
  EXPECT_EQ(lm_nav::test::errorOf<lm_nav::MessageError>([] { lm_nav::actionFromMsg(5); }),
            "action: unknown action 5 (expected 0-4: STOP, GOFWD, GOBACK, GOLEFT or GORIGHT)");
  for (MissionEvent e : {MissionEvent::None, MissionEvent::Found, MissionEvent::Home, MissionEvent::GaveUp})
    EXPECT_EQ(lm_nav::eventFromMsg(lm_nav::toMsg(e)), e);
  EXPECT_EQ(lm_nav::toMsg(MissionEvent::GaveUp), lm_nav::Command::EVENT_GAVE_UP);
  EXPECT_EQ(lm_nav::test::errorOf<lm_nav::MessageError>([] { lm_nav::eventFromMsg(4); }),
            "event: unknown event 4 (expected 0-3: EVENT_NONE, EVENT_FOUND, EVENT_HOME or EVENT_GAVE_UP)");
}

TEST(Conversions, CommandCarriesTheMissionStep)
{
  lm_nav::core::MissionStep s;
  s.action = lm_nav::core::Action::GoLeft;
  s.event = lm_nav::core::MissionEvent::Found;
  s.automaton = "MoveTo";
  s.state = "Turn";
  s.current_point = 3;
  const lm_nav::Command c = lm_nav::commandMsg(s, 42);
  EXPECT_EQ(c.tick, 42u);
  EXPECT_EQ(c.action, lm_nav::Command::GOLEFT);
  EXPECT_EQ(c.event, lm_nav::Command::EVENT_FOUND);
  EXPECT_EQ(c.automaton, "MoveTo");
  EXPECT_EQ(c.state, "Turn");
  EXPECT_EQ(c.current_point, 3);
}

TEST(Conversions, MapMarksBlockedCellsAndMarkersNameEveryObject)
{
  lm_nav::core::World w(4, 3, lm_nav::core::Topology::Bounded);
  w.setObstacleBlocks({{1, 2, 2, 1}});
  w.addLandmark({{0, 0}, "red", {}});
  w.setTarget({"food", {3, 0}});
  lm_nav::Frames frames;
  frames.map = "world";
  frames.cell_size = 0.5;
  const nav_msgs::OccupancyGrid g = lm_nav::mapMsg(w, frames);
  EXPECT_EQ(g.header.frame_id, "world");
  EXPECT_FLOAT_EQ(g.info.resolution, 0.5f);
  ASSERT_EQ(g.data.size(), 12u);
  EXPECT_EQ(g.data[2 * 4 + 1], 100);
  EXPECT_EQ(g.data[2 * 4 + 2], 100);
  EXPECT_EQ(g.data[2 * 4 + 3], 0);
  EXPECT_EQ(g.data[0], 100) << "a landmark blocks movement";
  const auto markers = lm_nav::landmarkMarkers(w, frames);
  // The landmark and its name, the target (a block) and its name, the nest (a disc) and its name.
  ASSERT_EQ(markers.markers.size(), 6u);
  const auto& m = markers.markers;
  EXPECT_EQ(m[0].ns, "landmarks");
  EXPECT_EQ(m[0].type, visualization_msgs::Marker::CYLINDER);
  EXPECT_EQ(m[1].type, visualization_msgs::Marker::TEXT_VIEW_FACING);
  EXPECT_EQ(m[1].text, "red");
  EXPECT_EQ(m[2].ns, "target");
  EXPECT_EQ(m[2].type, visualization_msgs::Marker::CUBE);
  EXPECT_EQ(m[3].text, "target: food");
  EXPECT_EQ(m[4].ns, "home");
  EXPECT_EQ(m[4].type, visualization_msgs::Marker::CYLINDER);
  EXPECT_LT(m[4].scale.z, m[0].scale.z) << "the nest is a flat disc, unlike a landmark";
  EXPECT_EQ(m[5].text, "nest");
  EXPECT_EQ(m[2].header.frame_id, "world");
  EXPECT_DOUBLE_EQ(m[2].pose.position.x, 1.75) << "the target's cell (3, 0) centre, in metres";
  EXPECT_DOUBLE_EQ(m[2].scale.x, 2.4 * 0.5);
}

TEST(Conversions, RouteMarkersRingTheRoutesLandmarksAndTheCurrentRecord)
{
  lm_nav::core::World w(10, 10, lm_nav::core::Topology::Bounded);
  w.addLandmark({{1, 1}, "red", {}});
  w.addLandmark({{5, 7}, "green", {}});
  w.addLandmark({{8, 2}, "blue", {}});
  lm_nav::Frames frames;
  const auto none = lm_nav::routeMarkers(w, {}, {}, frames);
  ASSERT_EQ(none.markers.size(), 1u);
  EXPECT_EQ(none.markers[0].action, visualization_msgs::Marker::DELETEALL) << "the last route's rings go";
  const auto some = lm_nav::routeMarkers(w, {"green", "red", "green"}, {"green"}, frames);
  ASSERT_EQ(some.markers.size(), 4u);
  std::vector<std::string> rings;
  for (size_t k = 1; k < some.markers.size(); ++k)
    rings.push_back(some.markers[k].ns + "@" + std::to_string(static_cast<int>(some.markers[k].pose.position.x)));
  EXPECT_EQ(rings, (std::vector<std::string>{"route@1", "route@5", "current_record@5"}));
  EXPECT_GT(some.markers[3].scale.x, some.markers[2].scale.x) << "the current record's ring shows around the route's";
}

TEST(Conversions, FoodMarkersShowTheFoodLeftAndRobotMarkersFollowTheirFrames)
{
  lm_nav::core::World w(10, 10, lm_nav::core::Topology::Bounded);
  w.addSource({"food", {2, 3}, 2});
  w.addSource({"food", {7, 7}, 1});
  lm_nav::Frames frames;
  auto food = lm_nav::foodMarkers(w, frames);
  // The last array's markers go; then each source a diamond and its units.
  ASSERT_EQ(food.markers.size(), 5u);
  EXPECT_EQ(food.markers[0].action, visualization_msgs::Marker::DELETEALL);
  EXPECT_EQ(food.markers[1].ns, "food");
  EXPECT_EQ(food.markers[1].type, visualization_msgs::Marker::CUBE);
  EXPECT_DOUBLE_EQ(food.markers[1].pose.position.x, 2.5);
  EXPECT_NEAR(food.markers[1].pose.orientation.z, std::sin(M_PI / 8.0), 1e-12) << "on its corner: a diamond";
  EXPECT_EQ(food.markers[2].text, "food: 2");
  EXPECT_EQ(food.markers[4].text, "food: 1");
  w.takeUnit(1);  // the second source's last unit: it is gone
  food = lm_nav::foodMarkers(w, frames);
  ASSERT_EQ(food.markers.size(), 3u);
  EXPECT_EQ(food.markers[2].text, "food: 2");
  w.takeUnit(0);
  w.takeUnit(0);
  EXPECT_EQ(lm_nav::foodMarkers(w, frames).markers.size(), 1u) << "no food: only the clearing marker";

  const auto robots = lm_nav::robotMarkers({"scout_0", "forager_0", "forager_1"}, 1, frames);
  ASSERT_EQ(robots.markers.size(), 6u);  // a disc and a name a robot
  EXPECT_EQ(robots.markers[0].header.frame_id, "scout_0/base_link");
  EXPECT_EQ(robots.markers[4].header.frame_id, "forager_1/base_link");
  EXPECT_EQ(robots.markers[5].text, "forager_1");
  EXPECT_TRUE(robots.markers[0].frame_locked) << "rviz moves it with tf";
  EXPECT_DOUBLE_EQ(robots.markers[0].pose.position.x, 0.0);
  EXPECT_NE(robots.markers[0].color.b, robots.markers[2].color.b) << "scouts and foragers apart";
  EXPECT_TRUE(lm_nav::robotMarkers({}, 0, frames).markers.empty());
}
}  // namespace
