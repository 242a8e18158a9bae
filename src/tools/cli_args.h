// A small command-line parser shared by the lm_* tools: "--name value" options and "--flag" switches.
#ifndef LM_NAV_TOOLS_CLI_ARGS_H
#define LM_NAV_TOOLS_CLI_ARGS_H

#include <cstdint>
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
  /// A checked integer in [lo, hi]; out of range is refused with "--NAME V: must be in LO..HI".
  long getInt(const std::string& name, long fallback, long lo, long hi) const;
  uint64_t getSeed(const std::string& name, uint64_t fallback) const;
  /// A finite number in (lo, hi] (lo excluded: a range or size that must be positive).
  double getDouble(const std::string& name, double fallback, double lo, double hi) const;
  const std::vector<std::string>& positional() const
  {
    return positional_;
  }

private:
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_;
  std::vector<std::string> positional_;
};

/// printf into a string (output is prepared in full before any of it is written).
std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

}  // namespace cli
}  // namespace lm_nav

#endif  // LM_NAV_TOOLS_CLI_ARGS_H
