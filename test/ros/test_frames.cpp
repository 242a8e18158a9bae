// The odometer against the simulator's truth: without motion noise, map -> odom stays where the
// robot spawned (the odometry is the true motion, bumps included); with slip it drifts.
#include <gtest/gtest.h>
#include <tf2/utils.h>

#include <cmath>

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
}  // namespace
