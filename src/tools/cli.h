// The command lines of the lm_* tools, parsed by CLI11 behind this small interface (CLI11 is
// compiled once, in cli.cpp): typed options whose values are checked here (integers neither wrap
// nor saturate; ranges are doc/tools.md's limits), the usage text written by the library, and every
// parse error reported as a UsageError (the tools print it and exit with status 2).
#ifndef LM_NAV_TOOLS_CLI_H
#define LM_NAV_TOOLS_CLI_H

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace CLI
{
class App;
}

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

/// The checked conversions the options use, for values checked outside an option too. `name` is
/// the option's ("--trials"); out of range is refused with "NAME V: must be in LO..HI".
long parseInt(const std::string& name, const std::string& text, long lo, long hi);
uint64_t parseSeed(const std::string& name, const std::string& text);
/// Refuses a run of `count` seeds from `seed` whose last seed would pass 2^64 - 1.
void checkSeedRange(const std::string& seed_name, uint64_t seed, const std::string& count_name, uint64_t count);
/// A finite number in (lo, hi] (lo excluded: a range or size that must be positive).
double parseDouble(const std::string& name, const std::string& text, double lo, double hi);

/// A tool or one of its subcommands. Every adder returns *this; `name` is the long option
/// without its dashes, `meta` the value's name in the usage text.
class Command
{
public:
  explicit Command(CLI::App* app) : app_(app)
  {
  }
  Command& integer(const std::string& name, const std::string& meta, long& value, long lo, long hi,
                   const std::string& help);
  Command& seed(const std::string& name, const std::string& meta, uint64_t& value, const std::string& help);
  Command& number(const std::string& name, const std::string& meta, double& value, double lo, double hi,
                  const std::string& help);
  Command& text(const std::string& name, const std::string& meta, std::optional<std::string>& value,
                const std::string& help);
  /// A switch; given twice, it is refused.
  Command& flag(const std::string& name, bool& value, const std::string& help);
  /// After the options are added: `name` only with `other` ("--NAME requires --OTHER"), or never
  /// with it ("--NAME excludes --OTHER"): an option that would do nothing is refused.
  Command& needs(const std::string& name, const std::string& other);
  Command& excludes(const std::string& name, const std::string& other);
  /// The arguments that are not options (the tool checks how many).
  Command& positional(const std::string& meta, std::vector<std::string>& values, const std::string& help);
  /// A subcommand; chosen() tells, after parsing, whether it was the one given.
  Command subcommand(const std::string& name, const std::string& description);
  bool chosen() const;

private:
  CLI::App* app_;
};

class CommandLine
{
public:
  /// `description` follows the usage line, `footer` the options (limits, exit statuses).
  CommandLine(const std::string& tool, const std::string& description, const std::string& footer);
  ~CommandLine();
  Command& root()
  {
    return root_;
  }
  /// Parses the command line. False when the help was asked for and written to standard output
  /// (the tool exits with 0); a bad command line throws UsageError, a failed write to standard
  /// output std::runtime_error.
  bool parse(int argc, char** argv);
  /// Before parse: one of the subcommands must be given, else parse refuses the command line with
  /// "missing NOUN (CHOICES)" or "unknown NOUN 'X' (expected CHOICES)".
  void requireSubcommand(const std::string& noun, const std::string& choices)
  {
    noun_ = noun;
    choices_ = choices;
  }
  /// The help, as --help writes it.
  std::string help() const;

private:
  std::unique_ptr<CLI::App> app_;
  Command root_;
  std::string noun_, choices_;
};

/// printf into a string (output is prepared in full before any of it is written).
std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

}  // namespace cli
}  // namespace lm_nav

#endif  // LM_NAV_TOOLS_CLI_H
