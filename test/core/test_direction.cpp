#include <gtest/gtest.h>

#include <stdexcept>

#include "lm_nav/core/direction.h"

using lm_nav::core::Direction;
using lm_nav::core::directionFromBearing;

namespace
{
struct BandCase
{
  double bearing;
  Direction expected;
};

class BandEdge : public ::testing::TestWithParam<BandCase>
{
};

TEST_P(BandEdge, MapsToTable1Band)
{
  const BandCase c = GetParam();
  EXPECT_EQ(directionFromBearing(c.bearing), c.expected) << "bearing " << c.bearing;
}

// Every Table 1 edge, and the fractional values either side of the rounding point.
INSTANTIATE_TEST_SUITE_P(
    Table1, BandEdge,
    ::testing::Values(BandCase{0.0, Direction::R}, BandCase{0.49, Direction::R}, BandCase{22.0, Direction::R},
                      BandCase{22.49, Direction::R}, BandCase{22.5, Direction::FR}, BandCase{23.0, Direction::FR},
                      BandCase{45.0, Direction::FR}, BandCase{67.0, Direction::FR}, BandCase{67.49, Direction::FR},
                      BandCase{67.5, Direction::F}, BandCase{68.0, Direction::F}, BandCase{90.0, Direction::F},
                      BandCase{122.0, Direction::F}, BandCase{122.49, Direction::F}, BandCase{122.5, Direction::FL},
                      BandCase{123.0, Direction::FL}, BandCase{167.0, Direction::FL}, BandCase{167.49, Direction::FL},
                      BandCase{167.5, Direction::L}, BandCase{168.0, Direction::L}, BandCase{179.9, Direction::L},
                      BandCase{180.0, Direction::L}));

TEST(Direction, OutsideFieldOfViewIsRefused)
{
  EXPECT_FALSE(lm_nav::core::inFieldOfView(-0.001));
  EXPECT_FALSE(lm_nav::core::inFieldOfView(180.001));
  EXPECT_TRUE(lm_nav::core::inFieldOfView(0.0));
  EXPECT_TRUE(lm_nav::core::inFieldOfView(180.0));
  EXPECT_THROW(directionFromBearing(-0.001), std::out_of_range);
  EXPECT_THROW(directionFromBearing(180.001), std::out_of_range);
  EXPECT_THROW(directionFromBearing(-90.0), std::out_of_range);
}

TEST(Direction, NamesRoundTrip)
{
  for (Direction d : {Direction::R, Direction::FR, Direction::F, Direction::FL, Direction::L})
    EXPECT_EQ(lm_nav::core::parseDirection(lm_nav::core::toString(d)), d);
  EXPECT_FALSE(lm_nav::core::parseDirection("f").has_value());
  EXPECT_FALSE(lm_nav::core::parseDirection("").has_value());
  EXPECT_FALSE(lm_nav::core::parseDirection("B").has_value());
}

TEST(Direction, BearingIsInTheRobotFrame)
{
  // Heading north (90): east is right (0), north ahead (90), west left (180), south behind.
  EXPECT_NEAR(lm_nav::core::bearingTo(1, 0, 90), 0.0, 1e-9);
  EXPECT_NEAR(lm_nav::core::bearingTo(0, 1, 90), 90.0, 1e-9);
  EXPECT_NEAR(lm_nav::core::bearingTo(-1, 0, 90), 180.0, 1e-9);
  EXPECT_NEAR(lm_nav::core::bearingTo(0, -1, 90), -90.0, 1e-9);
  // Heading east (0): north is on the left.
  EXPECT_NEAR(lm_nav::core::bearingTo(0, 1, 0), 180.0, 1e-9);
  EXPECT_NEAR(lm_nav::core::bearingTo(1, 1, 0), 135.0, 1e-9);
  // Just past straight left is behind.
  EXPECT_FALSE(lm_nav::core::inFieldOfView(lm_nav::core::bearingTo(-1, -0.001, 90)));
}

TEST(Direction, NormalizeDeg)
{
  EXPECT_DOUBLE_EQ(lm_nav::core::normalizeDeg(180.0), 180.0);
  EXPECT_DOUBLE_EQ(lm_nav::core::normalizeDeg(-180.0), 180.0);
  EXPECT_DOUBLE_EQ(lm_nav::core::normalizeDeg(270.0), -90.0);
  EXPECT_DOUBLE_EQ(lm_nav::core::normalizeDeg(720.0 + 45.0), 45.0);
}
}  // namespace
