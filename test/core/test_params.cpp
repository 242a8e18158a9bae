#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "lm_nav/core/param_table.h"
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

namespace
{
enum class Shade
{
  Light,
  Dark,
  Grey
};
const char* toString(Shade s)
{
  return s == Shade::Light ? "light" : s == Shade::Dark ? "dark" : "grey";
}
struct Toy
{
  int count = 1;
  double size = 0.5;
  bool on = false;
  Shade shade = Shade::Light;
  std::string note;
};
lm_nav::core::ParamTable<Toy> toyTable()
{
  lm_nav::core::ParamTable<Toy> t("toy");
  t.addInt(
      "count", [](auto& p) -> auto& { return p.count; });
  t.addDouble(
      "size", [](auto& p) -> auto& { return p.size; });
  t.addYesNo(
      "on", [](auto& p) -> auto& { return p.on; });
  t.addChoice(
      "shade", std::vector<Shade>{Shade::Light, Shade::Dark, Shade::Grey}, [](auto& p) -> auto& { return p.shade; });
  // A text entry with a setter of its own and no read-back.
  t.add("note", {lm_nav::core::ParamType::Text,
                 {},
                 [](Toy& p, const lm_nav::core::ParamValue& v) { p.note = lm_nav::core::paramText("note", v); },
                 {}});
  return t;
}

TEST(ParamTable, EveryKindOfEntrySetsFromTextAndReadsBack)
{
  const auto t = toyTable();
  Toy toy;
  t.applySpec(toy, "count=-7,size=2.25,on=yes,shade=grey,note=a:b");
  EXPECT_EQ(toy.count, -7);
  EXPECT_EQ(toy.size, 2.25);
  EXPECT_TRUE(toy.on);
  EXPECT_EQ(toy.shade, Shade::Grey);
  EXPECT_EQ(toy.note, "a:b");
  const std::vector<std::pair<std::string, std::string>> back{
      {"count", "-7"}, {"on", "yes"}, {"shade", "grey"}, {"size", "2.25"}};
  EXPECT_EQ(t.values(toy), back) << "sorted by key; an entry without a read-back is left out";
  EXPECT_EQ(t.keys(), (std::vector<std::string>{"count", "note", "on", "shade", "size"}));
}

TEST(ParamTable, EachBadValueIsRefusedNamingTheKey)
{
  const auto t = toyTable();
  Toy toy;
  const auto error = [&](const std::string& spec)
  { return lm_nav::test::errorOf<std::invalid_argument>([&] { t.applySpec(toy, spec); }); };
  EXPECT_EQ(error("colour=red"), "unknown toy parameter 'colour'");
  EXPECT_EQ(error("count=2147483648"), "parameter 'count' = '2147483648': expected a 32-bit integer");
  EXPECT_EQ(error("count=1.5"), "parameter 'count' = '1.5': expected an integer");
  EXPECT_EQ(error("size=+1"), "parameter 'size' = '+1': expected a number");
  EXPECT_EQ(error("on=maybe"), "parameter 'on' = 'maybe': expected yes or no");
  EXPECT_EQ(error("shade=blue"), "parameter 'shade' = 'blue': expected light, dark or grey");
  EXPECT_EQ(error("count=1,count=2"), "parameter 'count' given twice");
  // Typed values, as a parameter server gives them.
  const auto typed = [&](const std::string& key, const lm_nav::core::ParamValue& v)
  { return lm_nav::test::errorOf<std::invalid_argument>([&] { t.setValue(toy, key, v); }); };
  EXPECT_EQ(typed("count", int64_t{3000000000}), "parameter 'count' = 3000000000: out of range");
  EXPECT_EQ(typed("count", 2.0), "parameter 'count': expected an integer, got a number");
  EXPECT_EQ(typed("on", int64_t{1}), "parameter 'on': expected a boolean, got an integer");
  EXPECT_EQ(typed("shade", true), "parameter 'shade': expected a string, got a boolean");
  EXPECT_EQ(typed("note", 1.0), "parameter 'note': expected a string, got a number");
  t.setValue(toy, "size", int64_t{3});
  EXPECT_EQ(toy.size, 3.0) << "an integer is a number";
}

TEST(ParamTable, AKeyTwiceInOneTableIsAnErrorOfTheProgram)
{
  lm_nav::core::ParamTable<Toy> t("toy");
  t.addInt(
      "count", [](auto& p) -> auto& { return p.count; });
  EXPECT_THROW(t.addDouble(
                   "count", [](auto& p) -> auto& { return p.size; }),
               std::logic_error);
}

TEST(ParamTable, OneShapeForEveryMessageAboutAParameter)
{
  using lm_nav::core::paramError;
  EXPECT_EQ(lm_nav::core::paramName("~seed"), "parameter '~seed'");
  EXPECT_EQ(paramError("max_ticks", 0, "must be >= 1"), "parameter 'max_ticks' = 0: must be >= 1");
  EXPECT_EQ(paramError("n", 1234567890, "x"), "parameter 'n' = 1234567890: x") << "an integer in full";
  EXPECT_EQ(paramError("slip", 1.5, "must be in [0, 1]"), "parameter 'slip' = 1.5: must be in [0, 1]");
  EXPECT_EQ(paramError("reach", -0.25, "must be > 0"), "parameter 'reach' = -0.25: must be > 0");
  EXPECT_EQ(paramError("~homing", "expected a boolean"), "parameter '~homing': expected a boolean");
  EXPECT_EQ(lm_nav::core::paramTextError("cut", "sideways", "expected furthest or nearest"),
            "parameter 'cut' = 'sideways': expected furthest or nearest");
}
}  // namespace

namespace
{
TEST(ParamText, ListsSplitKeepingEmptyItemsForTheCallerToRefuse)
{
  using lm_nav::core::splitList;
  using V = std::vector<std::string>;
  EXPECT_EQ(splitList(""), V{""});
  EXPECT_EQ(splitList("a"), V{"a"});
  EXPECT_EQ(splitList("a,,b"), (V{"a", "", "b"}));
  EXPECT_EQ(splitList(",a,"), (V{"", "a", ""}));
  EXPECT_EQ(splitList("x=1,2;y=3", ';'), (V{"x=1,2", "y=3"}));
}
}  // namespace
