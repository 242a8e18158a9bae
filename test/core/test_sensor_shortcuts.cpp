// The locator's shortcuts (squared ranges before hypot, what lies behind before atan2, lines of
// sight stepping the grid cell, the end cell looked at only in the last step, kept probe and move
// directions, the truncating floor) give exactly what the plain code in sensor_oracle.h gives: bit
// for bit, draw for draw, at the range limit, at the edges of the field of view, across a torus's
// seam and on rays that graze obstacle corners.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "lm_nav/core/sensors.h"
#include "lm_nav/core/simulator.h"
#include "sensor_oracle.h"

using lm_nav::core::Action;
using lm_nav::core::Cell;
using lm_nav::core::Observation;
using lm_nav::core::Pose;
using lm_nav::core::Rng;
using lm_nav::core::SensorParams;
using lm_nav::core::Topology;
using lm_nav::core::World;

namespace
{
/// Counts what the comparisons covered, so that a test can check it met the cases it is about.
struct Coverage
{
  size_t observations = 0;
  size_t seen = 0;
  size_t hidden = 0;  ///< in range and in the field of view, behind something
};

void expectSame(const Observation& want, const Observation& got, const std::string& where)
{
  ASSERT_EQ(want.landmarks.size(), got.landmarks.size()) << where;
  for (size_t i = 0; i < want.landmarks.size(); ++i)
  {
    EXPECT_EQ(want.landmarks[i].colour, got.landmarks[i].colour) << where;
    EXPECT_EQ(want.landmarks[i].bearing_deg, got.landmarks[i].bearing_deg) << where;
    EXPECT_EQ(want.landmarks[i].distance, got.landmarks[i].distance) << where;
    EXPECT_EQ(want.landmarks[i].direction, got.landmarks[i].direction) << where;
  }
  ASSERT_EQ(want.objects.size(), got.objects.size()) << where;
  for (size_t i = 0; i < want.objects.size(); ++i)
  {
    EXPECT_EQ(want.objects[i].colour, got.objects[i].colour) << where;
    EXPECT_EQ(want.objects[i].bearing_deg, got.objects[i].bearing_deg) << where;
    EXPECT_EQ(want.objects[i].distance, got.objects[i].distance) << where;
    EXPECT_EQ(want.objects[i].direction, got.objects[i].direction) << where;
  }
  EXPECT_EQ(want.tick, got.tick) << where;
  EXPECT_EQ(want.obstacle_left, got.obstacle_left) << where;
  EXPECT_EQ(want.obstacle_right, got.obstacle_right) << where;
  EXPECT_EQ(want.bump, got.bump) << where;
}

std::string poseText(const Pose& p)
{
  char buf[128];
  std::snprintf(buf, sizeof(buf), "pose (%.17g, %.17g) heading %.17g", p.x, p.y, p.heading_deg);
  return buf;
}

/// observe() and observeAmong() over landmarksNear() against the oracle, with the same stream.
void checkPose(const World& w, const Pose& p, const SensorParams& sp, lm_nav::core::ProbeDirections& directions,
               uint64_t seed, Coverage& cov)
{
  Rng want_rng(seed), all_rng(seed), among_rng(seed);
  const Observation want = lm_nav::oracle::observe(w, p, seed % 3 == 0, static_cast<int>(seed), sp, want_rng);
  const std::string where = poseText(p);
  expectSame(want, lm_nav::core::observe(w, p, seed % 3 == 0, static_cast<int>(seed), sp, all_rng), where);
  const Cell c = World::cellOf(p.x, p.y);
  if (w.inside(c))
  {
    const std::vector<uint32_t> near =
        lm_nav::core::landmarksNear(w, c.x + 0.5, c.y + 0.5, std::sqrt(0.5), sp.view_range);
    expectSame(want,
               lm_nav::core::observeAmong(w, p, seed % 3 == 0, static_cast<int>(seed), sp, among_rng, directions,
                                          near.data(), near.size()),
               where + " (nearby landmarks only)");
    Rng want_after = want_rng;
    EXPECT_EQ(want_after.uniformInt(0, 1 << 30), among_rng.uniformInt(0, 1 << 30)) << where << ": the same draws";
  }
  EXPECT_EQ(want_rng.uniformInt(0, 1 << 30), all_rng.uniformInt(0, 1 << 30)) << where << ": the same draws";
  ++cov.observations;
  cov.seen += want.landmarks.size();
  SensorParams clear = sp;
  clear.occlusion = false;
  Rng r(seed);
  cov.hidden += lm_nav::oracle::observe(w, p, false, 0, clear, r).landmarks.size() - want.landmarks.size();
}

/// A world with obstacles, landmarks, a target and home at random.
World randomWorld(int width, int height, Topology t, Rng& rng, double density)
{
  World w(width, height, t);
  w.setHome(lm_nav::core::Home{Cell{0, 0}, 90.0, "nest"});
  std::vector<lm_nav::core::ObstacleBlock> blocks;
  for (int i = 0; i < static_cast<int>(width * height * density); ++i)
  {
    const lm_nav::core::ObstacleBlock b{rng.uniformInt(0, width - 1), rng.uniformInt(0, height - 1), 1, 1};
    if (b.x != 0 || b.y != 0)
      blocks.push_back(b);
  }
  w.setObstacleBlocks(blocks);
  for (int i = 0; i < std::max(2, width * height / 60); ++i)
  {
    const Cell c{rng.uniformInt(0, width - 1), rng.uniformInt(0, height - 1)};
    if (w.isFree(c) && c != w.home().cell)
      w.addLandmark(lm_nav::core::Landmark{c, "lm_" + std::to_string(i), {}});
  }
  for (int tries = 0; tries < 100 && !w.target(); ++tries)
  {
    const Cell c{rng.uniformInt(0, width - 1), rng.uniformInt(0, height - 1)};
    if (w.isFree(c) && c != w.home().cell)
      w.setTarget(lm_nav::core::Target{"food", c});
  }
  return w;
}

/// Positions that are hard on rounding: on cell edges and corners, a hair either side of them,
/// centres, and anything at all.
double trickyCoordinate(Rng& rng, int size)
{
  const double base = rng.uniformInt(0, size - 1);
  switch (rng.uniformInt(0, 6))
  {
    case 0:
      return base;
    case 1:
      return std::nextafter(base + 1.0, 0.0);
    case 2:
      return base + 0.5;
    case 3:
      return base + (rng.bernoulli(0.5) ? 1e-12 : 1.0 - 1e-12);
    case 4:
      return base + rng.uniformInt(0, 3) * 0.25;
    case 5:
      return base + std::fmod(rng.uniformInt(1, 40) * M_SQRT1_2, 1.0);  // after diagonal moves
    default:
      return base + rng.uniform01();
  }
}

double trickyHeading(Rng& rng)
{
  switch (rng.uniformInt(0, 3))
  {
    case 0:
      return rng.uniformInt(0, 7) * 45.0;
    case 1:
      return rng.uniformInt(0, 15) * 22.5;
    case 2:
      return rng.uniformInt(-1000, 1000) * 0.37;  // negative and beyond a lap too
    default:
      return rng.uniform(0.0, 360.0);
  }
}
}  // namespace

TEST(SensorShortcuts, FloorToIntIsStdFloor)
{
  std::vector<double> values = {0.0,
                                -0.0,
                                0.5,
                                -0.5,
                                1.0,
                                -1.0,
                                1e-300,
                                -1e-300,
                                2.5,
                                -2.5,
                                99.99999999999999,
                                -99.99999999999999,
                                1073741824.5,
                                -1073741824.5,
                                2147483646.75,
                                -2147483647.75};
  for (int i = -50; i <= 50; ++i)
  {
    values.push_back(std::nextafter(static_cast<double>(i), -1e9));
    values.push_back(std::nextafter(static_cast<double>(i), 1e9));
    values.push_back(static_cast<double>(i));
  }
  for (double v : values)
    EXPECT_EQ(static_cast<int>(std::floor(v)), World::floorToInt(v)) << std::to_string(v);
  Rng rng(5);
  for (int i = 0; i < 20000; ++i)
  {
    const double v = rng.uniform(-1e6, 1e6);
    ASSERT_EQ(static_cast<int>(std::floor(v)), World::floorToInt(v)) << v;
  }
}

TEST(SensorShortcuts, LineOfSightIsTheCellByCellWalk)
{
  // Any end points (not only cell centres), grids down to one cell where a walk laps the torus,
  // end points on cell edges and corners, segments along grid lines and through corners.
  Rng rng(11);
  size_t blocked = 0, clear = 0;
  for (const Topology t : {Topology::Bounded, Topology::Torus})
  {
    for (int size : {1, 2, 3, 5, 17, 40})
    {
      const World w = randomWorld(size, size + (size > 2 ? 1 : 0), t, rng, 0.3);
      for (int k = 0; k < 3000; ++k)
      {
        const double ax = trickyCoordinate(rng, w.width()), ay = trickyCoordinate(rng, w.height());
        double bx = trickyCoordinate(rng, w.width()), by = trickyCoordinate(rng, w.height());
        if (k % 5 == 0)  // through the corners: 45 degree diagonals from a corner
        {
          const double d = rng.uniformInt(-6, 6);
          bx = std::floor(ax) + d;
          by = std::floor(ay) + (rng.bernoulli(0.5) ? d : -d);
        }
        const bool want = lm_nav::oracle::lineOfSight(w, ax, ay, bx, by);
        ASSERT_EQ(want, lm_nav::core::lineOfSight(w, ax, ay, bx, by))
            << toString(t) << " " << size << ": (" << ax << ", " << ay << ") to (" << bx << ", " << by << ")";
        (want ? clear : blocked) += 1;
      }
    }
  }
  EXPECT_GT(blocked, 1000u);
  EXPECT_GT(clear, 1000u);
}

TEST(SensorShortcuts, RangeLimitExactlyAndAHairEitherSide)
{
  // A landmark 20 cells east of the robot: hypot is exactly the range, and a few ulps either way of
  // it; view ranges that are irrational (the diagonal of a 5 x 5 offset) and a hair off them.
  World w(100, 100, Topology::Bounded);
  w.setHome(lm_nav::core::Home{Cell{1, 1}, 90.0, "nest"});
  w.addLandmark({Cell{70, 50}, "east", {}});
  w.addLandmark({Cell{55, 55}, "diagonal", {}});
  w.addLandmark({Cell{53, 54}, "three_four", {}});
  Coverage cov;
  lm_nav::core::ProbeDirections directions;
  uint64_t seed = 1;
  size_t at_limit_seen = 0, at_limit_missed = 0;
  for (double range : {20.0, std::nextafter(20.0, 0.0), std::nextafter(20.0, 30.0), std::sqrt(50.0),
                       std::nextafter(std::sqrt(50.0), 0.0), std::nextafter(std::sqrt(50.0), 9.0), 5.0,
                       std::nextafter(5.0, 0.0), 1e-120})
  {
    SensorParams sp;
    sp.view_range = range;
    for (double off : {0.0, 1e-15, -1e-15, 1e-12, -1e-12, 1e-9, -1e-9, 3.5e-15, -3.5e-15})
    {
      for (double heading : {0.0, 45.0, 90.0})
      {
        for (const Pose& p :
             {Pose{50.5 + off, 50.5, heading}, Pose{50.5, 50.5 + off, heading}, Pose{50.5 + off, 50.5 - off, heading}})
        {
          checkPose(w, p, sp, directions, seed++, cov);
          Rng r(1);
          const Observation o = lm_nav::oracle::observe(w, p, false, 0, sp, r);
          (o.findLandmark("east") ? at_limit_seen : at_limit_missed) += range == 20.0 && heading == 0.0;
        }
      }
    }
  }
  EXPECT_GT(at_limit_seen, 0u) << "some poses see the landmark at exactly the range";
  EXPECT_GT(at_limit_missed, 0u) << "some poses a hair further off do not";
}

TEST(SensorShortcuts, FieldOfViewEdgesAndWhatLiesBehind)
{
  // Landmarks straight to the right and left (bearing 0 and 180: the edges of the field of view),
  // straight behind, and the robot nudged so that they lie a hair inside or outside the field of
  // view; headings a whole lap or more off and negative.
  World w(100, 100, Topology::Bounded);
  w.setHome(lm_nav::core::Home{Cell{1, 1}, 90.0, "nest"});
  w.addLandmark({Cell{60, 50}, "x_plus", {}});
  w.addLandmark({Cell{40, 50}, "x_minus", {}});
  w.addLandmark({Cell{50, 62}, "y_plus", {}});
  w.addLandmark({Cell{50, 38}, "y_minus", {}});
  w.addLandmark({Cell{57, 57}, "diag", {}});
  w.addLandmark({Cell{43, 43}, "anti_diag", {}});
  SensorParams sp;
  sp.bearing_noise_deg = 0.0;
  Coverage cov;
  lm_nav::core::ProbeDirections directions;
  uint64_t seed = 1;
  for (double heading : {0.0, 90.0, 180.0, 270.0, 45.0, 135.0, -90.0, 450.0, 720.0, 1e7, 89.99999999999999})
  {
    for (double off : {0.0, 1e-14, -1e-14, 1e-10, -1e-10, 1e-7, -1e-7, 1e-5, -1e-5, 1e-3, -1e-3})
    {
      for (const Pose& p : {Pose{50.5 + off, 50.5, heading}, Pose{50.5, 50.5 + off, heading},
                            Pose{50.5 + off, 50.5 + off, heading}, Pose{50.5 + off, 50.5 - off, heading}})
        checkPose(w, p, sp, directions, seed++, cov);
    }
  }
  EXPECT_GT(cov.seen, 0u);
  // The cases are on the edges: from the centre facing north, east and west are at 0 and 180.
  Rng r(1);
  const Observation o = lm_nav::oracle::observe(w, Pose{50.5, 50.5, 90.0}, false, 0, sp, r);
  ASSERT_NE(o.findLandmark("x_plus"), nullptr);
  EXPECT_EQ(o.findLandmark("x_plus")->bearing_deg, 0.0);
  ASSERT_NE(o.findLandmark("x_minus"), nullptr);
  EXPECT_EQ(o.findLandmark("x_minus")->bearing_deg, 180.0);
}

TEST(SensorShortcuts, TorusSeamsAndHalfLaps)
{
  // Small tori where the range is more than half a lap (the short way round changes within a
  // cell), landmarks exactly half a lap away, robots on the seams.
  Rng rng(21);
  Coverage cov;
  uint64_t seed = 1;
  for (int size : {7, 25, 30, 41})
  {
    World w = randomWorld(size, size, Topology::Torus, rng, 0.1);
    lm_nav::core::ProbeDirections directions;
    for (int k = 0; k < 400; ++k)
    {
      const double x =
          k % 4 == 0 ? 0.0
                     : (k % 4 == 1 ? std::nextafter(static_cast<double>(size), 0.0) : trickyCoordinate(rng, size));
      const double y = trickyCoordinate(rng, size);
      SensorParams sp;
      sp.view_range = k % 2 ? 20.0 : 0.5 * size;
      sp.bearing_noise_deg = k % 3 == 0 ? 3.0 : 0.0;
      sp.colour_confusion_prob = k % 5 == 0 ? 0.3 : 0.0;
      checkPose(w, Pose{x, y, trickyHeading(rng)}, sp, directions, seed++, cov);
      checkPose(w, Pose{y, x, trickyHeading(rng)}, sp, directions, seed++, cov);
    }
  }
  EXPECT_GT(cov.seen, 100u);
  EXPECT_GT(cov.hidden, 10u);
}

TEST(SensorShortcuts, RaysGrazingObstacleCorners)
{
  // Obstacles on a chessboard pattern: every diagonal ray from a cell centre runs through corners
  // where two obstacles touch; robots at centres and a hair off them.
  for (const Topology t : {Topology::Bounded, Topology::Torus})
  {
    World w(40, 40, t);
    w.setHome(lm_nav::core::Home{Cell{20, 20}, 90.0, "nest"});
    std::vector<lm_nav::core::ObstacleBlock> blocks;
    for (int y = 0; y < 40; ++y)
    {
      for (int x = 0; x < 40; ++x)
      {
        if ((x + y) % 2 == 1 && (x % 6 == 1 || y % 6 == 4))
          blocks.push_back({x, y, 1, 1});
      }
    }
    w.setObstacleBlocks(blocks);
    int n = 0;
    for (int y = 0; y < 40; y += 3)
    {
      for (int x = 0; x < 40; x += 4)
      {
        const Cell c{x, y};
        if (w.isFree(c) && c != w.home().cell)
          w.addLandmark({c, "lm_" + std::to_string(n++), {}});
      }
    }
    Coverage cov;
    lm_nav::core::ProbeDirections directions;
    SensorParams sp;
    uint64_t seed = 1;
    for (int y = 0; y < 40; ++y)
    {
      for (int x = 0; x < 40; ++x)
      {
        if (!w.isFree(Cell{x, y}))
          continue;
        for (double off : {0.0, 1e-12, -1e-12})
          checkPose(w, Pose{x + 0.5 + off, y + 0.5 - off, (x + y) % 8 * 45.0}, sp, directions, seed++, cov);
      }
    }
    EXPECT_GT(cov.seen, 100u) << toString(t);
    EXPECT_GT(cov.hidden, 100u) << toString(t);
  }
}

TEST(SensorShortcuts, RandomWorldsPosesAndNoise)
{
  Rng rng(31);
  Coverage cov;
  uint64_t seed = 1;
  for (const Topology t : {Topology::Bounded, Topology::Torus})
  {
    for (int size : {100, 25})
    {
      const World w = randomWorld(size, size, t, rng, 0.15);
      lm_nav::core::ProbeDirections directions;
      for (int k = 0; k < 1500; ++k)
      {
        SensorParams sp;
        sp.view_range = k % 4 == 0 ? 9.5 : 20.0;
        sp.bearing_noise_deg = k % 2 ? 4.0 : 0.0;
        sp.distance_noise_pct = k % 3 ? 5.0 : 0.0;
        sp.colour_confusion_prob = k % 5 ? 0.1 : 0.0;
        sp.occlusion = k % 7 != 0;
        checkPose(w, Pose{trickyCoordinate(rng, size), trickyCoordinate(rng, size), trickyHeading(rng)}, sp, directions,
                  seed++, cov);
      }
    }
  }
  EXPECT_GT(cov.observations, 5000u);
  EXPECT_GT(cov.seen, 1000u);
  EXPECT_GT(cov.hidden, 100u);
}

TEST(SensorShortcuts, KeptDirectionsForMoreHeadingsThanKept)
{
  // One ProbeDirections through eleven headings in turn (it keeps eight): the probes and the moves
  // are those computed afresh every time.
  Rng rng(41);
  const World w = randomWorld(30, 30, Topology::Torus, rng, 0.2);
  lm_nav::core::ProbeDirections directions;
  SensorParams sp;
  lm_nav::core::KinematicsParams kp;
  kp.step_length = 0.7;
  size_t probes_fired = 0, bumps = 0;
  for (int k = 0; k < 5000; ++k)
  {
    Pose p{trickyCoordinate(rng, 30), trickyCoordinate(rng, 30), (k % 11) * 33.0};
    const auto want = lm_nav::oracle::obstacleProbes(w, p, sp);
    EXPECT_EQ(want, lm_nav::core::obstacleProbes(w, p, sp, directions)) << poseText(p);
    probes_fired += want.first || want.second;
    Pose q = p;
    const Action a = k % 3 ? Action::GoFwd : Action::GoBack;
    const bool bump = lm_nav::oracle::applyAction(w, p, a, kp);
    EXPECT_EQ(bump, lm_nav::core::applyAction(w, q, a, kp, directions)) << poseText(q);
    EXPECT_EQ(p.x, q.x);
    EXPECT_EQ(p.y, q.y);
    bumps += bump;
  }
  EXPECT_GT(probes_fired, 100u);
  EXPECT_GT(bumps, 100u);
}

TEST(SensorShortcuts, SimulatorRunsAsThePlainCode)
{
  // A robot driven at random through a simulator (nearby landmarks by squares, kept directions)
  // and through the plain code side by side: the same poses, observations and draws every tick.
  Rng rng(51);
  for (const Topology t : {Topology::Bounded, Topology::Torus})
  {
    const World w = randomWorld(60, 50, t, rng, 0.12);
    lm_nav::core::SimParams sim_params;
    sim_params.sensors.bearing_noise_deg = 2.0;
    sim_params.sensors.distance_noise_pct = 3.0;
    sim_params.sensors.colour_confusion_prob = 0.05;
    lm_nav::core::Simulator sim(w, sim_params, Rng(7));
    Rng oracle_rng(7);
    Pose pose{30.5, 25.5, 90.0};
    for (int i = 0; i < 100 && !w.isFree(World::cellOf(pose.x, pose.y)); ++i)
      pose.x = i + 0.5;
    const int id = sim.addRobot(pose);
    bool bump = false;
    size_t seen = 0;
    for (int tick = 1; tick <= 4000; ++tick)
    {
      const Observation want = lm_nav::oracle::observe(w, pose, bump, tick, sim_params.sensors, oracle_rng);
      expectSame(want, sim.observe(id), std::string(toString(t)) + " tick " + std::to_string(tick));
      seen += want.landmarks.size();
      const Action a = static_cast<Action>(rng.uniformInt(1, 4));
      bump = lm_nav::oracle::applyAction(w, pose, a, sim_params.kinematics);
      sim.apply(id, a);
      sim.advance();
      ASSERT_EQ(pose.x, sim.pose(id).x) << "tick " << tick;
      ASSERT_EQ(pose.y, sim.pose(id).y) << "tick " << tick;
      ASSERT_EQ(pose.heading_deg, sim.pose(id).heading_deg) << "tick " << tick;
    }
    EXPECT_GT(seen, 500u) << toString(t);
  }
}

TEST(SensorShortcuts, ColourLookUpsAreStringEquality)
{
  // Colours that share a length and a last character, a prefix, differ only in the first or a
  // middle character, the empty colour, and a colour seen twice (the first one is found).
  Observation obs;
  const std::vector<std::string> seen = {"lm_07", "lm_17", "", "x", "lm_0", "Lm_07", "lm_07", "lm_007", "nest"};
  for (const std::string& c : seen)
  {
    obs.landmarks.emplace_back();
    obs.landmarks.back().colour = c;
    obs.objects.push_back(obs.landmarks.back());
  }
  const std::vector<std::string> asked = {"lm_07", "lm_17", "lm_27",  "",        "x",    "y",    "lm_0", "lm_",
                                          "Lm_07", "lM_07", "lm_007", "lm_0007", "nest", "nesT", "food"};
  for (const std::string& c : asked)
  {
    const lm_nav::core::SeenObject* want = nullptr;
    for (const lm_nav::core::SeenObject& o : obs.landmarks)
    {
      if (o.colour == c)
      {
        want = &o;
        break;
      }
    }
    EXPECT_EQ(want, obs.findLandmark(c)) << "'" << c << "'";
    const lm_nav::core::SeenObject* got = obs.findObject(c);
    EXPECT_EQ(want == nullptr, got == nullptr) << "'" << c << "'";
    if (got && want)
    {
      EXPECT_EQ(got, &obs.objects[static_cast<size_t>(want - obs.landmarks.data())]) << "'" << c << "'";
    }
  }
  EXPECT_EQ(obs.findLandmark("lm_07"), &obs.landmarks[0]) << "the first of two";
  EXPECT_EQ(Observation().findLandmark("lm_07"), nullptr);
}
