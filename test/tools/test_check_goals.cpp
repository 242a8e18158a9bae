// scripts/check_goals.py as a user runs it: its failure table counts every failed route trial of
// the batch once, and a batch file that the trials do not repeat is refused.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "lm_nav_test/run_tool.h"

namespace
{
using Result = lm_nav::test::ToolResult;
using lm_nav::test::freshDir;
const std::string kScripts = LM_NAV_SCRIPTS_DIR;

Result checkGoals(const std::string& args)
{
  return lm_nav::test::runTool("/usr/bin/python3",
                               "'" + kScripts + "/check_goals.py' --bin '" + std::string(LM_NAV_BIN_DIR) + "' " + args);
}

/// The fields of a trials.csv row after its quoted kind: seed, follower, scout_found, ...
std::vector<std::string> fieldsAfterKind(const std::string& line)
{
  std::vector<std::string> out;
  std::stringstream rest(line.substr(line.find('"', 1) + 2));
  for (std::string f; std::getline(rest, f, ',');)
    out.push_back(f);
  return out;
}

int failedRouteTrials(const std::string& trials_csv)
{
  std::ifstream in(trials_csv);
  std::string line;
  std::getline(in, line);  // header
  int n = 0;
  while (std::getline(in, line))
  {
    const std::vector<std::string> f = fieldsAfterKind(line);
    // seed, follower, scout_found, scout_steps, raw_points, packed_points, follower_steps, success
    if (f.size() > 7 && f[1] == "route" && f[2] == "1" && f[7] != "1")
      ++n;
  }
  return n;
}

/// The "fails" column of the failure table's "all" row for `topology`, or -1.
int tableTotal(const std::string& out, const std::string& topology)
{
  std::stringstream ss(out.substr(out.find("== how the route follower failed")));
  for (std::string line; std::getline(ss, line);)
  {
    std::stringstream fields(line);
    std::string topo, cell;
    int fails = -1;
    if (fields >> topo >> cell >> fails && topo == topology && cell == "all")
      return fails;
  }
  return -1;
}

TEST(CheckGoals, FailureKindsAtTheirEdges)
{
  const Result r = lm_nav::test::runTool("/usr/bin/python3",
                                         "'" + kScripts + "/../test/tools/check_goals_kinds.py' '" + kScripts + "'");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("Ran 6 tests"), std::string::npos) << r.err;  // none skipped or lost
}

TEST(CheckGoals, CountsEachFailedRouteTrialOnce)
{
  // Seed 300124, one trial per kind: the obstacle world with irregular landmarks fails (bounded).
  const std::string dir = freshDir("check_goals");
  const Result r = checkGoals("--seed 300124 --trials 1 --sweep-trials 1 --jobs 2 --out '" + dir + "'");
  ASSERT_EQ(r.status, 1) << r.err;  // goals missed on so few trials
  ASSERT_NE(r.out.find("== how the route follower failed"), std::string::npos) << r.out;
  int failed = 0;
  for (const std::string topo : {"bounded", "torus"})
  {
    const int n = failedRouteTrials(dir + topo + "/trials.csv");
    EXPECT_EQ(tableTotal(r.out, topo), n) << topo << "\n" << r.out;
    failed += n;
  }
  EXPECT_GT(failed, 0) << "the seed must give a failure for the table to show one";
  // --list-failures names each failed trial with a command that repeats it.
  const Result listed = checkGoals("--seed 300124 --trials 1 --reuse --list-failures --out '" + dir + "'");
  EXPECT_EQ(listed.status, 1);
  const size_t at = listed.out.find("== each failed route trial");
  ASSERT_NE(at, std::string::npos) << listed.out;
  std::stringstream lines(listed.out.substr(listed.out.find('\n', at) + 1));
  int commands = 0;
  for (std::string line; std::getline(lines, line) && !line.empty();)
  {
    const size_t exe = line.find('/');
    ASSERT_NE(exe, std::string::npos) << line;
    // As a user pastes it into a shell: the listing quotes what needs quoting.
    const std::string script = dir + "again.sh";
    std::ofstream(script) << line.substr(exe) << "\n";
    const Result again = lm_nav::test::runTool("/bin/sh", "'" + script + "'");
    EXPECT_EQ(again.status, 1) << line << "\n" << again.err;  // 1: the follower missed the target
    ++commands;
  }
  EXPECT_EQ(commands, failed);
  // --no-why leaves the table out; --reuse reads the same files and prints the same table.
  const Result skipped = checkGoals("--seed 300124 --trials 1 --reuse --no-why --out '" + dir + "'");
  EXPECT_EQ(skipped.out.find("== how the route follower failed"), std::string::npos);
  const Result reused = checkGoals("--seed 300124 --trials 1 --reuse --out '" + dir + "'");
  EXPECT_EQ(reused.out, r.out.substr(r.out.find("\n=="))) << "a reuse prints no commands, the rest alike";
}

TEST(CheckGoals, RefusesAFailureTheTrialDoesNotRepeat)
{
  const std::string dir = freshDir("check_goals_edited");
  ASSERT_EQ(checkGoals("--seed 300124 --trials 1 --sweep-trials 1 --jobs 2 --out '" + dir + "'").status, 1);
  // Mark the first successful route trial of the bounded batch as failed.
  const std::string path = dir + "bounded/trials.csv";
  std::string text = lm_nav::test::slurp(path);
  std::stringstream in(text);
  std::string edited, line, seed;
  while (std::getline(in, line))
  {
    std::vector<std::string> f = line[0] == '"' ? fieldsAfterKind(line) : std::vector<std::string>{};
    if (seed.empty() && f.size() > 7 && f[1] == "route" && f[2] == "1" && f[7] == "1")
    {
      seed = f[0];
      const size_t at = line.find('"', 1) + 2;
      std::string rest;
      for (size_t k = 0; k < f.size(); ++k)
        rest += (k ? "," : "") + (k == 7 ? std::string("0") : f[k]);
      line = line.substr(0, at) + rest;
    }
    edited += line + "\n";
  }
  ASSERT_FALSE(seed.empty());
  std::ofstream(path) << edited;
  const Result r = checkGoals("--seed 300124 --trials 1 --reuse --out '" + dir + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(
      r.err.find(" exited 0 (the follower reached the target): it does not repeat the batch's failure (seed " + seed),
      std::string::npos)
      << r.err;
}

}  // namespace
