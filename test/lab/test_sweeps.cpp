// Sweeps: each value goes to its parameter.
#include <gtest/gtest.h>

#include <cstdint>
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

namespace
{
TEST(ExperimentParams, RefusesSeedsThatWouldPassTheLargest)
{
  lm_nav::lab::ExperimentParams p;
  p.trials_per_kind = 4;
  p.first_seed = UINT64_MAX - 3;  // the last trial's seed is 2^64 - 1
  EXPECT_NO_THROW(p.validate());
  p.first_seed = UINT64_MAX - 2;
  EXPECT_EQ(lm_nav::test::errorOf<std::invalid_argument>([&] { p.validate(); }),
            "parameter 'seed' = 18446744073709551613: with 4 trials a kind the last seed would pass 2^64 - 1 (seeds "
            "do not wrap)");
}
}  // namespace
