// Parameter presets: the paper reading, coverage for the sensors, bad preset files.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "lm_nav/lab/baselines.h"
#include "lm_nav/lab/experiment.h"
#include "lm_nav/lab/generator.h"
#include "lm_nav/lab/presets.h"
#include "lm_nav/lab/studies.h"
#include "lm_nav/lab/world_io.h"
#include "lm_nav_test/error_of.h"

namespace
{
const std::string kConfig = LM_NAV_CONFIG_DIR;
const std::string kFixtures = LM_NAV_TEST_FIXTURES;

TEST(Presets, ThePapersPresetIsTheReadingDocReproductionGives)
{
  lm_nav::core::TrialParams p;
  lm_nav::lab::applyParamFile(p, lm_nav::lab::presetPath("paper", kConfig));
  // Where the paper is silent, the readings Table 3 allows (doc/reproduction.md): never a robot
  // stopped by a reached landmark or circling on the spot for ever, the full budget.
  EXPECT_TRUE(p.full_budget);
  EXPECT_TRUE(p.follower.spent) << "MoveTo's end releases its record";
  EXPECT_EQ(p.follower.behaviours.around, lm_nav::core::AroundShape::Spiral);
  EXPECT_GT(p.follower.behaviours.around_growth, 0) << "a widening circle";
  EXPECT_FALSE(p.follower.search_last_side) << "AroundL or AroundR at random";
  // Sight by distance alone, in the sensors (and, through useSensors, the generator).
  EXPECT_FALSE(p.sim.sensors.occlusion);
  lm_nav::lab::GeneratorParams gp;
  lm_nav::lab::useSensors(gp, p.sim.sensors);
  EXPECT_FALSE(gp.occlusion);
  // Table 2 as written, the paper's look-ahead, none of lm_nav's follower rules.
  EXPECT_FALSE(p.follower.side_bypass);
  EXPECT_EQ(p.follower.max_skip, -1);
  EXPECT_FALSE(p.follower.bypass_final_arc);
  EXPECT_TRUE(lm_nav::lab::ablationRules(p).empty()) << "no rule beyond the paper is in use";
  EXPECT_EQ(p.follower.cappedReflex().turn_max, p.scout.reflex.turn_max) << "one Reflex for both robots";
  EXPECT_EQ(p.follower.cappedReflex().back_max, p.scout.reflex.back_max);
  lm_nav::core::TrialParams q;
  lm_nav::lab::applyParamFile(q, lm_nav::lab::presetPath("lm_nav", kConfig));
  EXPECT_EQ(lm_nav::core::trialParamSpec(q), lm_nav::core::trialParamSpec(lm_nav::core::TrialParams()))
      << "the lm_nav preset is the defaults";
  EXPECT_TRUE(q.sim.sensors.occlusion);
  EXPECT_EQ(lm_nav::lab::presetNames(kConfig), (std::vector<std::string>{"lm_nav", "paper"}));
}

TEST(Presets, AnExperimentsWorldsAreCoveredForItsSensors)
{
  // occlusion=no in the trial makes the generator's coverage test by distance alone too: the
  // batch's worlds are the ones generateWorld gives with occlusion off, not on.
  lm_nav::lab::ExperimentParams ep;
  ep.trials_per_kind = 1;
  ep.kinds = {lm_nav::lab::WorldKind{true, lm_nav::lab::LandmarkLayout::Irregular, {}}};
  ep.trial.sim.sensors.occlusion = false;
  const auto t = lm_nav::lab::experimentTrial(ep, 0, nullptr);
  lm_nav::lab::GeneratorParams gp;
  gp.obstacles = true;
  gp.layout = lm_nav::lab::LandmarkLayout::Irregular;
  gp.topology = t.topology;
  gp.occlusion = false;
  lm_nav::core::Rng rng(t.seed);
  EXPECT_EQ(lm_nav::lab::worldToYaml(*t.world), lm_nav::lab::worldToYaml(lm_nav::lab::generateWorld(gp, rng)));
  gp.occlusion = true;
  lm_nav::core::Rng rng2(t.seed);
  EXPECT_NE(lm_nav::lab::worldToYaml(*t.world), lm_nav::lab::worldToYaml(lm_nav::lab::generateWorld(gp, rng2)))
      << "with line of sight the generator adds landmarks for coverage";
}

TEST(Presets, EachBadFileIsRefusedNamingTheFileAndField)
{
  const std::string dir = kFixtures + "/presets/invalid/";
  auto error = [](const std::string& path)
  {
    lm_nav::core::TrialParams p;
    return lm_nav::test::errorOf<std::runtime_error>([&] { lm_nav::lab::applyParamFile(p, path); });
  };
  EXPECT_EQ(error(dir + "unknown_key.yaml"),
            dir + "unknown_key.yaml: field 'no_such_parameter': unknown trial parameter 'no_such_parameter'");
  EXPECT_EQ(error(dir + "bad_value.yaml"),
            dir + "bad_value.yaml: field 'spent': parameter 'spent' = 'perhaps': expected yes or no");
  EXPECT_EQ(error(dir + "repeated_key.yaml"), dir + "repeated_key.yaml: field 'slip': given twice");
  EXPECT_EQ(error(dir + "not_a_scalar.yaml"),
            dir + "not_a_scalar.yaml: field 'reflex_fwd_max': expected a single value");
  EXPECT_EQ(error(dir + "missing.yaml"), dir + "missing.yaml: cannot open the file");
}
}  // namespace
