#include <gtest/gtest.h>

#include <cmath>

#include "lm_nav/core/sensors.h"
#include "lm_nav/core/simulator.h"

using lm_nav::core::Action;
using lm_nav::core::Cell;
using lm_nav::core::Direction;
using lm_nav::core::Pose;
using lm_nav::core::Topology;
using lm_nav::core::World;

namespace
{
World emptyWorld(Topology t, int size = 100)
{
  World w(size, size, t);
  w.setHome(lm_nav::core::Home{Cell{50, 20}, 90.0, "nest"});
  return w;
}

lm_nav::core::Observation look(const World& w, const Pose& p,
                               const lm_nav::core::SensorParams& sp = lm_nav::core::SensorParams())
{
  lm_nav::core::Rng rng(1);
  return lm_nav::core::observe(w, p, false, 0, sp, rng);
}

TEST(Locator, DirectionsFollowTheRobotFrame)
{
  World w = emptyWorld(Topology::Bounded);
  w.addLandmark({Cell{60, 50}, "east", {}});
  w.addLandmark({Cell{50, 60}, "north", {}});
  w.addLandmark({Cell{40, 50}, "west", {}});
  w.addLandmark({Cell{57, 57}, "northeast", {}});
  w.addLandmark({Cell{50, 40}, "south", {}});
  const auto obs = look(w, lm_nav::core::poseAt(Cell{50, 50}, 90.0));
  ASSERT_NE(obs.findLandmark("east"), nullptr);
  EXPECT_EQ(obs.findLandmark("east")->direction, Direction::R);
  EXPECT_NEAR(obs.findLandmark("east")->bearing_deg, 0.0, 1e-9);
  EXPECT_EQ(obs.findLandmark("north")->direction, Direction::F);
  EXPECT_EQ(obs.findLandmark("west")->direction, Direction::L);
  EXPECT_EQ(obs.findLandmark("northeast")->direction, Direction::FR);
  EXPECT_EQ(obs.findLandmark("south"), nullptr) << "a landmark behind the robot is not seen";
  EXPECT_DOUBLE_EQ(obs.findLandmark("north")->distance, 10.0);
}

TEST(Locator, EveryBandFromGeometry)
{
  // Landmarks on a circle of radius 15 round the robot at chosen bearings (heading 90).
  const struct
  {
    double bearing;
    Direction d;
  } cases[] = {{10, Direction::R}, {40, Direction::FR}, {90, Direction::F}, {140, Direction::FL}, {175, Direction::L}};
  for (const auto& c : cases)
  {
    World w = emptyWorld(Topology::Bounded);
    const double a = c.bearing * M_PI / 180.0;  // bearing b is world angle b with heading 90
    const Cell lm{static_cast<int>(std::floor(50.5 + 15 * std::cos(a))),
                  static_cast<int>(std::floor(50.5 + 15 * std::sin(a)))};
    w.addLandmark({lm, "x", {}});
    const auto obs = look(w, lm_nav::core::poseAt(Cell{50, 50}, 90.0));
    ASSERT_EQ(obs.landmarks.size(), 1u) << c.bearing;
    EXPECT_EQ(obs.landmarks[0].direction, c.d) << "bearing " << c.bearing;
  }
}

TEST(Locator, RangeLimit)
{
  World w = emptyWorld(Topology::Bounded);
  w.addLandmark({Cell{50, 70}, "at_range", {}});  // exactly 20 cells ahead
  w.addLandmark({Cell{64, 65}, "beyond", {}});    // 20.5 cells away
  const auto obs = look(w, lm_nav::core::poseAt(Cell{50, 50}, 90.0));
  EXPECT_NE(obs.findLandmark("at_range"), nullptr);
  EXPECT_EQ(obs.findLandmark("beyond"), nullptr);
  lm_nav::core::SensorParams shortsighted;
  shortsighted.view_range = 19.5;
  EXPECT_EQ(look(w, lm_nav::core::poseAt(Cell{50, 50}, 90.0), shortsighted).findLandmark("at_range"), nullptr);
}

TEST(Locator, SeesAcrossTheTorusSeamAtEveryEdge)
{
  struct Case
  {
    Cell robot;
    double heading;
    Cell landmark;
  } cases[] = {
      {{1, 50}, 180.0, {95, 50}},  // west edge
      {{97, 50}, 0.0, {3, 50}},    // east edge
      {{50, 1}, 270.0, {50, 95}},  // south edge
      {{50, 97}, 90.0, {50, 3}},   // north edge
  };
  for (const Case& c : cases)
  {
    World torus = emptyWorld(Topology::Torus);
    torus.addLandmark({c.landmark, "seam", {}});
    const auto obs = look(torus, lm_nav::core::poseAt(c.robot, c.heading));
    ASSERT_NE(obs.findLandmark("seam"), nullptr) << c.robot.x << "," << c.robot.y;
    EXPECT_EQ(obs.findLandmark("seam")->direction, Direction::F);
    EXPECT_DOUBLE_EQ(obs.findLandmark("seam")->distance, 6.0);
    World bounded = emptyWorld(Topology::Bounded);
    bounded.addLandmark({c.landmark, "seam", {}});
    EXPECT_EQ(look(bounded, lm_nav::core::poseAt(c.robot, c.heading)).findLandmark("seam"), nullptr);
  }
}

TEST(Locator, OcclusionByObstaclesAndLandmarks)
{
  World w = emptyWorld(Topology::Bounded);
  w.setObstacleBlocks({lm_nav::core::ObstacleBlock{49, 55, 3, 1}});
  w.addLandmark({Cell{50, 60}, "hidden", {}});
  w.addLandmark({Cell{60, 50}, "front", {}});
  w.addLandmark({Cell{65, 50}, "behind_front", {}});
  const Pose p = lm_nav::core::poseAt(Cell{50, 50}, 90.0);
  const auto obs = look(w, p);
  EXPECT_EQ(obs.findLandmark("hidden"), nullptr);
  EXPECT_NE(obs.findLandmark("front"), nullptr);
  EXPECT_EQ(obs.findLandmark("behind_front"), nullptr) << "landmarks block sight too";
  lm_nav::core::SensorParams see_through;
  see_through.occlusion = false;
  const auto clear = look(w, p, see_through);
  EXPECT_NE(clear.findLandmark("hidden"), nullptr);
  EXPECT_NE(clear.findLandmark("behind_front"), nullptr);
}

TEST(Locator, OcclusionAcrossTheSeam)
{
  World torus = emptyWorld(Topology::Torus);
  torus.setObstacleBlocks({lm_nav::core::ObstacleBlock{99, 49, 1, 3}});
  torus.addLandmark({Cell{95, 50}, "seam", {}});
  EXPECT_EQ(look(torus, lm_nav::core::poseAt(Cell{1, 50}, 180.0)).findLandmark("seam"), nullptr);
}

TEST(Locator, TargetAndNestAreObjectsAndTheTargetDoesNotBlockSight)
{
  World w = emptyWorld(Topology::Bounded);
  w.setTarget({"food", Cell{50, 55}});
  w.addLandmark({Cell{50, 60}, "beyond_target", {}});
  const auto obs = look(w, lm_nav::core::poseAt(Cell{50, 50}, 90.0));
  ASSERT_NE(obs.findObject("food"), nullptr);
  EXPECT_DOUBLE_EQ(obs.findObject("food")->distance, 5.0);
  EXPECT_NE(obs.findLandmark("beyond_target"), nullptr);
  EXPECT_EQ(obs.findObject("nest"), nullptr) << "home (50, 20) is behind and out of range";
  const auto at_home = look(w, lm_nav::core::poseAt(Cell{50, 20}, 270.0));
  ASSERT_NE(at_home.findObject("nest"), nullptr);
  EXPECT_DOUBLE_EQ(at_home.findObject("nest")->distance, 0.0);
}

TEST(ObstacleSensors, LeftRightAndEdges)
{
  World w = emptyWorld(Topology::Bounded);
  w.setObstacleBlocks({lm_nav::core::ObstacleBlock{49, 51, 1, 1}});  // ahead-left of (50, 50) facing north
  lm_nav::core::SensorParams sp;
  auto probes = lm_nav::core::obstacleProbes(w, lm_nav::core::poseAt(Cell{50, 50}, 90.0), sp);
  EXPECT_TRUE(probes.first);
  EXPECT_FALSE(probes.second);
  probes = lm_nav::core::obstacleProbes(w, lm_nav::core::poseAt(Cell{48, 50}, 90.0), sp);  // now ahead-right
  EXPECT_FALSE(probes.first);
  EXPECT_TRUE(probes.second);
  // Facing the bounded edge: both sides feel it; on a torus nothing is there.
  probes = lm_nav::core::obstacleProbes(w, lm_nav::core::poseAt(Cell{20, 99}, 90.0), sp);
  EXPECT_TRUE(probes.first && probes.second);
  World torus = emptyWorld(Topology::Torus);
  probes = lm_nav::core::obstacleProbes(torus, lm_nav::core::poseAt(Cell{20, 99}, 90.0), sp);
  EXPECT_FALSE(probes.first || probes.second);
  // A bump sets both.
  lm_nav::core::Rng rng(1);
  const auto obs = lm_nav::core::observe(torus, lm_nav::core::poseAt(Cell{20, 20}, 90.0), true, 3, sp, rng);
  EXPECT_TRUE(obs.obstacle_left && obs.obstacle_right && obs.bump);
  EXPECT_EQ(obs.tick, 3);
}

TEST(Kinematics, TorusWrapsAtAllFourEdges)
{
  World torus = emptyWorld(Topology::Torus);
  lm_nav::core::KinematicsParams kp;
  const struct
  {
    Cell start;
    double heading;
    double x, y;
  } cases[] = {{{99, 10}, 0.0, 0.5, 10.5},
               {{0, 10}, 180.0, 99.5, 10.5},
               {{10, 99}, 90.0, 10.5, 0.5},
               {{10, 0}, 270.0, 10.5, 99.5}};
  for (const auto& c : cases)
  {
    Pose p = lm_nav::core::poseAt(c.start, c.heading);
    EXPECT_FALSE(lm_nav::core::applyAction(torus, p, Action::GoFwd, kp));
    EXPECT_NEAR(p.x, c.x, 1e-9);
    EXPECT_NEAR(p.y, c.y, 1e-9);
    // And the same edge blocks on a bounded grid, leaving the pose unchanged.
    World bounded = emptyWorld(Topology::Bounded);
    Pose q = lm_nav::core::poseAt(c.start, c.heading);
    EXPECT_TRUE(lm_nav::core::applyAction(bounded, q, Action::GoFwd, kp));
    EXPECT_DOUBLE_EQ(q.x, c.start.x + 0.5);
    EXPECT_DOUBLE_EQ(q.y, c.start.y + 0.5);
  }
}

TEST(SharedWorld, OccupiedCellsAreObstaclesToTheProbes)
{
  // The cells of ObstacleSensors.LeftRightAndEdges, held by another robot instead of a block.
  const World w = emptyWorld(Topology::Bounded);
  lm_nav::core::Simulator sim(w, lm_nav::core::SimParams(), lm_nav::core::Rng(1));
  const int id = sim.addRobot(lm_nav::core::poseAt(Cell{50, 50}, 90.0));
  auto obs = sim.observe(id);
  EXPECT_FALSE(obs.obstacle_left || obs.obstacle_right);
  sim.setOccupied({Cell{49, 51}});
  obs = sim.observe(id);
  EXPECT_TRUE(obs.obstacle_left);
  EXPECT_FALSE(obs.obstacle_right);
  sim.setOccupied({Cell{51, 51}});
  obs = sim.observe(id);
  EXPECT_FALSE(obs.obstacle_left);
  EXPECT_TRUE(obs.obstacle_right);
  EXPECT_FALSE(obs.bump);
  sim.setOccupied({});
  obs = sim.observe(id);
  EXPECT_FALSE(obs.obstacle_left || obs.obstacle_right);
}

TEST(SharedWorld, AnOccupiedCellBlocksTheMoveIntoIt)
{
  const World w = emptyWorld(Topology::Bounded);
  lm_nav::core::Simulator sim(w, lm_nav::core::SimParams(), lm_nav::core::Rng(1));
  const int id = sim.addRobot(lm_nav::core::poseAt(Cell{50, 50}, 90.0));
  sim.setOccupied({Cell{50, 51}, Cell{10, 10}});
  sim.apply(id, Action::GoFwd);
  EXPECT_NEAR(sim.pose(id).y, 50.5, 1e-9) << "blocked as by a wall";
  const auto obs = sim.observe(id);
  EXPECT_TRUE(obs.bump && obs.obstacle_left && obs.obstacle_right);
  // A turn is never blocked, and a move away is free.
  sim.apply(id, Action::GoBack);
  EXPECT_NEAR(sim.pose(id).y, 49.5, 1e-9);
  EXPECT_FALSE(sim.observe(id).bump);
  // Once the cell is free again the move happens.
  sim.setOccupied({});
  sim.apply(id, Action::GoFwd);
  sim.apply(id, Action::GoFwd);
  EXPECT_NEAR(sim.pose(id).y, 51.5, 1e-9);
}

TEST(SharedWorld, NoOccupiedCellsChangesNothing)
{
  // With sensor noise on, the same stream gives the same observations with the hook left empty.
  const World w = emptyWorld(Topology::Bounded);
  lm_nav::core::SimParams p;
  p.sensors.bearing_noise_deg = 4;
  p.slip = 0.2;
  lm_nav::core::Simulator plain(w, p, lm_nav::core::Rng(5));
  lm_nav::core::Simulator hooked(w, p, lm_nav::core::Rng(5));
  const int a = plain.addRobot(lm_nav::core::poseAt(Cell{50, 50}, 90.0));
  const int b = hooked.addRobot(lm_nav::core::poseAt(Cell{50, 50}, 90.0));
  const Action actions[] = {Action::GoFwd, Action::GoLeft, Action::GoFwd, Action::GoRight, Action::GoBack};
  for (int i = 0; i < 50; ++i)
  {
    hooked.setOccupied({});
    plain.apply(a, actions[i % 5]);
    hooked.apply(b, actions[i % 5]);
    ASSERT_EQ(plain.pose(a).x, hooked.pose(b).x) << i;
    ASSERT_EQ(plain.pose(a).y, hooked.pose(b).y) << i;
    ASSERT_EQ(plain.observe(a).obstacle_left, hooked.observe(b).obstacle_left) << i;
  }
}

TEST(Kinematics, TurnsMovesAndBumps)
{
  World w = emptyWorld(Topology::Bounded);
  w.setObstacleBlocks({lm_nav::core::ObstacleBlock{50, 52, 1, 1}});
  lm_nav::core::KinematicsParams kp;
  Pose p = lm_nav::core::poseAt(Cell{50, 50}, 90.0);
  EXPECT_FALSE(lm_nav::core::applyAction(w, p, Action::GoFwd, kp));
  EXPECT_NEAR(p.y, 51.5, 1e-9);
  EXPECT_TRUE(lm_nav::core::applyAction(w, p, Action::GoFwd, kp)) << "obstacle ahead";
  EXPECT_NEAR(p.y, 51.5, 1e-9);
  EXPECT_FALSE(lm_nav::core::applyAction(w, p, Action::GoBack, kp));
  EXPECT_NEAR(p.y, 50.5, 1e-9);
  lm_nav::core::applyAction(w, p, Action::GoLeft, kp);
  EXPECT_DOUBLE_EQ(p.heading_deg, 135.0);
  lm_nav::core::applyAction(w, p, Action::GoRight, kp);
  lm_nav::core::applyAction(w, p, Action::GoRight, kp);
  lm_nav::core::applyAction(w, p, Action::GoRight, kp);
  EXPECT_DOUBLE_EQ(p.heading_deg, 0.0);
  lm_nav::core::applyAction(w, p, Action::GoRight, kp);
  EXPECT_DOUBLE_EQ(p.heading_deg, 315.0);
  const Pose before = p;
  EXPECT_FALSE(lm_nav::core::applyAction(w, p, Action::Stop, kp));
  EXPECT_EQ(p.x, before.x);
  kp.turn_step_deg = 30;
  lm_nav::core::applyAction(w, p, Action::GoLeft, kp);
  EXPECT_DOUBLE_EQ(p.heading_deg, 345.0);
}

TEST(Kinematics, DiagonalMoveCannotCutThroughAnObstacleCorner)
{
  World w = emptyWorld(Topology::Bounded);
  w.setObstacleBlocks({lm_nav::core::ObstacleBlock{51, 50, 1, 1}, lm_nav::core::ObstacleBlock{50, 51, 1, 1}});
  lm_nav::core::KinematicsParams kp;
  Pose p{50.9, 50.9, 45.0};
  EXPECT_TRUE(lm_nav::core::applyAction(w, p, Action::GoFwd, kp));
}

TEST(SensorParams, BadValuesNameTheParameter)
{
  lm_nav::core::SensorParams sp;
  sp.view_range = 0;
  try
  {
    sp.validate();
    FAIL() << "view_range 0 accepted";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_STREQ(e.what(), "parameter 'view_range' = 0: must be > 0");
  }
  sp = lm_nav::core::SensorParams();
  sp.colour_confusion_prob = 1.5;
  EXPECT_THROW(sp.validate(), std::invalid_argument);
  lm_nav::core::KinematicsParams kp;
  kp.turn_step_deg = 0;
  EXPECT_THROW(kp.validate(), std::invalid_argument);
}

TEST(Noise, SeededAndBounded)
{
  World w = emptyWorld(Topology::Bounded);
  w.addLandmark({Cell{60, 51}, "a", {}});
  w.addLandmark({Cell{50, 62}, "b", {}});
  lm_nav::core::SensorParams sp;
  sp.bearing_noise_deg = 10;
  sp.distance_noise_pct = 20;
  sp.colour_confusion_prob = 0.5;
  lm_nav::core::Rng r1(3), r2(3);
  const auto exact = look(w, lm_nav::core::poseAt(Cell{50, 50}, 90.0));
  bool any_noise = false;
  for (int i = 0; i < 50; ++i)
  {
    const auto o1 = lm_nav::core::observe(w, lm_nav::core::poseAt(Cell{50, 50}, 90.0), false, i, sp, r1);
    const auto o2 = lm_nav::core::observe(w, lm_nav::core::poseAt(Cell{50, 50}, 90.0), false, i, sp, r2);
    ASSERT_EQ(o1.landmarks.size(), o2.landmarks.size());
    for (size_t k = 0; k < o1.landmarks.size(); ++k)
    {
      EXPECT_EQ(o1.landmarks[k].colour, o2.landmarks[k].colour);
      EXPECT_EQ(o1.landmarks[k].bearing_deg, o2.landmarks[k].bearing_deg);
      EXPECT_GE(o1.landmarks[k].bearing_deg, 0.0);
      EXPECT_LE(o1.landmarks[k].bearing_deg, 180.0);
      const auto* truth = exact.findLandmark(o1.landmarks[k].colour);
      any_noise = any_noise || !truth || truth->bearing_deg != o1.landmarks[k].bearing_deg;
    }
  }
  EXPECT_TRUE(any_noise);
}
}  // namespace

namespace
{
void expectSameObservation(const lm_nav::core::Observation& a, const lm_nav::core::Observation& b)
{
  ASSERT_EQ(a.landmarks.size(), b.landmarks.size());
  for (size_t i = 0; i < a.landmarks.size(); ++i)
  {
    EXPECT_EQ(a.landmarks[i].colour, b.landmarks[i].colour);
    EXPECT_EQ(a.landmarks[i].bearing_deg, b.landmarks[i].bearing_deg);
    EXPECT_EQ(a.landmarks[i].distance, b.landmarks[i].distance);
    EXPECT_EQ(a.landmarks[i].direction, b.landmarks[i].direction);
  }
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (size_t i = 0; i < a.objects.size(); ++i)
  {
    EXPECT_EQ(a.objects[i].colour, b.objects[i].colour);
    EXPECT_EQ(a.objects[i].bearing_deg, b.objects[i].bearing_deg);
  }
  EXPECT_EQ(a.obstacle_left, b.obstacle_left);
  EXPECT_EQ(a.obstacle_right, b.obstacle_right);
}
}  // namespace

TEST(Locator, LookingOnlyAtNearbyLandmarksGivesTheSameObservation)
{
  // Poses anywhere in a cell (off centre, on its edges), any heading, noise and colour mix-ups
  // on: observeAmong() over landmarksNear() of the cell must see what observe() sees.
  lm_nav::core::SensorParams sp;
  sp.bearing_noise_deg = 4.0;
  sp.distance_noise_pct = 5.0;
  sp.colour_confusion_prob = 0.1;
  size_t filtered = 0, seen = 0;
  for (const Topology t : {Topology::Bounded, Topology::Torus})
  {
    for (int size : {100, 25})
    {
      World w(size, size, t);
      w.setHome(lm_nav::core::Home{Cell{1, 1}, 90.0, "nest"});
      lm_nav::core::Rng place(3);
      for (int i = 0; i < 60; ++i)
      {
        const Cell c{place.uniformInt(0, size - 1), place.uniformInt(0, size - 1)};
        if (w.isFree(c) && c != w.home().cell)
          w.addLandmark(lm_nav::core::Landmark{c, "lm_" + std::to_string(i), {}});
      }
      lm_nav::core::ProbeDirections directions;
      for (int k = 0; k < 3000; ++k)
      {
        const Pose p{place.uniformInt(0, size * 4 - 1) / 4.0 + (k % 3) * 0.1, place.uniformInt(0, size * 4 - 1) / 4.0,
                     place.uniformInt(0, 15) * 22.5};
        const Cell c = World::cellOf(p.x, p.y);
        if (!w.inside(c))
          continue;
        const std::vector<uint32_t> near = lm_nav::core::landmarksNear(w, c.x + 0.5, c.y + 0.5, std::sqrt(0.5), 20.0);
        filtered += near.size() < w.landmarks().size();
        lm_nav::core::Rng a(k), b(k);
        const auto all = lm_nav::core::observe(w, p, k % 2 == 0, k, sp, a);
        seen += all.landmarks.size();
        expectSameObservation(
            all, lm_nav::core::observeAmong(w, p, k % 2 == 0, k, sp, b, directions, near.data(), near.size()));
        EXPECT_EQ(a.uniformInt(0, 1000000), b.uniformInt(0, 1000000)) << "the same draws";
      }
    }
  }
  EXPECT_GT(filtered, 0u);
  EXPECT_GT(seen, 0u);
}
