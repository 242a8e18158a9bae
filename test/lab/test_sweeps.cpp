// Sweeps: each value goes to its parameter.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "lm_nav/lab/experiment.h"
#include "lm_nav/lab/studies.h"
#include "lm_nav_test/error_of.h"

namespace
{
TEST(Sweeps, ValuesGoToTheirParameters)
{
  lm_nav::lab::ExperimentParams p;
  auto q = lm_nav::lab::withSweepValue(p, "slip", "0.2");
  EXPECT_DOUBLE_EQ(q.trial.sim.slip, 0.2);
  q = lm_nav::lab::withSweepValue(p, "obstacle_density", "0.025");
  EXPECT_DOUBLE_EQ(q.world.obstacle_density, 0.025);
  q = lm_nav::lab::withSweepValue(p, "target_distance", "80-95");
  EXPECT_DOUBLE_EQ(q.world.target_min_distance, 80);
  EXPECT_DOUBLE_EQ(q.world.target_max_distance, 95);
  EXPECT_EQ(q.topology, lm_nav::lab::TopologyMix::Bounded);
  q = lm_nav::lab::withSweepValue(p, "view_range", "10");
  EXPECT_EQ(q.world.spacing, 10) << "a denser lattice for a shorter view";
  const auto [key, values] = lm_nav::lab::parseSweep("view_range=10,15,20");
  EXPECT_EQ(key, "view_range");
  EXPECT_EQ(values, (std::vector<std::string>{"10", "15", "20"}));
  auto error = [&p](const std::string& k, const std::string& v)
  { return lm_nav::test::errorOf<std::invalid_argument>([&] { lm_nav::lab::withSweepValue(p, k, v); }); };
  EXPECT_EQ(error("target_distance", "80"), "sweep 'target_distance' value '80': expected LO-HI, e.g. 20-40");
  EXPECT_EQ(lm_nav::test::errorOf<std::invalid_argument>([] { lm_nav::lab::parseSweep("slip"); }),
            "sweep 'slip': expected KEY=V1,V2,...");
  EXPECT_EQ(lm_nav::test::errorOf<std::invalid_argument>([] { lm_nav::lab::parseSweep("slip=0,,1"); }),
            "sweep 'slip=0,,1': an empty value");
}
}  // namespace
