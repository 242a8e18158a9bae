// The report's text: a group's success and the rows of a report.
#include <gtest/gtest.h>

#include <vector>

#include "lm_nav/lab/experiment.h"

namespace
{
TEST(ReportText, SuccessOfAGroupAndTheRowsOfAReport)
{
  lm_nav::lab::GroupStats s;
  EXPECT_EQ(lm_nav::lab::successText(s), "-") << "a group without a route has no success to print";
  s.trials = 10;
  s.failure_pct.mean = 10.0;
  s.failure_pct.ci95 = 2.54;
  EXPECT_EQ(lm_nav::lab::successText(s), "90.0 +- 2.5");
  EXPECT_EQ(lm_nav::lab::successText(s, "±"), "90.0 ± 2.5");
  const std::vector<lm_nav::lab::WorldKind> kinds(2);
  const auto rows = lm_nav::lab::kindsThenAll(kinds);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0], &kinds[0]);
  EXPECT_EQ(rows[1], &kinds[1]);
  EXPECT_EQ(rows[2], nullptr) << "all kinds together, last";
  EXPECT_EQ(lm_nav::lab::kindsThenAll({}), std::vector<const lm_nav::lab::WorldKind*>{nullptr});
}
}  // namespace
