// Runs the installed lm_route executable as a user would: stdin/stdout/stderr and exit status.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "lm_nav_test/run_tool.h"

namespace
{
const std::string kExe = LM_ROUTE_EXE;
const std::string kFixtures = LM_NAV_TEST_FIXTURES;

using lm_nav::test::slurp;
using Result = lm_nav::test::ToolResult;

Result run(const std::string& args, const std::string& input)
{
  return lm_nav::test::runTool(kExe, args, input);
}

TEST(LmRoute, PacksThePaperExampleFromAFileAndFromStdin)
{
  const std::string expected = slurp(kFixtures + "/routes/paper_example.packed.csv");
  Result r = run("pack '" + kFixtures + "/routes/paper_example.csv'", "");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, expected);
  EXPECT_EQ(r.err, "");
  r = run("pack -", slurp(kFixtures + "/routes/paper_example.csv"));
  EXPECT_EQ(r.out, expected);
  r = run("pack", slurp(kFixtures + "/routes/paper_example.csv"));
  EXPECT_EQ(r.out, expected);
}

TEST(LmRoute, PlanAndReversedPlan)
{
  const std::string packed = slurp(kFixtures + "/routes/paper_example.packed.csv");
  Result r = run("plan", packed);
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out,
            "index,colour,behaviour\n0,yellow,BypassRight\n1,green,BypassLeft\n2,red,BypassRight\n3,blue,MoveTo\n");
  r = run("plan --reverse -", packed);
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out,
            "index,colour,behaviour\n0,blue,MoveTo\n1,red,BypassLeft\n2,green,BypassRight\n3,yellow,BypassLeft\n");
}

TEST(LmRoute, FrontSidesAreBypassedUnlessThePapersTableIsAskedFor)
{
  // Last seen FR, FL, F: lm_nav bypasses the first two on their side, the paper moves to all three.
  const std::string packed = "1,F,2,FR,a\n1,F,3,FL,b\n1,R,4,F,c\n";
  Result r = run("plan", packed);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "index,colour,behaviour\n0,a,BypassLeft\n1,b,BypassRight\n2,c,MoveTo\n");
  r = run("plan --paper-sides", packed);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "index,colour,behaviour\n0,a,MoveTo\n1,b,MoveTo\n2,c,MoveTo\n");
  r = run("plan --reverse", packed);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "index,colour,behaviour\n0,c,MoveTo\n1,b,BypassLeft\n2,a,BypassRight\n");
}

TEST(LmRoute, Stats)
{
  Result r = run("stats", slurp(kFixtures + "/routes/paper_example.csv"));
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, "raw: 16\npacked: 4\nratio: 25.00 %\n");
  r = run("stats", "");
  EXPECT_EQ(r.out, "raw: 0\npacked: 0\nratio: 0.00 %\n");
}

TEST(LmRoute, EmptyInputGivesTheHeaderOnly)
{
  Result r = run("pack", "# nothing seen\n\n");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, "first_step,first_dir,last_step,last_dir,colour\n");
}

struct BadCase
{
  const char* args;
  const char* input;
  const char* message;
};

class LmRouteBadInput : public ::testing::TestWithParam<BadCase>
{
};

TEST_P(LmRouteBadInput, ExitsTwoWithOneMessageAndNoOutput)
{
  const BadCase c = GetParam();
  const Result r = run(c.args, c.input);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, std::string(c.message) + "\n");
}

INSTANTIATE_TEST_SUITE_P(
    Cases, LmRouteBadInput,
    ::testing::Values(
        BadCase{"pack", "1,F,a\n2,X,a\n", "line 2: unknown direction 'X' (expected R, FR, F, FL or L)"},
        BadCase{"pack", "step,direction,colour\nabc,F,a\n", "line 2: step 'abc' is not a number"},
        BadCase{"pack", "-1,F,a\n", "line 1: step -1 is negative"},
        BadCase{"pack", "3,F,a\n2,F,a\n", "line 2: step 2 comes after step 3 (steps must not go backwards)"},
        BadCase{"pack", "1,F\n", "line 1: expected 3 fields step,direction,colour, got 2"},
        BadCase{"pack", "1,F,\n", "line 1: empty colour"},
        BadCase{"stats", "1,F,a\n1,FF,b\n", "line 2: unknown direction 'FF' (expected R, FR, F, FL or L)"},
        BadCase{"plan", "1,F,3\n", "line 1: expected 5 fields first_step,first_dir,last_step,last_dir,colour, got 3"},
        BadCase{"plan", "1,F,4,R,a\n1,F,2,R,b\n", "line 2: records must be sorted by last_step (2 after 4)"}));

TEST(LmRoute, BadArgumentsExitTwo)
{
  Result r = run("", "");
  EXPECT_EQ(r.status, 2);
  r = run("frobnicate", "");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("unknown subcommand 'frobnicate'"), std::string::npos);
  r = run("pack --reverse", "");
  EXPECT_EQ(r.status, 2);
  r = run("pack /nonexistent/file", "");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("/nonexistent/file: cannot open the file"), std::string::npos);
  EXPECT_EQ(r.out, "");
}

TEST(LmRoute, HelpDocumentsEverySubcommandAndFormat)
{
  const Result r = run("--help", "");
  EXPECT_EQ(r.status, 0);
  for (const char* word :
       {"pack", "plan", "--reverse", "stats", "step,direction,colour", "first_step,first_dir,last_step,last_dir,colour",
        "index,colour,behaviour", "BypassLeft", "BypassRight", "MoveTo", "Exit status"})
    EXPECT_NE(r.out.find(word), std::string::npos) << word;
}
}  // namespace
