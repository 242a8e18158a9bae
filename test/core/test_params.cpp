#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>

#include "lm_nav/core/trial_params.h"
#include "lm_nav_test/error_of.h"

namespace
{
/// config/params.yaml is flat "key: value  # comment": read it without a YAML library.
std::map<std::string, std::string> readFlatYaml(const std::string& path)
{
  std::map<std::string, std::string> out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line))
  {
    line = line.substr(0, line.find('#'));
    const size_t colon = line.find(':');
    if (colon == std::string::npos)
      continue;
    auto trim = [](std::string s)
    {
      s.erase(0, s.find_first_not_of(" \t"));
      s.erase(s.find_last_not_of(" \t") + 1);
      return s;
    };
    out[trim(line.substr(0, colon))] = trim(line.substr(colon + 1));
  }
  return out;
}

TEST(Params, ShippedFileHoldsEveryParameterAtItsDefault)
{
  const auto file = readFlatYaml(std::string(LM_NAV_CONFIG_DIR) + "/params.yaml");
  const lm_nav::core::TrialParams defaults;
  std::set<std::string> seen;
  for (const auto& [key, value] : lm_nav::core::trialParamValues(defaults))
  {
    ASSERT_TRUE(file.count(key)) << key << " is missing from config/params.yaml";
    EXPECT_EQ(file.at(key), value) << key;
    seen.insert(key);
  }
  for (const auto& kv : file)
    EXPECT_TRUE(seen.count(kv.first)) << "config/params.yaml has an unknown key " << kv.first;
}

TEST(Params, SpecRoundTrip)
{
  lm_nav::core::TrialParams p;
  lm_nav::core::applyTrialSpec(p, "cut=nearest,bearing_noise=2.5,reflex_fwd_max=6,homing=no,around_growth=0");
  const std::string spec = lm_nav::core::trialParamSpec(p);
  EXPECT_NE(spec.find("cut=nearest"), std::string::npos);
  EXPECT_NE(spec.find("bearing_noise=2.5"), std::string::npos);
  lm_nav::core::TrialParams back;
  lm_nav::core::applyTrialSpec(back, spec);
  EXPECT_EQ(lm_nav::core::trialParamSpec(back), spec);
  EXPECT_EQ(back.follower.reflex.fwd_max, 6);
  EXPECT_FALSE(back.homing);
  EXPECT_EQ(lm_nav::core::trialParamValues(back).size(), lm_nav::core::trialParamKeys().size());
}

TEST(Params, TheSearchShapeIsAChoiceAndTheTurnStepIsTheFollowersOdometryToo)
{
  lm_nav::core::TrialParams p;
  EXPECT_EQ(p.follower.behaviours.around, lm_nav::core::AroundShape::Spiral);
  for (const std::string shape : {"closed", "expected", "spiral"})
  {
    lm_nav::core::applyTrialSpec(p, "around=" + shape);
    EXPECT_EQ(lm_nav::core::toString(p.follower.behaviours.around), shape);
  }
  EXPECT_EQ(lm_nav::test::errorOf<std::invalid_argument>([&] { lm_nav::core::applyTrialSpec(p, "around=square"); }),
            "parameter 'around' = 'square': expected spiral, closed or expected");
  lm_nav::core::applyTrialSpec(p, "turn_step=30");
  EXPECT_DOUBLE_EQ(p.sim.kinematics.turn_step_deg, 30.0);
  EXPECT_DOUBLE_EQ(p.follower.behaviours.turn_step_deg, 30.0) << "the follower turns as the robot does";
}
TEST(Params, TypedValuesAreCheckedAgainstEachParametersType)
{
  using lm_nav::core::ParamValue;
  lm_nav::core::TrialParams p;
  lm_nav::core::setTrialParam(p, "max_ticks", ParamValue{int64_t{50}});
  EXPECT_EQ(p.max_ticks, 50);
  lm_nav::core::setTrialParam(p, "view_range", ParamValue{int64_t{15}});
  EXPECT_DOUBLE_EQ(p.sim.sensors.view_range, 15.0) << "a number takes an integer";
  lm_nav::core::setTrialParam(p, "homing", ParamValue{false});
  EXPECT_FALSE(p.homing);
  lm_nav::core::setTrialParam(p, "cut", ParamValue{std::string("nearest")});
  EXPECT_EQ(p.follower.cut, lm_nav::core::CutChoice::Nearest);
  auto error = [&p](const std::string& key, const ParamValue& v)
  { return lm_nav::test::errorOf<std::invalid_argument>([&] { lm_nav::core::setTrialParam(p, key, v); }); };
  EXPECT_EQ(error("max_ticks", ParamValue{2.5}), "parameter 'max_ticks': expected an integer, got a number");
  EXPECT_EQ(error("homing", ParamValue{std::string("yes")}), "parameter 'homing': expected a boolean, got a string");
  EXPECT_EQ(error("view_range", ParamValue{true}), "parameter 'view_range': expected a number, got a boolean");
  EXPECT_EQ(error("cut", ParamValue{int64_t{1}}), "parameter 'cut': expected a string, got an integer");
  EXPECT_EQ(error("cut", ParamValue{std::string("left")}), "parameter 'cut' = 'left': expected furthest or nearest");
  EXPECT_EQ(error("max_ticks", ParamValue{int64_t{1} << 40}), "parameter 'max_ticks' = 1099511627776: out of range");
  EXPECT_EQ(error("no_such_key", ParamValue{true}), "unknown trial parameter 'no_such_key'");
  EXPECT_EQ(lm_nav::core::trialParamType("around_growth"), lm_nav::core::ParamType::Int);
  EXPECT_EQ(lm_nav::core::trialParamType("occlusion"), lm_nav::core::ParamType::YesNo);
}
}  // namespace
