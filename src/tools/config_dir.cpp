#include "config_dir.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <stdexcept>
#include <vector>

namespace lm_nav
{
namespace tools
{
namespace
{
bool isDirectory(const std::string& path)
{
  struct stat st;
  return stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

std::string executableDir()
{
  std::vector<char> buf(4096);
  const ssize_t n = readlink("/proc/self/exe", buf.data(), buf.size() - 1);
  if (n <= 0)
    return "";
  const std::string exe(buf.data(), static_cast<size_t>(n));
  return exe.substr(0, exe.find_last_of('/'));
}
}  // namespace

std::string configDir()
{
  if (const char* env = std::getenv("LM_NAV_CONFIG_DIR"))
  {
    if (!isDirectory(env))
      throw std::runtime_error(std::string("LM_NAV_CONFIG_DIR=") + env + ": not a directory");
    return env;
  }
  // <prefix>/lib/lm_nav/<tool> -> <prefix>/share/lm_nav/config
  const std::string beside = executableDir() + "/../../share/lm_nav/config";
  if (!isDirectory(beside))
    throw std::runtime_error("no config directory at " + beside + " (set LM_NAV_CONFIG_DIR)");
  return beside;
}
}  // namespace tools
}  // namespace lm_nav
