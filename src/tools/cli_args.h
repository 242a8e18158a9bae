// A small command-line parser shared by the lm_* tools: "--name value" options and "--flag" switches.
#ifndef LM_NAV_TOOLS_CLI_ARGS_H
#define LM_NAV_TOOLS_CLI_ARGS_H

#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace lm_nav
{
namespace cli
{
/// A bad command line: the tools print what() and exit with status 2.
class UsageError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

class Args
{
public:
  /// `options` take a value, `flags` do not; anything else starting with "--" is refused.
  Args(int argc, char** argv, int first, const std::set<std::string>& options, const std::set<std::string>& flags);

  bool flag(const std::string& name) const;
  std::optional<std::string> get(const std::string& name) const;
  std::string get(const std::string& name, const std::string& fallback) const;
  long getInt(const std::string& name, long fallback) const;
  uint64_t getSeed(const std::string& name, uint64_t fallback) const;
  double getDouble(const std::string& name, double fallback) const;
  const std::vector<std::string>& positional() const
  {
    return positional_;
  }

private:
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_;
  std::vector<std::string> positional_;
};

}  // namespace cli
}  // namespace lm_nav

#endif  // LM_NAV_TOOLS_CLI_ARGS_H
