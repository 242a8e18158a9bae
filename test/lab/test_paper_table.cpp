// The paper's Table 3 as lm_experiment reads it (--paper): the shipped table, and one fixture per
// invalid input, each refused with the message its .expect file gives, naming the file and line.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <string>
#include <vector>

#include "lm_nav/lab/experiment.h"
#include "lm_nav_test/error_of.h"
#include "lm_nav_test/fixture_files.h"

namespace
{
const std::string kInvalid = std::string(LM_NAV_TEST_FIXTURES) + "/paper/invalid";

std::string firstLine(const std::string& path)
{
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

std::string loadError(const std::string& path)
{
  return lm_nav::test::errorOf([&] { lm_nav::lab::loadPaperTable(path); });
}

TEST(PaperTable, TheShippedTableHasEveryCellOnce)
{
  const auto rows = lm_nav::lab::loadPaperTable(std::string(LM_NAV_CONFIG_DIR) + "/reference/paper_table3.csv");
  ASSERT_EQ(rows.size(), 12u);
  EXPECT_DOUBLE_EQ(rows[0].packed_pct, 8.7);
  EXPECT_DOUBLE_EQ(rows[0].step_change_pct, 127.0);
  EXPECT_DOUBLE_EQ(rows[0].failure_pct, 7.9);
}

TEST(PaperTable, EveryInvalidFixtureIsRefusedNamingTheFileLineAndField)
{
  const auto files = lm_nav::test::listFiles(kInvalid, ".csv");
  ASSERT_GE(files.size(), 20u);
  for (const std::string& f : files)
  {
    const std::string expect = firstLine(f.substr(0, f.size() - 4) + ".expect");
    ASSERT_FALSE(expect.empty()) << f << " has no .expect";
    EXPECT_EQ(loadError(f), f + ": " + expect);
  }
}

TEST(PaperTable, AFolderAMissingFileAndAHugeFileAreRefusedUnread)
{
  const std::string dir = ::testing::TempDir() + "lm_nav_paper_" + std::to_string(getpid());
  mkdir(dir.c_str(), 0755);
  EXPECT_EQ(loadError(dir), dir + ": not a file");
  EXPECT_EQ(loadError(dir + "/missing.csv"), dir + "/missing.csv: cannot open the file");
  const std::string huge = dir + "/huge.csv";
  {
    std::ofstream out(huge);
    out << std::string(lm_nav::lab::kMaxPaperTableBytes + 1, 'x');
  }
  EXPECT_EQ(loadError(huge), huge + ": 65537 bytes, more than the 65536 a table may have");
  unlink(huge.c_str());
  rmdir(dir.c_str());
}

TEST(PaperTable, CrlfLineEndsAndRowsInAnyOrderAreRead)
{
  std::ifstream in(std::string(LM_NAV_CONFIG_DIR) + "/reference/paper_table3.csv");
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);)
    lines.push_back(l);
  std::reverse(lines.begin() + 1, lines.end());
  const std::string path = ::testing::TempDir() + "lm_nav_paper_crlf_" + std::to_string(getpid()) + ".csv";
  {
    std::ofstream out(path);
    for (const std::string& l : lines)
      out << l << "\r\n";
  }
  const auto rows = lm_nav::lab::loadPaperTable(path);
  unlink(path.c_str());
  ASSERT_EQ(rows.size(), 12u);
  EXPECT_TRUE(rows[0].obstacles) << "the last row first";
}
}  // namespace
