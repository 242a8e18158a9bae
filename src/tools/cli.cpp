#include "cli.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>

#include "lm_nav/core/param_text.h"
#include "lm_nav/core/streams.h"
#include "lm_nav/lab/output_files.h"

namespace lm_nav
{
namespace cli
{
namespace
{
std::string shortest(double v)
{
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}

/// CLI11's layout, with the usage line first (as the tools have always printed it) and in lower case.
class Formatter : public CLI::Formatter
{
public:
  std::string make_help(const CLI::App* app, std::string name, CLI::AppFormatMode mode) const override
  {
    if (mode == CLI::AppFormatMode::Sub)
      return make_expanded(app);
    std::string usage = make_usage(app, name);
    if (usage.compare(0, 6, "Usage:") == 0)
      usage[0] = 'u';
    return usage + "\n" + make_description(app) + make_positionals(app) + make_groups(app, mode) +
           make_subcommands(app, mode) + "\n" + make_footer(app);
  }
};

/// CLI11's own messages for a value missing, an option given twice or a value given to a flag,
/// in the tools' words (the rest are kept as CLI11 words them).
[[noreturn]] void rethrow(const CLI::ParseError& e)
{
  const std::string what = e.what();
  const size_t colon = what.find(':');
  const std::string name = what.substr(0, colon);
  if (colon != std::string::npos && what.find(" required ") != std::string::npos &&
      what.find(" missing") != std::string::npos)
    throw UsageError(name + " needs a value");
  if (colon != std::string::npos && what.find("At Most 1 required") != std::string::npos)
    throw UsageError(name + " given more than once");
  const std::string override_text = " was given a disallowed flag override";
  const size_t at = what.find(override_text);
  if (at != std::string::npos)
    throw UsageError("--" + what.substr(0, at) + " takes no value");
  throw UsageError(what);
}
}  // namespace

long parseInt(const std::string& name, const std::string& text, long lo, long hi)
{
  const auto out = core::parseInt64(text);
  if (!out)
    throw UsageError(name + " '" + text + "': expected an integer");
  if (*out < lo || *out > hi)
    throw UsageError(name + " " + text + ": must be in " + std::to_string(lo) + ".." + std::to_string(hi));
  return static_cast<long>(*out);
}

uint64_t parseSeed(const std::string& name, const std::string& text)
{
  const auto out = core::parseUint64(text);
  if (!out)
    throw UsageError(name + " '" + text + "': expected a non-negative integer" +
                     (!text.empty() && text.find_first_not_of("0123456789") == std::string::npos ? " below 2^64" : ""));
  return *out;
}

void checkSeedRange(const std::string& seed_name, uint64_t seed, const std::string& count_name, uint64_t count)
{
  if (!core::seedsFit(seed, count))
    throw UsageError(seed_name + " " + std::to_string(seed) + " with " + count_name + " " + std::to_string(count) +
                     ": the last seed would pass 2^64 - 1 (seeds do not wrap)");
}

double parseDouble(const std::string& name, const std::string& text, double lo, double hi)
{
  const auto out = core::parseNumber(text);
  if (!out)
    throw UsageError(name + " '" + text + "': expected a number");
  if (!(*out > lo && *out <= hi))
    throw UsageError(name + " " + text + ": must be > " + shortest(lo) + " and <= " + shortest(hi));
  return *out;
}

// Every value is taken as text and converted by the checked parsers above: CLI11's own integer
// conversion takes "0x10", "010" and " 5".
Command& Command::integer(const std::string& name, const std::string& meta, long& value, long lo, long hi,
                          const std::string& help)
{
  const std::string option = "--" + name;
  app_->add_option_function<std::string>(
          option, [option, &value, lo, hi](const std::string& v) { value = parseInt(option, v, lo, hi); }, help)
      ->type_name(meta);
  return *this;
}

Command& Command::seed(const std::string& name, const std::string& meta, uint64_t& value, const std::string& help)
{
  const std::string option = "--" + name;
  app_->add_option_function<std::string>(
          option, [option, &value](const std::string& v) { value = parseSeed(option, v); }, help)
      ->type_name(meta);
  return *this;
}

Command& Command::number(const std::string& name, const std::string& meta, double& value, double lo, double hi,
                         const std::string& help)
{
  const std::string option = "--" + name;
  app_->add_option_function<std::string>(
          option, [option, &value, lo, hi](const std::string& v) { value = parseDouble(option, v, lo, hi); }, help)
      ->type_name(meta);
  return *this;
}

Command& Command::text(const std::string& name, const std::string& meta, std::optional<std::string>& value,
                       const std::string& help)
{
  app_->add_option_function<std::string>(
          "--" + name, [&value](const std::string& v) { value = v; }, help)
      ->type_name(meta);
  return *this;
}

Command& Command::flag(const std::string& name, bool& value, const std::string& help)
{
  // A flag given twice is refused as an option given twice is: the second says nothing.
  app_->add_flag("--" + name, value, help)->disable_flag_override()->multi_option_policy(CLI::MultiOptionPolicy::Throw);
  return *this;
}

Command& Command::needs(const std::string& name, const std::string& other)
{
  app_->get_option("--" + name)->needs("--" + other);
  return *this;
}

Command& Command::excludes(const std::string& name, const std::string& other)
{
  app_->get_option("--" + name)->excludes("--" + other);
  return *this;
}

Command& Command::positional(const std::string& meta, std::vector<std::string>& values, const std::string& help)
{
  app_->add_option(meta, values, help)->type_name("");
  return *this;
}

Command Command::subcommand(const std::string& name, const std::string& description)
{
  CLI::App* sub = app_->add_subcommand(name, description);
  sub->allow_extras();
  return Command(sub);
}

bool Command::chosen() const
{
  return app_->parsed();
}

CommandLine::CommandLine(const std::string& tool, const std::string& description, const std::string& footer)
  : app_(std::make_unique<CLI::App>(description, tool)), root_(app_.get())
{
  app_->footer(footer);
  // Unknown options and arguments are reported below, in the tools' words.
  app_->allow_extras();
  // One subcommand a run: "pack plan FILE" is pack with two inputs, not pack and plan.
  app_->require_subcommand(0, 1);
  auto formatter = std::make_shared<Formatter>();
  formatter->column_width(26);
  app_->formatter(formatter);
}

CommandLine::~CommandLine() = default;

std::string CommandLine::help() const
{
  return app_->help("", CLI::AppFormatMode::All);
}

bool CommandLine::parse(int argc, char** argv)
{
  try
  {
    app_->parse(argc, argv);
  }
  catch (const CLI::CallForHelp&)
  {
    lab::writeStdout(help());
    return false;
  }
  catch (const CLI::ParseError& e)
  {
    rethrow(e);
  }
  if (!noun_.empty() && app_->get_subcommands().empty())
  {
    const auto left = app_->remaining();
    if (left.empty())
      throw UsageError("missing " + noun_ + " (" + choices_ + ")");
    if (left.front().size() > 1 && left.front()[0] == '-')
      throw UsageError("unknown option '" + left.front() + "'");
    throw UsageError("unknown " + noun_ + " '" + left.front() + "' (expected " + choices_ + ")");
  }
  for (const CLI::App* app = app_.get(); app;)
  {
    for (const std::string& a : app->remaining())
    {
      if (a.size() > 1 && a[0] == '-')
        throw UsageError("unknown option '" + a + "'" + (app == app_.get() ? "" : " for " + app->get_name()));
      throw UsageError("unexpected argument '" + a + "'");
    }
    const auto subs = app->get_subcommands();
    app = subs.empty() ? nullptr : subs.front();
  }
  return true;
}

std::string format(const char* fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  va_list again;
  va_copy(again, ap);
  const int n = std::vsnprintf(nullptr, 0, fmt, ap);
  va_end(ap);
  std::string out(n > 0 ? static_cast<size_t>(n) : 0, '\0');
  if (n > 0)
    std::vsnprintf(out.data(), out.size() + 1, fmt, again);
  va_end(again);
  return out;
}

}  // namespace cli
}  // namespace lm_nav
