// Runs an installed tool as a user would: arguments, standard input, output, error and exit status.
#ifndef LM_NAV_TEST_TOOLS_RUN_TOOL_H
#define LM_NAV_TEST_TOOLS_RUN_TOOL_H

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace lm_nav
{
namespace test
{
struct ToolResult
{
  int status = -1;
  std::string out;
  std::string err;
};

inline std::string slurp(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A folder of this test process's own, so that test runs of several checkouts at once do not
/// share files.
inline std::string processTempDir()
{
  static const std::string dir = []
  {
    std::string templ = ::testing::TempDir() + "lm_nav_test_XXXXXX";
    if (!mkdtemp(templ.data()))
      throw std::runtime_error("cannot make a temporary folder under " + ::testing::TempDir());
    return templ + "/";
  }();
  return dir;
}

/// A fresh, empty folder `name` in this process's temporary folder (emptied when it exists).
inline std::string freshDir(const std::string& name)
{
  const std::string dir = processTempDir() + name + "/";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// Runs `exe args` with `input` on standard input.
inline ToolResult runTool(const std::string& exe, const std::string& args, const std::string& input = "")
{
  const std::string dir = processTempDir();
  const std::string in = dir + "lm_tool_in.txt", out = dir + "lm_tool_out.txt", err = dir + "lm_tool_err.txt";
  std::ofstream(in) << input;
  const std::string cmd = "'" + exe + "' " + args + " < '" + in + "' > '" + out + "' 2> '" + err + "'";
  const int rc = std::system(cmd.c_str());
  ToolResult r;
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

}  // namespace test
}  // namespace lm_nav

#endif  // LM_NAV_TEST_TOOLS_RUN_TOOL_H
