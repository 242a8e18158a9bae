// The tools' command lines (CLI11 behind src/tools/cli.h): every value CLI11's own conversions
// would take but the documented syntax does not is refused, CLI11's errors are exit status 2 with
// the tools' messages, and --help is status 0 on standard output with every option and limit.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "lm_nav_test/run_tool.h"

namespace
{
using Result = lm_nav::test::ToolResult;

Result run(const std::string& tool, const std::string& args)
{
  return lm_nav::test::runTool(std::string(LM_NAV_BIN_DIR) + "/" + tool, args);
}

struct BadCommandLine
{
  const char* tool;
  const char* args;
  const char* message;  // the whole first line of standard error, after "TOOL: "
};

class CommandLine : public ::testing::TestWithParam<BadCommandLine>
{
};

TEST_P(CommandLine, IsRefusedWithStatus2AndOneMessage)
{
  const BadCommandLine& c = GetParam();
  const Result r = run(c.tool, c.args);
  EXPECT_EQ(r.status, 2) << c.args;
  EXPECT_EQ(r.out, "") << c.args;
  EXPECT_EQ(r.err, std::string(c.tool) + ": " + c.message + "\n(see " + c.tool + " --help)\n") << c.args;
}

INSTANTIATE_TEST_SUITE_P(
    Values, CommandLine,
    ::testing::Values(
        // Accepted by CLI11's integer conversion (strtoll with base 0, or a float read), never by the tools.
        BadCommandLine{"lm_experiment", "--trials 1e3", "--trials '1e3': expected an integer"},
        BadCommandLine{"lm_experiment", "--trials +5", "--trials '+5': expected an integer"},
        BadCommandLine{"lm_experiment", "--trials 0x10", "--trials '0x10': expected an integer"},
        BadCommandLine{"lm_experiment", "--trials ' 5'", "--trials ' 5': expected an integer"},
        BadCommandLine{"lm_experiment", "--trials '5 '", "--trials '5 ': expected an integer"},
        BadCommandLine{"lm_experiment", "--seed 1.5", "--seed '1.5': expected a non-negative integer"},
        BadCommandLine{"lm_experiment", "--seed +1", "--seed '+1': expected a non-negative integer"},
        BadCommandLine{"lm_world", "generate --seed 0x10", "--seed '0x10': expected a non-negative integer"},
        BadCommandLine{"lm_world", "generate --seed -1", "--seed '-1': expected a non-negative integer"},
        BadCommandLine{"lm_world", "generate --view-range inf", "--view-range 'inf': expected a number"},
        // Ranges: the documented limits.
        BadCommandLine{"lm_experiment", "--jobs -1", "--jobs -1: must be in 1..256"},
        BadCommandLine{"lm_experiment", "--jobs=257", "--jobs 257: must be in 1..256"},
        BadCommandLine{"lm_experiment", "--sweep-trials 100001", "--sweep-trials 100001: must be in 1..100000"},
        BadCommandLine{"lm_wire_survey", "--max-ticks 1000001", "--max-ticks 1000001: must be in 1..1000000"},
        BadCommandLine{"lm_wire_survey", "--loss 1.5", "--loss '1.5': expected a share in [0, 1]"},
        BadCommandLine{"lm_wire_survey", "--loss 0.1,,0.3", "--loss '': expected a share in [0, 1]"},
        BadCommandLine{"lm_wire_survey", "--loss 0.1,0.1", "--loss 0.1 is given twice"},
        BadCommandLine{"lm_wire_survey",
                       "--loss 0,0.01,0.02,0.03,0.04,0.05,0.06,0.07,0.08,0.09,0.1,0.11,0.12,0.13,0.14,0.15,0.16",
                       "--loss: more than 16 shares"},
        BadCommandLine{"lm_wire_survey", "--max-tries 3", "--max-tries requires --loss"},
        BadCommandLine{"lm_wire_survey", "--loss 0.1 --frame-payload 0", "--frame-payload 0: must be in 1..65535"},
        BadCommandLine{"lm_world", "show x.yaml --view-range 1000.5", "--view-range 1000.5: must be > 0 and <= 1000"},
        // CLI11's own errors, in the tools' words.
        BadCommandLine{"lm_experiment", "--trials", "--trials needs a value"},
        BadCommandLine{"lm_wire_survey", "--trials=", "--trials needs a value"},
        BadCommandLine{"lm_experiment", "--trials 1 --trials 2", "--trials given more than once"},
        BadCommandLine{"lm_experiment", "--quiet=yes", "--quiet takes no value"},
        BadCommandLine{"lm_experiment", "-x", "unknown option '-x'"},
        BadCommandLine{"lm_experiment", "extra", "unexpected argument 'extra'"},
        BadCommandLine{"lm_benchmark", "--world a b", "unexpected argument 'b'"},
        BadCommandLine{"lm_trial", "--world", "--world needs a value"},
        BadCommandLine{"lm_world", "", "missing command (generate or show)"},
        BadCommandLine{"lm_world", "draw", "unknown command 'draw' (expected generate or show)"},
        BadCommandLine{"lm_world", "generate --frob", "unknown option '--frob' for generate"},
        BadCommandLine{"lm_world", "show", "show needs exactly one world file"},
        BadCommandLine{"lm_route", "", "missing subcommand (pack, plan, stats, encode or decode)"},
        BadCommandLine{"lm_route", "stats --reverse", "unknown option '--reverse' for stats"},
        BadCommandLine{"lm_route", "pack a b", "more than one input file"},
        BadCommandLine{"lm_colony", "--seeds 0", "--seeds 0: must be in 1..100000"},
        BadCommandLine{"lm_colony", "--foragers 1,x", "--foragers 'x': expected an integer in 0..256"},
        BadCommandLine{"lm_colony", "--foragers 2,2", "--foragers 2 is given twice"},
        BadCommandLine{"lm_colony", "--foragers 255",
                       "parameter 'foragers' = 255: must be in 0..254 (scouts + foragers <= the limit)"},
        BadCommandLine{"lm_colony", "--loss 0,1.5", "--loss '1.5': expected a share in [0, 1]"},
        BadCommandLine{"lm_colony", "--vary sources", "--vary 'sources': expected KEY=V1,V2,..."},
        BadCommandLine{"lm_colony", "--vary band=10", "parameter 'band' = '10': expected LO-HI"},
        BadCommandLine{"lm_colony", "--arms shared,walk",
                       "--world/--preset/--params/--arms: unknown colony arm 'walk' (expected "
                       "shared,paper,private,search,oracle)"},
        BadCommandLine{"lm_colony", "--policy oldest", "--policy 'oldest': expected newest, shortest or least_used"},
        BadCommandLine{"lm_colony", "--refine maybe", "--refine 'maybe': expected yes or no"},
        BadCommandLine{"lm_colony", "--scouts-idle sleep", "--scouts-idle 'sleep': expected rest, search or forage"},
        BadCommandLine{"lm_colony", "--world sources=0", "parameter 'sources' = 0: must be >= 1 for a colony"},
        BadCommandLine{"lm_colony", "--foragers 1,2 --headline 4",
                       "parameter 'headline' = 4: must be one of the sizes (foragers)"},
        BadCommandLine{"lm_colony", "--world-file x.yaml --world sources=2",
                       "--world-file excludes --world and --vary (the file is the world)"},
        BadCommandLine{"lm_colony", "--shard 1/2", "--shard needs --out DIR (the shard's part goes there)"},
        BadCommandLine{"lm_colony", "merge", "merge needs the shards' folders"},
        BadCommandLine{"lm_colony", "--seeds 2 merge x",
                       "merge takes the study's options from the shards, and its "
                       "--out after 'merge'"}));

struct HelpCase
{
  const char* args;
  std::vector<const char*> words;
};

TEST(CommandLine, HelpIsStatus0OnStandardOutputWithEveryOptionAndLimit)
{
  const std::vector<std::pair<std::string, HelpCase>> tools = {
      {"lm_world", {"--help", {"generate", "show", "--seed", "--spec", "--out", "--png", "--view-range", "Limits:"}}},
      {"lm_world", {"generate -h", {"usage: lm_world generate", "--seed", "--view-range", "Limits:"}}},
      {"lm_route", {"-h", {"pack", "plan", "--reverse", "stats", "--wire", "encode", "--target", "decode"}}},
      {"lm_trial",
       {"--help",
        {"--world", "--generate", "--seed", "--preset", "--params", "--followers", "--png", "--csv", "--trace"}}},
      {"lm_experiment",
       {"--help",
        {"--trials", "--seed", "--jobs", "--topology", "--kinds", "--followers", "--preset", "--params",
         "--world-params", "--world", "--paper", "--deviations", "--sweep", "--sweep-trials", "--out", "--quiet",
         "--trials and --sweep-trials 1..100000, --jobs 1..256"}}},
      {"lm_benchmark", {"--help", {"--world", "Exit status"}}},
      {"lm_wire_survey",
       {"--help",
        {"--trials", "--first-seed", "--max-ticks", "--loss", "--frame-payload", "--max-tries",
         "--trials 1..100000, --max-ticks 1..1000000"}}},
      {"lm_colony",
       {"--help", {"--seeds",  "--seed", "--ticks", "--scouts", "--foragers", "--headline", "--arms",
                   "--loss",   "--vary", "--world", "--preset", "--params",   "--policy",   "--scouts-idle",
                   "--refine", "--jobs", "--shard", "--out",    "merge",      "Limits:"}}},
      {"lm_camera_survey",
       {"--help",
        {"--trials", "--seed", "--preset", "--params", "--sweep", "--jobs", "--out", "--quiet",
         "--trials 1..100000, --jobs 1..256"}}}};
  for (const auto& [tool, c] : tools)
  {
    const Result r = run(tool, c.args);
    EXPECT_EQ(r.status, 0) << tool << " " << c.args << ": " << r.err;
    EXPECT_EQ(r.err, "") << tool;
    EXPECT_EQ(r.out.compare(0, 7 + tool.size(), "usage: " + tool), 0) << r.out;
    EXPECT_NE(r.out.find("Exit status"), std::string::npos) << tool;
    for (const char* w : c.words)
      EXPECT_NE(r.out.find(w), std::string::npos) << tool << " " << c.args << ": " << w;
  }
}
}  // namespace
