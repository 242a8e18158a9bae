// Ablation: each follower rule in use removed alone, on the same seeds.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <string>
#include <vector>

#include "lm_nav/lab/baselines.h"
#include "lm_nav/lab/experiment.h"
#include "lm_nav/lab/studies.h"

namespace
{
using lm_nav::lab::FollowerKind;

TEST(Ablation, EachRuleInUseIsRemovedAloneOnTheSameSeeds)
{
  lm_nav::lab::ExperimentParams p;
  p.kinds.resize(1);
  p.trials_per_kind = 3;
  p.first_seed = 7;
  p.followers = {FollowerKind::Route, FollowerKind::None};
  p.trial.follower.target_lookback = 0;  // this rule is not in use: nothing to remove
  std::vector<std::string> named;
  const auto ablation = lm_nav::lab::runAblation(p,
                                                 [&named](const std::string& what)
                                                 {
                                                   named.push_back(what);
                                                   return std::function<void(size_t, size_t)>();
                                                 });
  std::vector<std::string> keys;
  for (const auto& d : ablation)
  {
    keys.push_back(d.key);
    ASSERT_EQ(d.rows.size(), 3u) << d.key;
    EXPECT_EQ(d.rows[0].result.seed, 7u) << "the same seeds";
    EXPECT_EQ(d.rows[0].result.followers.size(), 1u) << "the route follower only";
    for (const auto& rule : lm_nav::lab::followerRules())
    {
      if (rule.key == d.key)
      {
        EXPECT_EQ(d.paper, rule.off);
      }
    }
    EXPECT_NE(d.ours, d.paper) << d.key << " was in use";
  }
  EXPECT_EQ(ablation.front().ours, "30") << "home_walk_cap as the batch had it";
  EXPECT_EQ(ablation.back().ours, "2") << "reflex_turn_cap as the batch had it";
  // search_last_side is off by default, target_lookback switched off above.
  EXPECT_EQ(keys, (std::vector<std::string>{"home_walk_cap", "search_keeps_phase", "wall_follow", "backtrack_after",
                                            "retry_other_side", "side_bypass", "reflex_back_cap", "reflex_turn_cap"}));
  EXPECT_EQ(named.size(), keys.size());
  const auto rows = lm_nav::lab::runExperiment(p);
  const std::string table = lm_nav::lab::ablationTable(rows, ablation, true);
  EXPECT_NE(table.find("| (all rules) |"), std::string::npos);
  EXPECT_NE(table.find("| backtrack to an earlier record | `backtrack_after=0` |"), std::string::npos) << table;
  EXPECT_NE(table.find("| retry search on the other side | `retry_other_side=no` |"), std::string::npos) << table;
  EXPECT_NE(table.find("| bypass FL/FR on their side | `side_bypass=no` |"), std::string::npos) << table;
  EXPECT_NE(table.find("| follower Reflex turn cap | `reflex_turn_cap=0` |"), std::string::npos) << table;
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 3 + 8);
  EXPECT_TRUE(lm_nav::lab::runAblation(p, {}).size() == 8u) << "no progress callback is fine";
  // The bounded cut is off by default (no limit): set, it is removed in turn like any other rule.
  p.trial.follower.max_skip = 5;
  const auto bounded = lm_nav::lab::ablationRules(p.trial);
  ASSERT_EQ(bounded.size(), 9u);
  EXPECT_EQ(bounded.back().key, "max_skip");
  EXPECT_EQ(bounded.back().ours, "5");
  EXPECT_EQ(bounded.back().paper, "-1");
}
}  // namespace
