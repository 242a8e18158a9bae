// scripts/reproduction.py as a user runs it: the distance to the paper it prints is the one its
// inputs give (a table whose figures are known), a bad table is refused naming the file, and
// doc/reproduction.md is what the script writes.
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
using lm_nav::test::slurp;
const std::string kScripts = LM_NAV_SCRIPTS_DIR;
const std::string kConfig = LM_NAV_CONFIG_DIR;

Result reproduction(const std::string& args)
{
  return lm_nav::test::runTool("/usr/bin/python3", "'" + kScripts + "/reproduction.py' " + args);
}

/// A table3.csv of the route follower with every cell of the paper's table: `trials` routes each,
/// packed `packed_off` points above the paper, the paper's step change, no failure.
void writeTable(const std::string& path, int trials, double packed_off, size_t cells = 12)
{
  std::ifstream paper(kConfig + "/reference/paper_table3.csv");
  std::string line;
  std::getline(paper, line);  // header
  std::ofstream out(path);
  out << "obstacles,landmarks,route_class,follower,trials,packed_length_pct,step_change_pct,step_total_pct,"
         "failure_pct,failure_ci95,lost_share_pct,paper_packed_length_pct,paper_step_change_pct,paper_failure_pct\n";
  for (size_t n = 0; n < cells && std::getline(paper, line); ++n)
  {
    std::stringstream fields(line);
    std::vector<std::string> f;
    for (std::string x; std::getline(fields, x, ',');)
      f.push_back(x);
    ASSERT_EQ(f.size(), 6u) << line;
    out << f[0] << ',' << f[1] << ',' << f[2] << ",route," << trials << ',' << std::stod(f[3]) + packed_off << ','
        << f[4] << ',' << f[4] << ",0.0,0.0,10.0," << f[3] << ',' << f[4] << ',' << f[5] << '\n';
    out << f[0] << ',' << f[1] << ',' << f[2] << ",none," << trials << ",9,300,300,50.0,5.0,90.0," << f[3] << ','
        << f[4] << ',' << f[5] << '\n';
  }
}

TEST(Reproduction, TheDistanceToThePaperIsTheOneItsTablesGive)
{
  const std::string dir = freshDir("reproduction_compare");
  for (const char* preset : {"paper", "lm_nav"})
    std::filesystem::create_directories(dir + preset);
  writeTable(dir + "paper/table3.csv", 100, 0.5);
  writeTable(dir + "lm_nav/table3.csv", 100, 1.5);
  const Result r = reproduction("compare '" + dir + "paper' '" + dir + "lm_nav' --out '" + dir + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  // No failure in 100 routes: Wilson's interval is 0-3.7 %, so the paper's 2.4-3.5 % cells are
  // inside it (7 of them) and its 6.3-8.0 % cells outside; the failure error is the paper's mean.
  EXPECT_NE(r.out.find("preset paper: success 100.0 % over 1200 routes (paper 92-98); distance to the paper, mean / "
                       "max absolute error: packed 0.50 / 0.5 points (12/12 cells within 1), steps 0.0 / 0 (12/12 "
                       "within 15), failure 4.7 / 8.0 (the paper's inside our 95 % interval in 7/12)"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("preset lm_nav: success 100.0 % over 1200 routes (paper 92-98); distance to the paper, mean / "
                       "max absolute error: packed 1.50 / 1.5 points (0/12 cells within 1)"),
            std::string::npos)
      << r.out;
  const std::string md = slurp(dir + "reproduction.md");
  EXPECT_NE(md.find("| no obstacles, regular, short | 8.7 | 127 | 7.9 | 9.2 | 127 | 0.0 (0.0-3.7) outside |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| no obstacles, regular, medium | 9.2 | 125 | 2.4 | 9.7 | 125 | 0.0 (0.0-3.7) inside |"),
            std::string::npos)
      << md;
  EXPECT_EQ(slurp(dir + "reproduction.png").substr(1, 3), "PNG");
}

TEST(Reproduction, ABadTableIsRefusedNamingTheFileAndNothingIsWritten)
{
  const std::string dir = freshDir("reproduction_bad");
  for (const char* preset : {"paper", "lm_nav"})
    std::filesystem::create_directories(dir + preset);
  writeTable(dir + "lm_nav/table3.csv", 100, 0.0);
  {
    std::ofstream(dir + "paper/table3.csv") << "obstacles,landmarks\nno,regular\n";
  }
  Result r = reproduction("compare '" + dir + "paper' '" + dir + "lm_nav' --out '" + dir + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(dir + "paper/table3.csv: not an lm_experiment table3.csv"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "reproduction.md"));
  r = reproduction("compare '" + dir + "nowhere' '" + dir + "lm_nav' --out '" + dir + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(dir + "nowhere/table3.csv: No such file or directory"), std::string::npos) << r.err;
  r = reproduction("compare '" + dir + "lm_nav' '" + dir + "lm_nav' --out '" + dir + "missing'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--out " + dir + "missing: not a folder"), std::string::npos) << r.err;
  EXPECT_EQ(reproduction("frobnicate").status, 2);
}

/// The lines of a reproduction.md that do not hold figures: its headings and each reading's topic.
std::vector<std::string> skeleton(const std::string& md)
{
  std::vector<std::string> out;
  std::stringstream ss(md);
  for (std::string line; std::getline(ss, line);)
  {
    if (line.rfind("## ", 0) == 0)
      out.push_back(line);
    else if (line.rfind("| ", 0) == 0 && line.find(" | «") != std::string::npos)
      out.push_back(line.substr(0, line.find(" | «")));
  }
  return out;
}

TEST(Reproduction, TheShippedDocIsWhatTheScriptWrites)
{
  // A short run of the same command: the same headings and readings as the shipped file, whose
  // figures the full run gives (scripts/run.sh reproduction).
  const std::string dir = freshDir("reproduction_doc");
  const Result r = reproduction("doc '" + std::string(LM_NAV_BIN_DIR) + "' --out '" + dir + "r.md' --trials 30");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string fresh = slurp(dir + "r.md");
  const std::string shipped = slurp(kScripts + "/../doc/reproduction.md");
  EXPECT_NE(shipped.find("Generated by `scripts/run.sh reproduction`"), std::string::npos);
  EXPECT_NE(shipped.find("runs of 1000 trials per kind"), std::string::npos);
  EXPECT_NE(fresh.find("runs of 30 trials per kind"), std::string::npos);
  EXPECT_EQ(skeleton(fresh), skeleton(shipped));
  EXPECT_GE(skeleton(shipped).size(), 20u);
  // Every reading of the preset file appears in the table, with the value the file gives it.
  std::ifstream preset(kConfig + "/presets/paper.yaml");
  for (std::string line; std::getline(preset, line);)
  {
    if (line.empty() || line[0] == '#')
      continue;
    const std::string key = line.substr(0, line.find(':'));
    std::string value = line.substr(line.find(':') + 1);
    value = value.substr(value.find_first_not_of(' '));
    value = value.substr(0, value.find(' '));
    EXPECT_NE(shipped.find("`" + key + ": " + value + "`"), std::string::npos) << key;
  }
}
/// doc/tools.md's reference is every tool's --help as the tools print it now, and the check fails
/// on a copy whose reference says anything else.
TEST(ToolsDoc, TheShippedReferenceIsEveryToolsHelp)
{
  const std::string script = "'" + kScripts + "/tools_doc.sh'";
  const std::string bin = " '" + std::string(LM_NAV_BIN_DIR) + "'";
  Result r = lm_nav::test::runTool("/bin/bash", script + " --check" + bin);
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  const std::string dir = freshDir("tools_doc");
  std::string doc = slurp(kScripts + "/../doc/tools.md");
  const size_t at = doc.find("  --trials N");
  ASSERT_NE(at, std::string::npos);
  doc.replace(at, 12, "  --trialz N");
  std::ofstream(dir + "tools.md") << doc;
  r = lm_nav::test::runTool("/usr/bin/env", "LM_NAV_TOOLS_DOC='" + dir + "tools.md' bash " + script + " --check" + bin);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("-  --trialz N"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("is not what the tools print"), std::string::npos) << r.err;
  // Written again, the copy is what the tools print.
  r = lm_nav::test::runTool("/usr/bin/env", "LM_NAV_TOOLS_DOC='" + dir + "tools.md' bash " + script + bin);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(slurp(dir + "tools.md"), slurp(kScripts + "/../doc/tools.md"));
}

}  // namespace
