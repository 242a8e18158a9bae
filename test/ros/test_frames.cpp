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
}  // namespace
