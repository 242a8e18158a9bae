// The tools on bad and edge inputs: limits refused before any work, checked numbers, outputs
// committed all together or not at all, write errors reported with status 2. Every file a test
// writes is inside this process's temporary folder.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "lm_nav_test/run_tool.h"

namespace
{
const std::string kBin = LM_NAV_BIN_DIR;
const std::string kConfig = LM_NAV_CONFIG_DIR;
const std::string kDefaultWorld = kConfig + "/worlds/default.yaml";

using lm_nav::test::slurp;
using Result = lm_nav::test::ToolResult;

Result run(const std::string& tool, const std::string& args)
{
  return lm_nav::test::runTool(kBin + "/" + tool, args);
}

/// Runs `tool args` with standard output on /dev/full (a full disk): only its stderr is kept.
Result runOnFullDisk(const std::string& tool, const std::string& args)
{
  const std::string err = lm_nav::test::processTempDir() + "full_err.txt";
  const std::string cmd = "'" + kBin + "/" + tool + "' " + args + " < /dev/null > /dev/full 2> '" + err + "'";
  const int rc = std::system(cmd.c_str());
  Result r;
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  r.err = slurp(err);
  return r;
}

/// A fresh, empty folder of this test's own inside the process's temporary folder.
std::string freshDir(const std::string& name)
{
  const std::string dir = lm_nav::test::processTempDir() + name;
  std::system(("rm -rf '" + dir + "'").c_str());
  EXPECT_EQ(mkdir(dir.c_str(), 0755), 0) << dir;
  return dir + "/";
}

/// The names in `dir`, sorted, space-separated.
std::string listing(const std::string& dir)
{
  const std::string out = lm_nav::test::processTempDir() + "listing.txt";
  std::system(("ls -A '" + dir + "' > '" + out + "'").c_str());
  std::string text = slurp(out);
  for (char& c : text)
    c = c == '\n' ? ' ' : c;
  return text;
}

bool isSymlink(const std::string& path)
{
  struct stat st;
  return lstat(path.c_str(), &st) == 0 && S_ISLNK(st.st_mode);
}

TEST(Limits, RefusedWithTheLimitNamedBeforeAnyWork)
{
  Result r = run("lm_experiment", "--trials 1 --jobs 100000 --quiet");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("lm_experiment: --jobs 100000: must be in 1..256"), std::string::npos) << r.err;
  r = run("lm_experiment", "--trials 10000000 --quiet");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--trials 10000000: must be in 1..100000"), std::string::npos) << r.err;
  r = run("lm_experiment", "--trials 1 --sweep view_range=10 --sweep-trials 100001 --quiet");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--sweep-trials 100001: must be in 1..100000"), std::string::npos) << r.err;
  r = run("lm_wire_survey", "--trials 100001");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("--trials 100001: must be in 1..100000"), std::string::npos) << r.err;
  r = run("lm_world", "generate --spec block_min=1000,block_max=1001");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("parameter 'block_max' = 1001: must be <= 1000 (the limit)"), std::string::npos) << r.err;
  r = run("lm_world", "generate --spec width=2000,height=2000");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("'width' x 'height' = 2000 x 2000: more than the limit of 1000000 cells"), std::string::npos)
      << r.err;
  r = run("lm_trial", "--generate width=1001,height=1000");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("more than the limit of 1000000 cells"), std::string::npos) << r.err;
  r = run("lm_world", "show '" + kDefaultWorld + "' --view-range 1001");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--view-range 1001: must be > 0 and <= 1000"), std::string::npos) << r.err;
}

TEST(Limits, TheLargestGridStillLoads)
{
  const std::string dir = freshDir("largest_grid");
  std::ofstream(dir + "w.yaml")
      << "width: 1000\nheight: 1000\ntopology: torus\nhome: {cell: [1, 1]}\n"
         "target: {colour: food, cell: [5, 5]}\nlandmarks: []\nobstacles: [[0, 0, 1000, 1]]\n";
  const Result r = run("lm_world", "show '" + dir + "w.yaml' --view-range 1");
  EXPECT_EQ(r.status, 1) << r.err;  // 1: the grid is far from covered, but it loads
  EXPECT_NE(r.out.find("world: 1000 x 1000, torus"), std::string::npos) << r.out;
}

TEST(CheckedNumbers, NothingWrapsOrSaturates)
{
  Result r = run("lm_world", "generate --seed 18446744073709551616");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("--seed '18446744073709551616': expected a non-negative integer below 2^64"), std::string::npos)
      << r.err;
  EXPECT_EQ(run("lm_world", "generate --seed 18446744073709551615").status, 0);
  r = run("lm_experiment", "--trials 4294967297 --quiet");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--trials 4294967297: must be in 1..100000"), std::string::npos) << r.err;
  r = run("lm_trial", "--generate width=4294967316");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("parameter 'width' = '4294967316': expected a 32-bit integer"), std::string::npos) << r.err;
  r = run("lm_world", "show '" + kDefaultWorld + "' --view-range 0");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("lm_world: --view-range 0: must be > 0 and <= 1000"), std::string::npos) << r.err;
}

TEST(WriteErrors, StandardOutputOnAFullDiskIsStatus2WithAMessage)
{
  const std::string raw = lm_nav::test::processTempDir() + "full_raw.csv";
  std::ofstream(raw) << "1,R,red\n2,F,blue\n";
  for (const std::string args : {"pack", "plan", "stats", "stats --wire"})
  {
    const std::string input = args == "plan"
                                  ? "'" + std::string(LM_NAV_TEST_FIXTURES) + "/routes/paper_example.packed.csv'"
                                  : "'" + raw + "'";
    const Result r = runOnFullDisk("lm_route", args + " " + input);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_EQ(r.err, "lm_route: write error on standard output: No space left on device\n") << args;
  }
  Result r = runOnFullDisk("lm_world", "show '" + kDefaultWorld + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "lm_world: write error on standard output: No space left on device\n");
  r = runOnFullDisk("lm_trial", "--world '" + kDefaultWorld + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "lm_trial: write error on standard output: No space left on device\n");
  r = runOnFullDisk("lm_experiment", "--trials 1 --kinds obstacles=no,landmarks=regular --quiet");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "lm_experiment: write error on standard output: No space left on device\n");
  r = runOnFullDisk("lm_wire_survey", "--trials 1");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "lm_wire_survey: write error on standard output: No space left on device\n");
}

TEST(WriteErrors, AFileOutputOnAFullDeviceIsStatus2AndPrintsNothing)
{
  // /dev/full is written in place (opened and written), never renamed over.
  for (const std::string option : {"--csv", "--trace"})
  {
    const Result r = run("lm_trial", "--world '" + kDefaultWorld + "' " + option + " /dev/full");
    EXPECT_EQ(r.status, 2) << option;
    EXPECT_EQ(r.out, "") << option;
    EXPECT_EQ(r.err, "lm_trial: /dev/full: write failed: No space left on device\n") << option;
  }
}

TEST(AtomicOutput, AFailedOutputLeavesNothingBehindAndPrintsNothing)
{
  std::string dir = freshDir("failed_png");
  Result r = run("lm_world", "generate --out '" + dir + "w.yaml' --png '" + dir + "nodir/w.png'");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "lm_world: " + dir + "nodir/w.png: cannot write the file: No such file or directory\n");
  EXPECT_EQ(listing(dir), "");

  dir = freshDir("failed_trace");
  r = run("lm_trial", "--world '" + kDefaultWorld + "' --csv '" + dir + "t.csv' --trace '" + dir + "nodir/t.csv'");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(listing(dir), "");

  dir = freshDir("failed_out");
  r = run("lm_experiment", "--trials 1 --kinds obstacles=no,landmarks=regular --quiet --out '" + dir + "nodir/x'");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "lm_experiment: " + dir + "nodir/x: cannot make the folder: No such file or directory\n");
  EXPECT_EQ(listing(dir), "");

  dir = freshDir("out_is_a_file");
  std::ofstream(dir + "afile") << "old\n";
  r = run("lm_experiment", "--trials 1 --kinds obstacles=no,landmarks=regular --quiet --out '" + dir + "afile'");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "lm_experiment: " + dir + "afile: exists and is not a folder\n");
  EXPECT_EQ(slurp(dir + "afile"), "old\n");
}

TEST(AtomicOutput, ASymlinkIsWrittenThroughAndAFolderRefused)
{
  const std::string dir = freshDir("through_link");
  std::ofstream(dir + "real.yaml") << "old\n";
  ASSERT_EQ(symlink("real.yaml", (dir + "link.yaml").c_str()), 0);
  Result r = run("lm_world", "generate --out '" + dir + "link.yaml'");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(isSymlink(dir + "link.yaml"));
  EXPECT_EQ(slurp(dir + "real.yaml").compare(0, 14, "# lm_nav world"), 0);
  EXPECT_EQ(listing(dir), "link.yaml real.yaml ");

  ASSERT_EQ(mkdir((dir + "adir").c_str(), 0755), 0);
  r = run("lm_trial", "--world '" + kDefaultWorld + "' --csv '" + dir + "adir'");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "lm_trial: " + dir + "adir: is a folder, not a file\n");
  EXPECT_EQ(listing(dir + "adir"), "");
}

TEST(Help, EveryToolDocumentsItselfWithStatus0)
{
  for (const std::string tool :
       {"lm_world", "lm_route", "lm_trial", "lm_experiment", "lm_benchmark", "lm_wire_survey", "lm_camera_survey"})
  {
    const Result r = run(tool, "--help");
    EXPECT_EQ(r.status, 0) << tool << ": " << r.err;
    EXPECT_EQ(r.out.compare(0, 6, "usage:"), 0) << tool;
    EXPECT_NE(r.out.find("Exit status"), std::string::npos) << tool;
  }
  const Result r = run("lm_benchmark", "--frobnicate");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err.compare(0, 43, "lm_benchmark: unknown option '--frobnicate'"), 0) << r.err;
}

}  // namespace
