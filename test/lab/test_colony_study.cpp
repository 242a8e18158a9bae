// The colony's study: the plan of runs and its shards, the rows' CSV both ways, the intervals.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "lm_nav/core/param_text.h"
#include "lm_nav/lab/colony_study.h"
#include "lm_nav_test/error_of.h"

namespace
{
using lm_nav::lab::ColonyRow;
using lm_nav::lab::ColonyRunSpec;
using lm_nav::lab::ColonyStudyParams;
using lm_nav::test::errorOf;

ColonyStudyParams smallStudy()
{
  ColonyStudyParams p;
  lm_nav::lab::applyGeneratorSpec(p.world,
                                  "home=5:5,target_min_distance=20,target_max_distance=30,sources=2,source_amount=15");
  p.arms = lm_nav::lab::parseColonyArms("shared,search,oracle");
  p.foragers = {1, 3};
  p.headline_foragers = 3;
  p.losses = {0.0, 0.5};
  p.variations = {{"band", {"10-20"}}};
  p.colony.ticks = 600;
  p.seeds = 3;
  p.series_step = 200;
  return p;
}

std::tuple<std::string, int, double, std::string, uint64_t> idOf(const ColonyRunSpec& s)
{
  return {s.arm, s.foragers, s.loss, s.vary_key + "=" + s.vary_value, s.seed};
}

TEST(ColonyStudy, ThePlanHasEverySetAndItsShardsCoverItOnce)
{
  ColonyStudyParams p = smallStudy();
  const auto all = lm_nav::lab::planColonyRuns(p);
  // 2 sizes x 3 arms, 1 loss beside the base one (shared only), 1 variation x 3 arms; 3 seeds each.
  EXPECT_EQ(all.size(), (2u * 3u + 1u + 3u) * 3u);
  std::multiset<std::tuple<std::string, int, double, std::string, uint64_t>> seen;
  for (int k = 1; k <= 4; ++k)
  {
    p.shard_index = k;
    p.shard_count = 4;
    for (const ColonyRunSpec& s : lm_nav::lab::planColonyRuns(p))
      seen.insert(idOf(s));
  }
  ASSERT_EQ(seen.size(), all.size());
  for (const ColonyRunSpec& s : all)
    EXPECT_EQ(seen.count(idOf(s)), 1u) << s.arm << " " << s.seed;
}

TEST(ColonyStudy, RowsGoToCsvAndBackAndDoNotDependOnThreads)
{
  ColonyStudyParams p = smallStudy();
  p.jobs = 1;
  const std::vector<ColonyRow> one = lm_nav::lab::runColonyStudy(p);
  p.jobs = 3;
  const std::vector<ColonyRow> three = lm_nav::lab::runColonyStudy(p);
  const std::string csv = lm_nav::lab::colonyRowsCsv(one);
  EXPECT_EQ(csv, lm_nav::lab::colonyRowsCsv(three));
  const std::vector<ColonyRow> back = lm_nav::lab::parseColonyRowsCsv(csv, "runs.csv");
  ASSERT_EQ(back.size(), one.size());
  EXPECT_EQ(lm_nav::lab::colonyRowsCsv(back), csv);
  EXPECT_EQ(back[0].series.size(), 3u);  // 600 ticks by 200
  EXPECT_EQ(lm_nav::lab::colonyReport(p, back), lm_nav::lab::colonyReport(p, one));
  const std::string report = lm_nav::lab::colonyReport(p, one);
  for (const char* part : {"## At 3 foragers", "## Against colony size", "## Against link loss", "## Against band",
                           "### band = 10-20", "## Goals", "Corrupted routes followed, over every run: 0"})
    EXPECT_NE(report.find(part), std::string::npos) << part;
}

TEST(ColonyStudy, ABadRowsFileIsRefusedNamingLineAndColumn)
{
  ColonyStudyParams p = smallStudy();
  p.foragers = {1};
  p.headline_foragers = 1;
  p.losses = {0.0};
  p.variations.clear();
  p.seeds = 1;
  const std::string csv = lm_nav::lab::colonyRowsCsv(lm_nav::lab::runColonyStudy(p));
  const std::string header = csv.substr(0, csv.find('\n') + 1);
  std::string line = csv.substr(header.size());
  EXPECT_NE(
      errorOf([&] { lm_nav::lab::parseColonyRowsCsv("arm\n", "f.csv"); }).find("f.csv: line 1: expected the header"),
      std::string::npos);
  EXPECT_EQ(errorOf([&] { lm_nav::lab::parseColonyRowsCsv(header + "shared,1\n", "f.csv"); }),
            "f.csv: line 2: expected 32 columns, got 2");
  std::string bad = line;
  bad.replace(bad.find(",1,"), 3, ",x,");
  EXPECT_EQ(errorOf([&] { lm_nav::lab::parseColonyRowsCsv(header + bad, "f.csv"); }),
            "f.csv: line 2: column 'foragers': expected an integer in 0..256, got 'x'");
  bad = "walk" + line.substr(line.find(','));
  EXPECT_EQ(errorOf([&] { lm_nav::lab::parseColonyRowsCsv(header + bad, "f.csv"); }),
            "f.csv: line 2: column 'arm': unknown colony arm 'walk' (expected shared,paper,private,search,oracle)");
  // A count past 32 bits is refused, not wrapped; a negative tick count too.
  std::vector<std::string> f = lm_nav::core::splitList(line.substr(0, line.size() - 1));
  auto with = [&](size_t column, const std::string& value)
  {
    std::vector<std::string> g = f;
    g[column] = value;
    std::string out;
    for (size_t i = 0; i < g.size(); ++i)
      out += (i ? "," : "") + g[i];
    return header + out + "\n";
  };
  EXPECT_EQ(errorOf([&] { lm_nav::lab::parseColonyRowsCsv(with(8, "4294967297"), "f.csv"); }),
            "f.csv: line 2: column 'delivered': expected an integer in 0..2147483647, got '4294967297'");
  EXPECT_EQ(errorOf([&] { lm_nav::lab::parseColonyRowsCsv(with(6, "-5"), "f.csv"); }),
            "f.csv: line 2: column 'ticks': expected an integer in 1..1000000, got '-5'");
  EXPECT_EQ(errorOf([&] { lm_nav::lab::parseColonyRowsCsv(with(2, "1.5"), "f.csv"); }),
            "f.csv: line 2: column 'loss': expected a number in [0, 1], got '1.5'");
  // A seed of 2^64 - 1 and a loss of many digits read back as they were written.
  const auto back = lm_nav::lab::parseColonyRowsCsv(with(5, "18446744073709551615"), "f.csv");
  EXPECT_EQ(back[0].spec.seed, 18446744073709551615ull);
  ColonyRunSpec s;
  s.loss = 0.1234567891234;
  ColonyRow r;
  r.spec = s;
  r.spec.arm = "shared";
  r.ticks = 10;
  r.robots = 1;
  EXPECT_EQ(lm_nav::lab::parseColonyRowsCsv(lm_nav::lab::colonyRowsCsv({r}), "g.csv")[0].spec.loss, s.loss);
  EXPECT_EQ(
      lm_nav::lab::colonyRunKey(lm_nav::lab::parseColonyRowsCsv(lm_nav::lab::colonyRowsCsv({r}), "g.csv")[0].spec),
      lm_nav::lab::colonyRunKey(r.spec));
}

TEST(ColonyStudy, IntervalsOfMeansAndRatios)
{
  const auto e = lm_nav::lab::meanOf({1.0, 2.0, 3.0, 4.0});
  EXPECT_DOUBLE_EQ(e.mean, 2.5);
  EXPECT_NEAR(e.ci95, 1.96 * std::sqrt(5.0 / 3.0 / 4.0), 1e-12);
  EXPECT_EQ(lm_nav::lab::meanOf({}).n, 0u);
  const std::vector<double> a = {10, 12, 9, 14, 11}, b = {5, 6, 5, 7, 5};
  const auto r = lm_nav::lab::pairedRatio(a, b);
  EXPECT_DOUBLE_EQ(r.value, 56.0 / 28.0);
  EXPECT_LE(r.lo, r.value);
  EXPECT_GE(r.hi, r.value);
  EXPECT_GT(r.lo, 1.5);
  const auto again = lm_nav::lab::pairedRatio(a, b);
  EXPECT_EQ(again.lo, r.lo);
  EXPECT_EQ(again.hi, r.hi);
  const auto same = lm_nav::lab::pairedRatio(a, a);
  EXPECT_DOUBLE_EQ(same.lo, 1.0);
  EXPECT_DOUBLE_EQ(same.hi, 1.0);
  EXPECT_TRUE(std::isinf(lm_nav::lab::pairedRatio({1.0}, {0.0}).value));
  EXPECT_EQ(lm_nav::lab::pairedRatio({}, {}).n, 0u);
}

TEST(ColonyStudy, RefusesWhatCannotRun)
{
  ColonyStudyParams p = smallStudy();
  p.world.sources = 0;
  EXPECT_EQ(errorOf([&] { p.validate(); }), "parameter 'sources' = 0: must be >= 1 for a colony");
  p = smallStudy();
  p.variations = {{"band", {"10"}}};
  EXPECT_EQ(errorOf([&] { p.validate(); }), "parameter 'band' = '10': expected LO-HI");
  p.variations = {{"spacing", {"x"}}};
  EXPECT_NE(errorOf([&] { p.validate(); }).find("spacing"), std::string::npos);
  p.variations = {{"sources", {"1", "1"}}};
  EXPECT_EQ(errorOf([&] { p.validate(); }), "parameter 'sources' = '1': given twice");
  p.variations = {{"sources", {"1"}}, {"sources", {"2"}}};
  EXPECT_EQ(errorOf([&] { p.validate(); }), "variation key 'sources' is given twice");
  p.variations = {{"sources", {"0"}}};
  EXPECT_EQ(errorOf([&] { p.validate(); }), "parameter 'sources' = 0: leaves no food sources for a colony");
  // The last seed is first_seed + seeds - 1: at 2^64 - 1 and no further (seeds do not wrap).
  p = smallStudy();
  p.seeds = 3;
  p.first_seed = UINT64_MAX - 2;
  EXPECT_NO_THROW(p.validate());
  p.first_seed = UINT64_MAX - 1;
  EXPECT_EQ(errorOf([&] { p.validate(); }),
            "parameter 'seed' = 18446744073709551614: with 3 seeds the last would pass 2^64 - 1 (seeds do not wrap)");
  p = smallStudy();
  p.seeds = 100000;
  p.foragers = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  EXPECT_EQ(errorOf([&] { p.validate(); }), "the study plans 4300000 runs: more than the limit of 1000000");
  p = smallStudy();
  p.foragers = {255};
  EXPECT_EQ(errorOf([&] { p.validate(); }),
            "parameter 'foragers' = 255: must be in 0..254 (scouts + foragers <= the limit)");
  p = smallStudy();
  p.headline_foragers = 2;
  EXPECT_EQ(errorOf([&] { p.validate(); }), "parameter 'headline' = 2: must be one of the sizes (foragers)");
  p = smallStudy();
  p.losses = {1.5};
  EXPECT_EQ(errorOf([&] { p.validate(); }), "parameter 'loss' = 1.5: must be in [0, 1]");
  EXPECT_EQ(errorOf([] { lm_nav::lab::parseColonyArms("shared,shared"); }), "colony arm 'shared' is given twice");
  EXPECT_EQ(errorOf([] { lm_nav::lab::parseColonyArms("walk"); }),
            "unknown colony arm 'walk' (expected shared,paper,private,search,oracle)");
}

}  // namespace
