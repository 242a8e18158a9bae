// Slip: a move that slips does not happen, and the robot is not told.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "lm_nav/core/simulator.h"
#include "lm_nav_test/error_of.h"

namespace
{
TEST(Slip, AMoveThatSlipsDoesNotHappenAndTheRobotIsNotTold)
{
  lm_nav::core::World w(20, 20, lm_nav::core::Topology::Bounded);
  w.setHome(lm_nav::core::Home{{10, 10}, 90.0, "nest"});
  lm_nav::core::SimParams sp;
  sp.slip = 1.0;
  lm_nav::core::Simulator sim(w, sp, lm_nav::core::Rng(1));
  const int id = sim.addRobot(lm_nav::core::poseAt({10, 10}, 90.0));
  sim.apply(id, lm_nav::core::Action::GoFwd);
  EXPECT_EQ(sim.pose(id).y, 10.5);
  EXPECT_FALSE(sim.observe(id).bump);
  std::set<double> headings;
  for (int i = 0; i < 40; ++i)
  {
    const double before = sim.pose(id).heading_deg;
    sim.apply(id, lm_nav::core::Action::GoLeft);
    double turned = sim.pose(id).heading_deg - before;
    turned = std::fmod(turned + 360.0, 360.0);
    headings.insert(turned);
  }
  EXPECT_EQ(headings, (std::set<double>{0.0, 90.0})) << "a slipped turn is 0 or 2 steps of 45 degrees";
  sp.slip = 1.5;
  EXPECT_EQ(lm_nav::test::errorOf<std::invalid_argument>([&] { sp.validate(); }),
            "parameter 'slip' = 1.5: must be in [0, 1]");
}
}  // namespace
