// The odometer against the simulator's truth: without motion noise, map -> odom stays where the
// robot spawned (the odometry is the true motion, bumps included); with slip it drifts.
#include <gtest/gtest.h>
#include <tf2/utils.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "lm_nav/core/simulator.h"
#include "lm_nav/ros/frames.h"

namespace
{
using lm_nav::core::Action;

/// map -> odom after `steps` random actions from the centre of a walled 12 x 12 world (bumps
/// included); the largest distance of map -> odom from the spawning pose on the way.
double largestDrift(double slip, double cell_size, int steps)
{
  lm_nav::core::World world(12, 12, lm_nav::core::Topology::Bounded);
  world.setObstacleBlocks({{7, 2, 2, 6}});
  lm_nav::core::SimParams params;
  params.slip = slip;
  lm_nav::core::Simulator sim(world, params, lm_nav::core::Rng(7));
  const int id = sim.addRobot(lm_nav::core::poseAt({3, 3}, 90.0));
  lm_nav::Frames frames;
  frames.cell_size = cell_size;
  lm_nav::Odometer odometer(params.kinematics, cell_size);
  const tf2::Transform spawn = frames.toTf(sim.pose(id));
  lm_nav::core::Rng choice(11);
  double drift = 0.0;
  int bumps = 0;
  for (int i = 0; i < steps; ++i)
  {
    const Action a = static_cast<Action>(choice.uniformInt(0, 4));
    sim.apply(id, a);
    sim.advance();
    const bool bump = sim.observe(id).bump;
    bumps += bump ? 1 : 0;
    odometer.count(a, bump);
    const tf2::Transform correction = frames.toTf(sim.pose(id)) * odometer.pose().inverse();
    drift = std::max(drift, (correction.getOrigin() - spawn.getOrigin()).length());
    drift = std::max(drift, correction.getRotation().angleShortestPath(spawn.getRotation()));
  }
  EXPECT_GT(bumps, 10) << "the walk is meant to bump into walls";
  return drift;
}

TEST(Frames, WithoutSlipTheOdometryIsTheTrueMotion)
{
  EXPECT_LT(largestDrift(0.0, 1.0, 2000), 1e-9);
  EXPECT_LT(largestDrift(0.0, 0.25, 2000), 1e-9);
}

TEST(Frames, SlipShowsAsDrift)
{
  EXPECT_GT(largestDrift(0.1, 1.0, 2000), 1.0);
}

TEST(Frames, PosesAreInMetresAndRadians)
{
  lm_nav::Frames frames;
  frames.cell_size = 2.0;
  const tf2::Transform t = frames.toTf({2.5, 1.5, 90.0});
  EXPECT_DOUBLE_EQ(t.getOrigin().x(), 5.0);
  EXPECT_DOUBLE_EQ(t.getOrigin().y(), 3.0);
  EXPECT_NEAR(tf2::getYaw(t.getRotation()), M_PI / 2, 1e-12);
  EXPECT_EQ(frames.odomOf("scout"), "scout/odom");
  EXPECT_EQ(frames.baseOf("scout"), "scout/base_link");
}

TEST(Frames, TheOdometerCountsCommandedMotion)
{
  lm_nav::core::KinematicsParams k;
  lm_nav::Odometer odometer(k, 0.5);
  odometer.count(Action::GoLeft, false);
  EXPECT_NEAR(odometer.lastTurn(), M_PI / 4, 1e-12);
  odometer.count(Action::GoFwd, false);
  EXPECT_DOUBLE_EQ(odometer.lastForward(), 0.5);
  odometer.count(Action::GoBack, true);
  EXPECT_DOUBLE_EQ(odometer.lastForward(), 0.0) << "a blocked move is not counted";
  odometer.count(Action::Stop, false);
  EXPECT_DOUBLE_EQ(odometer.lastTurn(), 0.0);
  EXPECT_NEAR(odometer.pose().getOrigin().x(), 0.5 * std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(odometer.pose().getOrigin().y(), 0.5 * std::sqrt(0.5), 1e-12);
  for (int i = 0; i < 7; ++i)
    odometer.count(Action::GoLeft, false);
  EXPECT_NEAR(tf2::getYaw(odometer.pose().getRotation()), 0.0, 1e-12) << "eight turns are a full circle";
  odometer.reset();
  EXPECT_DOUBLE_EQ(odometer.pose().getOrigin().length(), 0.0);
}

TEST(Frames, TheOdometrysCovarianceIsTheSlipModelsAndZeroWithoutSlip)
{
  lm_nav::core::KinematicsParams k;
  lm_nav::Odometer exact(k, 0.5);
  exact.count(Action::GoFwd, false);
  exact.count(Action::GoLeft, false);
  for (double v : exact.poseCovariance())
    EXPECT_EQ(v, 0.0) << "without slip the odometry is exact";
  const double p = 0.2, length = 0.5, turn = M_PI / 4;
  lm_nav::Odometer odometer(k, length, p);
  for (int i = 0; i < 10; ++i)
    odometer.count(Action::GoFwd, false);  // heading 0: along x
  EXPECT_NEAR(odometer.poseCovariance()[0], 10 * p * (1 - p) * length * length, 1e-12);
  EXPECT_NEAR(odometer.poseCovariance()[7], 0.0, 1e-12);
  EXPECT_NEAR(odometer.twistCovariance(0.1)[0], p * (1 - p) * length * length / 0.01, 1e-9);
  odometer.count(Action::GoLeft, false);
  odometer.count(Action::GoLeft, false);  // heading 90: along y
  for (int i = 0; i < 4; ++i)
    odometer.count(Action::GoFwd, false);
  EXPECT_NEAR(odometer.poseCovariance()[7], 4 * p * (1 - p) * length * length, 1e-12);
  EXPECT_NEAR(odometer.poseCovariance()[35], 2 * p * turn * turn, 1e-12);
  EXPECT_NEAR(odometer.poseCovariance()[1], odometer.poseCovariance()[6], 1e-15) << "symmetric";
  odometer.reset();
  EXPECT_EQ(odometer.poseCovariance()[0], 0.0);
}

TEST(Frames, TheSlipModelsVarianceIsWhatTheSimulatorsSlipGives)
{
  // 3000 runs of 20 moves ahead on an open grid: the spread of the odometry's error against the
  // truth is what poseCovariance says.
  lm_nav::core::World world(100, 100, lm_nav::core::Topology::Torus);
  lm_nav::core::SimParams params;
  params.slip = 0.1;
  lm_nav::Frames frames;
  double sum = 0.0, sum2 = 0.0, predicted = 0.0;
  const int runs = 3000;
  for (int run = 0; run < runs; ++run)
  {
    lm_nav::core::Simulator sim(world, params, lm_nav::core::Rng(1000 + static_cast<uint64_t>(run)));
    const int id = sim.addRobot(lm_nav::core::poseAt({10, 10}, 0.0));
    lm_nav::Odometer odometer(params.kinematics, 1.0, params.slip);
    const double x0 = frames.toTf(sim.pose(id)).getOrigin().x();
    for (int i = 0; i < 20; ++i)
    {
      sim.apply(id, Action::GoFwd);
      sim.advance();
      odometer.count(Action::GoFwd, sim.observe(id).bump);
    }
    const double err = odometer.pose().getOrigin().x() - (frames.toTf(sim.pose(id)).getOrigin().x() - x0);
    sum += err;
    sum2 += err * err;
    predicted = odometer.poseCovariance()[0];
  }
  const double mean = sum / runs, variance = sum2 / runs - mean * mean;
  EXPECT_NEAR(predicted, 20 * 0.1 * 0.9, 1e-9);
  EXPECT_NEAR(variance / predicted, 1.0, 0.1) << "measured " << variance << ", predicted " << predicted;
}

/// A robot's path as the simulator builds it: each pose of the simulator's robot after an action.
struct Drive
{
  explicit Drive(lm_nav::core::Topology topology, lm_nav::core::Pose start)
    : world(20, 20, topology), sim(world, lm_nav::core::SimParams(), lm_nav::core::Rng(3))
  {
    id = sim.addRobot(start);
    add();
  }
  bool add()
  {
    geometry_msgs::PoseStamped p;
    p.pose = lm_nav::poseMsg(frames.toTf(sim.pose(id)));
    visited.push_back(p.pose);
    return lm_nav::extendPath(path, p);
  }
  bool act(Action a)
  {
    sim.apply(id, a);
    sim.advance();
    return add();
  }
  lm_nav::core::World world;
  lm_nav::core::Simulator sim;
  lm_nav::Frames frames;
  int id = 0;
  nav_msgs::Path path;
  std::vector<geometry_msgs::Pose> visited;
};

TEST(Frames, AStraightRunIsOneSegmentAndTheLastPoseIsTheRobots)
{
  Drive d(lm_nav::core::Topology::Bounded, lm_nav::core::poseAt({2, 2}, 0.0));
  EXPECT_TRUE(d.act(Action::GoFwd)) << "the second pose starts the first segment";
  for (int i = 0; i < 8; ++i)
    EXPECT_FALSE(d.act(Action::GoFwd)) << i;
  ASSERT_EQ(d.path.poses.size(), 2u);
  EXPECT_DOUBLE_EQ(d.path.poses.back().pose.position.x, d.visited.back().position.x);
  EXPECT_DOUBLE_EQ(d.path.poses.back().pose.position.x - d.path.poses.front().pose.position.x, 9.0);
  // A turn in place turns the last pose; the next move starts a segment from it.
  EXPECT_FALSE(d.act(Action::GoLeft));
  EXPECT_DOUBLE_EQ(d.path.poses.back().pose.orientation.z, d.visited.back().orientation.z);
  EXPECT_TRUE(d.act(Action::GoFwd));
  EXPECT_FALSE(d.act(Action::GoFwd));
  EXPECT_EQ(d.path.poses.size(), 3u);
  // Back the way it came: a corner.
  EXPECT_TRUE(d.act(Action::GoBack));
}

TEST(Frames, StandingStillAddsNothingAndASeamJumpStartsASegment)
{
  Drive d(lm_nav::core::Topology::Torus, lm_nav::core::poseAt({17, 5}, 0.0));
  EXPECT_TRUE(d.act(Action::GoFwd));
  EXPECT_FALSE(d.act(Action::GoFwd));  // x = 19, the last column
  const size_t before = d.path.poses.size();
  EXPECT_TRUE(d.act(Action::GoFwd)) << "across the seam to x = 0: a jump back, not a straight line";
  EXPECT_EQ(d.path.poses.size(), before + 1);
  EXPECT_LT(d.path.poses.back().pose.position.x, d.path.poses[before - 1].pose.position.x);

  Drive wall(lm_nav::core::Topology::Bounded, lm_nav::core::poseAt({19, 5}, 0.0));
  for (int i = 0; i < 5; ++i)
    EXPECT_FALSE(wall.act(Action::GoFwd)) << "blocked by the world's edge: the same pose";
  EXPECT_EQ(wall.path.poses.size(), 1u);
}

/// The distance from `p` to the segment a-b, metres.
double toSegment(const geometry_msgs::Point& p, const geometry_msgs::Point& a, const geometry_msgs::Point& b)
{
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  const double t = len2 > 0.0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x - a.x - t * dx, p.y - a.y - t * dy);
}

TEST(Frames, ThePathOfCornersPassesThroughEveryPoseOfARandomWalk)
{
  // Runs ahead between random actions, as the scout's walk, bumps into the edges included.
  Drive d(lm_nav::core::Topology::Bounded, lm_nav::core::poseAt({10, 10}, 0.0));
  lm_nav::core::Rng choice(5);
  for (int i = 0; i < 300; ++i)
  {
    d.act(static_cast<Action>(choice.uniformInt(0, 4)));
    for (int run = choice.uniformInt(0, 8); run > 0; --run)
      d.act(Action::GoFwd);
  }
  const auto& corners = d.path.poses;
  ASSERT_GE(corners.size(), 2u);
  EXPECT_LT(corners.size(), d.visited.size() / 2) << "fewer poses than steps";
  // Walked in order, the path passes through every pose: pose k lies on a segment reachable from
  // one that held pose k - 1, past at most one segment with a length (a step adds one corner).
  const size_t segments = corners.size() - 1;
  auto on = [&](size_t k, size_t s)
  { return toSegment(d.visited[k].position, corners[s].pose.position, corners[s + 1].pose.position) < 1e-9; };
  auto length = [&](size_t s)
  {
    const auto &a = corners[s].pose.position, &b = corners[s + 1].pose.position;
    return std::hypot(b.x - a.x, b.y - a.y);
  };
  std::vector<bool> reach(segments, false);
  reach[0] = on(0, 0);
  ASSERT_TRUE(reach[0]);
  for (size_t k = 1; k < d.visited.size(); ++k)
  {
    std::vector<bool> next(segments, false);
    int from = -1;  // the lengths passed since the last segment that held pose k - 1
    for (size_t s = 0; s < segments; ++s)
    {
      if (reach[s])
        from = 0;
      else if (from >= 0 && length(s - 1) > 0.0)
        ++from;
      next[s] = from >= 0 && from <= 1 && on(k, s);
    }
    ASSERT_NE(std::count(next.begin(), next.end(), true), 0) << "pose " << k << " is off the path";
    reach = next;
  }
}
}  // namespace
