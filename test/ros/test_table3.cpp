// Runs inside table3.test: table3.launch as a user would start it (against the test's master), then
// lm_experiment on the same trials; the two folders' CSVs must be the same bytes.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "ros_test_util.h"

namespace
{
using lm_nav::test::run;
using lm_nav::test::slurp;

/// table3.launch with `args` and lm_experiment on the same `trials` write the same CSVs.
void expectTheBatchOfLmExperiment(const std::string& name, int trials, const std::string& args)
{
  const std::string dir = ::testing::TempDir() + "lm_nav_table3_" + name + "_" + std::to_string(getpid());
  ASSERT_EQ(run("rm -rf '" + dir + "' && mkdir -p '" + dir + "'"), 0);
  const int rc = run("timeout 200 roslaunch lm_nav table3.launch trials:=" + std::to_string(trials) + " out:=" + dir +
                     "/ros headless:=false " + args + " > " + dir + "/launch.log 2>&1");
  ASSERT_EQ(rc, 0) << "124 is the timeout\n" << slurp(dir + "/launch.log");
  ASSERT_EQ(run("'" + std::string(LM_NAV_BIN_DIR) + "/lm_experiment' --trials " + std::to_string(trials) +
                " --jobs 1 --quiet --out '" + dir + "/headless' > " + dir + "/headless.log 2>&1"),
            0)
      << slurp(dir + "/headless.log");
  const std::string trials_csv = slurp(dir + "/ros/trials.csv");
  // Every kind and both topologies are in it: one row per trial (the route follower only).
  std::set<std::string> kinds, topologies;
  std::istringstream lines(trials_csv);
  std::string line;
  std::getline(lines, line);
  size_t rows = 0;
  while (std::getline(lines, line))
  {
    ++rows;
    kinds.insert(line.substr(0, line.find("\",")));
    topologies.insert(line.substr(line.rfind(',') + 1));
  }
  EXPECT_EQ(rows, 4u * trials) << trials_csv;
  EXPECT_EQ(kinds.size(), 4u) << trials_csv;
  EXPECT_EQ(topologies, (std::set<std::string>{"bounded", "torus"})) << trials_csv;
  EXPECT_EQ(trials_csv, slurp(dir + "/headless/trials.csv"));
  const std::string table3 = slurp(dir + "/ros/table3.csv");
  EXPECT_NE(table3, "");
  EXPECT_EQ(table3, slurp(dir + "/headless/table3.csv"));
}

TEST(Table3, TheBatchThroughRosWritesLmExperimentsCsvs)
{
  expectTheBatchOfLmExperiment("nodes", 10, "");
}

// The simulator, scout and follower as nodelets of one manager: pointers instead of sockets, the
// same trials.
TEST(Table3, TheBatchThroughNodeletsWritesLmExperimentsCsvs)
{
  expectTheBatchOfLmExperiment("nodelets", 10, "nodelets:=true");
}
}  // namespace

int main(int argc, char** argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "table3_test");
  return RUN_ALL_TESTS();
}
