// lm_experiment --shard K/N and lm_experiment merge: the parts cover every trial once, merged
// shards give exactly the files and report one run gives, and bad shards are refused by name.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "lm_nav/lab/experiment.h"
#include "lm_nav_test/run_tool.h"

namespace
{
using Result = lm_nav::test::ToolResult;
using lm_nav::test::freshDir;
const std::string kShards = std::string(LM_NAV_TEST_FIXTURES) + "/shards";

Result experiment(const std::string& args)
{
  return lm_nav::test::runTool(std::string(LM_NAV_BIN_DIR) + "/lm_experiment", args);
}

std::set<std::string> listing(const std::string& dir)
{
  std::set<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    names.insert(e.path().filename().string());
  return names;
}

std::string replaceAll(std::string text, const std::string& from, const std::string& to)
{
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

/// The same files in dir/one and dir/merged, byte for byte, and the same report printed.
void expectSameFiles(const std::string& dir, const Result& one, const Result& merged)
{
  EXPECT_EQ(replaceAll(merged.out, dir + "merged", dir + "one"), one.out);
  const std::set<std::string> files = listing(dir + "one");
  EXPECT_EQ(listing(dir + "merged"), files);
  EXPECT_TRUE(files.count("trials.csv") && files.count("report.md") && files.count("trial.png")) << files.size();
  for (const std::string& f : files)
    EXPECT_EQ(lm_nav::test::slurp(dir + "merged/" + f), lm_nav::test::slurp(dir + "one/" + f)) << f;
}

/// Runs `args` once into one folder and as `parts` shards merged (given in reverse) into another,
/// and expects the same files, byte for byte, and the same report on standard output.
void expectMergedIsOneRun(const std::string& name, const std::string& args, int parts)
{
  const std::string dir = freshDir(name);
  const Result one = experiment(args + " --out '" + dir + "one'");
  ASSERT_EQ(one.status, 0) << one.err;
  std::string shard_dirs;
  for (int k = parts; k >= 1; --k)
  {
    const std::string shard = dir + "shard" + std::to_string(k);
    const Result r =
        experiment(args + " --shard " + std::to_string(k) + "/" + std::to_string(parts) + " --out '" + shard + "'");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(listing(shard), (std::set<std::string>{"rows.csv", "shard.txt"}));
    shard_dirs += " '" + shard + "'";
  }
  const Result merged = experiment("merge" + shard_dirs + " --out '" + dir + "merged'");
  ASSERT_EQ(merged.status, 0) << merged.err;
  expectSameFiles(dir, one, merged);
}

TEST(Shards, PartsCoverEveryTrialOnceInOrder)
{
  for (size_t trials : {1, 2, 3, 7, 10, 100, 100000})
  {
    for (int count : {1, 2, 3, 4, 7, 12, 100000})
    {
      size_t next = 0;
      for (int k = 1; k <= count; ++k)
      {
        const auto [first, last] = lm_nav::lab::shardTrials(trials, k, count);
        ASSERT_EQ(first, next) << trials << " " << k << "/" << count;
        ASSERT_LE(first, last);
        ASSERT_LE(last - first, trials / static_cast<size_t>(count) + 1);
        next = last;
      }
      EXPECT_EQ(next, trials) << trials << " " << count;
    }
  }
  EXPECT_THROW(lm_nav::lab::shardTrials(5, 0, 3), std::invalid_argument);
  EXPECT_THROW(lm_nav::lab::shardTrials(5, 4, 3), std::invalid_argument);
  EXPECT_THROW(lm_nav::lab::shardTrials(5, 1, 0), std::invalid_argument);
}

TEST(Shards, ThreeMergedAreOneRunByteForByte)
{
  expectMergedIsOneRun("shards_three", "--trials 4 --followers route,none --quiet", 3);
}

TEST(Shards, DeviationsAndSweepsMergeToo)
{
  // More parts than sweep trials: some shards run none of a sweep value's trials.
  expectMergedIsOneRun("shards_studies",
                       "--trials 3 --followers route,none --deviations --sweep 'view_range=10,20;slip=0,0.1' "
                       "--sweep-trials 2 --kinds 'obstacles=yes,landmarks=regular;obstacles=no,landmarks=irregular' "
                       "--quiet",
                       4);
}

TEST(Shards, AWorldFileMerges)
{
  expectMergedIsOneRun("shards_world",
                       "--trials 3 --world '" + std::string(LM_NAV_CONFIG_DIR) + "/worlds/default.yaml' --quiet", 2);
}

const char* kScriptBatch = "--trials 3 --followers route,none --sweep 'slip=0,0.1' --sweep-trials 2 --quiet";

/// Runs scripts/NAME with the tools under test, and this process's own fake Slurm state.
Result script(const std::string& name, const std::string& dir, const std::string& args)
{
  std::filesystem::create_directories(dir + "slurm_state");
  return lm_nav::test::runTool("/usr/bin/env", "PATH='" + std::string(LM_NAV_SCRIPTS_DIR) +
                                                   "/../test/tools/fake_slurm':/usr/bin:/bin LM_EXPERIMENT='" +
                                                   LM_NAV_BIN_DIR + "/lm_experiment' FAKE_SLURM_STATE='" + dir +
                                                   "slurm_state' bash '" + LM_NAV_SCRIPTS_DIR + "/" + name + "' " +
                                                   args);
}

TEST(ShardScripts, GnuParallelOnLocalCoresGivesOneRun)
{
  const std::string dir = freshDir("shards_parallel");
  const Result one = experiment(std::string(kScriptBatch) + " --out '" + dir + "one'");
  ASSERT_EQ(one.status, 0) << one.err;
  const Result merged = script("shards_parallel.sh", dir, "--shards 3 --out '" + dir + "merged' -- " + kScriptBatch);
  ASSERT_EQ(merged.status, 0) << merged.err;
  expectSameFiles(dir, one, merged);
  EXPECT_FALSE(std::filesystem::exists(dir + "merged.parts"));
  EXPECT_NE(merged.err.find("shard 3/3"), std::string::npos) << merged.err;
}

TEST(ShardScripts, SlurmArrayAndMergeJobsGiveOneRun)
{
  // sbatch is test/tools/fake_slurm/sbatch: the jobs run at once, in order.
  const std::string dir = freshDir("shards_slurm");
  const Result one = experiment(std::string(kScriptBatch) + " --out '" + dir + "one'");
  ASSERT_EQ(one.status, 0) << one.err;
  const Result submitted = script("shards_slurm.sh", dir, "--shards 2 --out '" + dir + "merged' " + kScriptBatch);
  ASSERT_EQ(submitted.status, 0) << submitted.err;
  EXPECT_EQ(submitted.out, "shards: job 1001 (2 array tasks); merge: job 1002, into " + dir + "merged\n");
  Result merged;
  merged.status = 0;
  merged.out = lm_nav::test::slurp(dir + "merged.merge.log");
  expectSameFiles(dir, one, merged);
  EXPECT_EQ(listing(dir + "merged.parts"), (std::set<std::string>{"slurm_1.log", "slurm_2.log"}));
}

TEST(ShardScripts, BadArgumentsAreStatus2)
{
  const std::string dir = freshDir("shards_scripts_bad");
  for (const std::string name : {"shards_parallel.sh", "shards_slurm.sh"})
  {
    Result r = script(name, dir, "--trials 1");
    EXPECT_EQ(r.status, 2) << name;
    EXPECT_NE(r.err.find("--out DIR is needed"), std::string::npos) << r.err;
    r = script(name, dir, "--shards 0 --out '" + dir + "x'");
    EXPECT_EQ(r.status, 2) << name;
    EXPECT_NE(r.err.find("--shards '0': expected a positive integer"), std::string::npos) << r.err;
  }
  const Result r = script("shards_parallel.sh", dir, "--sshlogin 2/: --out '" + dir + "x' --trials 1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("':' cannot be mixed with --return"), std::string::npos) << r.err;
  // A failing shard: parallel stops, nothing is merged.
  const Result failed = script("shards_parallel.sh", dir, "--shards 2 --out '" + dir + "y' --trials 0");
  EXPECT_NE(failed.status, 0);
  EXPECT_FALSE(std::filesystem::exists(dir + "y"));
}

TEST(Shards, AWorldFileChangedBeforeTheMergeIsRefused)
{
  const std::string dir = freshDir("shards_changed_world");
  std::filesystem::copy_file(std::string(LM_NAV_CONFIG_DIR) + "/worlds/default.yaml", dir + "w.yaml");
  for (const char* k : {"1", "2"})
    ASSERT_EQ(
        experiment("--trials 2 --quiet --world '" + dir + "w.yaml' --shard " + k + "/2 --out '" + dir + "s" + k + "'")
            .status,
        0);
  std::ofstream(dir + "w.yaml", std::ios::app) << "# edited\n";
  const Result r = experiment("merge '" + dir + "s1' '" + dir + "s2' --out '" + dir + "m'");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  const std::string prefix = "lm_experiment: " + dir + "s1: field 'digest-world' is '";
  EXPECT_EQ(r.err.compare(0, prefix.size(), prefix), 0) << r.err;
  EXPECT_NE(r.err.find("(it changed since the shards ran)"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "m"));
}

struct BadMerge
{
  std::string dirs;     // folders under test/fixtures/shards
  std::string message;  // standard error after "lm_experiment: ", folders under test/fixtures/shards
};

class MergeRefuses : public ::testing::TestWithParam<BadMerge>
{
};

TEST_P(MergeRefuses, NamingTheFolderAndTheField)
{
  const std::string out = lm_nav::test::processTempDir() + "bad_merge_out";
  std::filesystem::remove_all(out);
  std::string dirs;
  for (size_t start = 0; start < GetParam().dirs.size();)
  {
    size_t end = GetParam().dirs.find(' ', start);
    end = end == std::string::npos ? GetParam().dirs.size() : end;
    dirs += " '" + kShards + "/" + GetParam().dirs.substr(start, end - start) + "'";
    start = end + 1;
  }
  const Result r = experiment("merge" + dirs + " --out '" + out + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "lm_experiment: " + replaceAll(GetParam().message, "@", kShards + "/") + "\n");
  EXPECT_FALSE(std::filesystem::exists(out));
}

INSTANTIATE_TEST_SUITE_P(
    Fixtures, MergeRefuses,
    ::testing::Values(
        BadMerge{"valid/part1 invalid/other_trials",
                 "@invalid/other_trials: field 'trials' is '5', but @valid/part1 has '4'"},
        BadMerge{"valid/part1 invalid/unknown_field",
                 "@invalid/unknown_field: field 'colour' is 'red', but @valid/part1 has none"},
        BadMerge{"valid/part1", "field 'shard': part 2/2 missing (no folder given has it)"},
        BadMerge{"valid/part2 valid/part1 valid/part2",
                 "@valid/part2: field 'shard' is 2/2, as in @valid/part2 (a part given twice)"},
        BadMerge{"valid/part1 three", "@three/shard.txt: cannot open the file (not a shard's folder?)"},
        BadMerge{"valid/part1 invalid/bad_title",
                 "@invalid/bad_title/shard.txt line 1: expected '# lm_experiment shard, version 4'"},
        BadMerge{"valid/part1 invalid/bad_shard",
                 "@invalid/bad_shard/shard.txt line 2: field 'shard' part 3: must be in 1..2"},
        BadMerge{"valid/part1 invalid/no_rows", "@invalid/no_rows/rows.csv: cannot open the file"},
        BadMerge{"valid/part1 invalid/bad_header", "@invalid/bad_header/rows.csv line 1: not the rows header"},
        BadMerge{"valid/part1 invalid/bad_kind",
                 "@invalid/bad_kind/rows.csv line 3: field 'kind': '1' is not an integer in 0..0"},
        BadMerge{"valid/part1 invalid/bad_route_class",
                 "@invalid/bad_route_class/rows.csv line 3: field 'route_class': unknown value 'huge'"},
        BadMerge{"valid/part1 invalid/short_row", "@invalid/short_row/rows.csv line 3: field 'home_steps': missing"},
        BadMerge{"valid/part1 invalid/unknown_batch",
                 "@invalid/unknown_batch/rows.csv line 3: field 'batch': 'sweep "
                 "slip=0' is no batch of this configuration"},
        BadMerge{"valid/part1 invalid/row_outside_part",
                 "@invalid/row_outside_part/rows.csv line 3: field 'seed': 1 is not in shard 2/2 (seeds 3..4)"},
        BadMerge{"valid/part1 invalid/row_twice",
                 "@invalid/row_twice/rows.csv line 3: field 'seed': 3 of kind 0 given twice"},
        // The fixtures' digest-paper is that of config/reference/paper_table3.csv: they are made
        // again (lm_experiment --trials 4 --kinds obstacles=no,landmarks=regular --shard K/2) when it changes.
        BadMerge{"invalid/changed_paper/part1 invalid/changed_paper/part2",
                 "@invalid/changed_paper/part1: field 'digest-paper' is '0123456789abcdef', but the file now reads "
                 "'e831c5f14f31c12a' (it changed since the shards ran)"},
        BadMerge{"valid/part1 invalid/row_missing",
                 "@invalid/row_missing/rows.csv: field 'batch': 'main' has 1 rows, shard 2/2 runs 2"}));

TEST(Shards, TheValidFixtureMerges)
{
  const Result r = experiment("merge '" + kShards + "/valid/part2' '" + kShards + "/valid/part1'");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("1 kinds x 4 trials (seeds 1..4)"), std::string::npos) << r.out;
}

TEST(Shards, ABadShardOptionIsRefused)
{
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--shard 0/3 --out x", "--shard part 0: must be in 1..3"},
      {"--shard 4/3 --out x", "--shard part 4: must be in 1..3"},
      {"--shard 3 --out x", "--shard '3': expected K/N, e.g. 2/3"},
      {"--shard 1/0 --out x", "--shard count 0: must be in 1..100000"},
      {"--shard 1/100001 --out x", "--shard count 100001: must be in 1..100000"},
      {"--shard a/3 --out x", "--shard part 'a': expected an integer"},
      {"--trials 1 --shard 1/3", "--shard needs --out DIR (the shard's part goes there)"},
      {"merge", "merge needs the shards' folders"},
      {"--trials 2 merge a b", "merge takes the batch's options from the shards, and its --out after 'merge'"},
      {"--kinds all merge a b", "merge takes the batch's options from the shards, and its --out after 'merge'"},
      {"--out x merge a b", "merge takes the batch's options from the shards, and its --out after 'merge'"},
      {"merge a --trials 2", "unknown option '--trials' for merge"}};
  for (const auto& [args, message] : cases)
  {
    const Result r = experiment("--quiet " + args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_EQ(r.out, "") << args;
    EXPECT_EQ(r.err, "lm_experiment: " + message + "\n(see lm_experiment --help)\n") << args;
  }
}
}  // namespace
