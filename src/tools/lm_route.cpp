// lm_route: inspect routes without ROS (pack raw triples, print plans, packing statistics, the
// compact binary format and what a route costs on the wire).
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cli.h"
#include "lm_nav/core/follower.h"
#include "lm_nav/core/route_codec.h"
#include "lm_nav/lab/route_io.h"

namespace
{
const char* kDescription =
    R"(Inspects routes without ROS: packs raw triples into sighting records, prints the follower's
plans, packing statistics, the compact binary format and what a route costs on the wire.)";

const char* kHelp = R"(Input is FILE, or standard input when FILE is '-' or missing. Blank lines and lines starting
with '#' are ignored; fields are comma-separated and trimmed.

Raw triples (pack, stats): one sighting of one landmark per line
  step,direction,colour                 e.g. 7,R,green
  step       a non-negative integer; steps must not go backwards
  direction  R FR F FL L  (Table 1: right, front-right, front, front-left, left)
  colour     the landmark's identifier, not empty
  An optional first line 'step,direction,colour' is a header.

Packed records (pack writes them, plan reads them), sorted by last_step:
  first_step,first_dir,last_step,last_dir,colour
  One record per sighting: the step and direction at which the landmark came into view and
  those at which it was last seen. A landmark seen again after a gap starts a new record.

Plans (plan writes them):
  index,colour,behaviour
  index      the position in the plan, from 0
  behaviour  BypassLeft (last seen R or FR), BypassRight (L or FL), MoveTo (F); with
             --paper-sides the paper's Table 2: BypassLeft (R), BypassRight (L), MoveTo (F, FR, FL)
  With --reverse: the homing plan, records in reverse order with the bypass sides swapped.

stats prints 'raw: N', 'packed: M' and 'ratio: X.XX %' (M / N).

stats --wire packs the raw triples and prints, in bytes: the raw triples as CSV lines, the
PackedRoute message as ROS serialises it, the compact format, and a trajectory replay (the
scout's poses, 2 x float32 a step, taking the last step seen as the scout's step count).

The compact binary format (doc/route_format.md): magic "LR", version 1, length, counts, the
target colour, a colour table, 4 bytes a record when steps are less than 128 apart, CRC-32.
  encode   reads packed records (as plan does) and writes the binary to standard output; it
           refuses to write to a terminal. --target COLOUR sets the route's target colour.
  decode   reads the binary and writes packed records, preceded by '# target: COLOUR' when
           the route has a target. decode of encode gives the records back unchanged.
  Limits: 100000 records, 4096 colours, colours of 1 to 255 bytes from '!'..'~' without ',',
  steps up to 2147483647, 16 MiB of input. Damaged input is refused with one message:
  bad magic, unknown version N, truncated at byte N, bad CRC, or what else is wrong.

Exit status: 0 ok; 2 bad arguments or bad input, with one message 'line N: what is wrong' on
standard error (decode: 'FILE: what is wrong') and nothing on standard output; 2 also when
standard output cannot be written (a full disk), with a message.
)";

int usage(const std::string& problem)
{
  std::cerr << "lm_route: " << problem << "\n(see lm_route --help)\n";
  return 2;
}

std::string inputName(const std::string& file)
{
  return file == "-" ? "standard input" : file;
}

/// Reads the whole of `file` (or standard input) as bytes, refusing more than the format's limit
/// before reading it all.
bool readBytes(const std::string& file, std::vector<uint8_t>& out, std::string& problem)
{
  FILE* f = file == "-" ? stdin : std::fopen(file.c_str(), "rb");
  if (!f)
  {
    problem = file + ": cannot open the file";
    return false;
  }
  uint8_t buf[65536];
  size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof(buf), f)) > 0)
  {
    if (out.size() + n > lm_nav::core::kRouteMaxBytes)
    {
      problem = inputName(file) + ": more than the limit of " + std::to_string(lm_nav::core::kRouteMaxBytes) + " bytes";
      break;
    }
    out.insert(out.end(), buf, buf + n);
  }
  if (problem.empty() && std::ferror(f))
    problem = "lm_route: read error on " + inputName(file);
  if (f != stdin)
    std::fclose(f);
  return problem.empty();
}

/// Writes everything to standard output; false (with a message) when any byte could not be written.
bool writeOut(const void* data, size_t size)
{
  if ((size > 0 && std::fwrite(data, 1, size, stdout) != size) || std::fflush(stdout) != 0)
  {
    std::cerr << "lm_route: write error on standard output: " << std::strerror(errno) << "\n";
    return false;
  }
  return true;
}

int encode(std::istream& in, const std::string& target)
{
  if (isatty(STDOUT_FILENO))
  {
    std::cerr << "lm_route: refusing to write binary to a terminal (redirect standard output to a file)\n";
    return 2;
  }
  std::vector<uint8_t> bytes;
  try
  {
    bytes = lm_nav::core::encodeRoute(lm_nav::core::PackedRoute(lm_nav::lab::readRecords(in), target));
  }
  catch (const std::runtime_error& e)  // RouteFormatError, RouteCodecError
  {
    std::cerr << e.what() << "\n";
    return 2;
  }
  return writeOut(bytes.data(), bytes.size()) ? 0 : 2;
}

int decode(const std::string& file)
{
  std::vector<uint8_t> bytes;
  std::string problem;
  if (!readBytes(file, bytes, problem))
  {
    std::cerr << problem << "\n";
    return 2;
  }
  std::ostringstream out;
  try
  {
    const lm_nav::core::PackedRoute route = lm_nav::core::decodeRoute(bytes);
    if (!route.targetColour().empty())
      out << "# target: " << route.targetColour() << '\n';
    lm_nav::lab::writeRecords(out, route.records());
  }
  catch (const lm_nav::core::RouteCodecError& e)
  {
    std::cerr << inputName(file) << ": " << e.what() << "\n";
    return 2;
  }
  const std::string text = out.str();
  return writeOut(text.data(), text.size()) ? 0 : 2;
}

std::string perRecord(size_t bytes, size_t records)
{
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.1f", records ? static_cast<double>(bytes) / records : 0.0);
  return buf;
}

int wireStats(std::istream& in, std::ostream& out)
{
  std::vector<lm_nav::core::RawTriple> raw;
  lm_nav::core::WireCost w;
  try
  {
    raw = lm_nav::lab::readRawTriples(in);
    w = lm_nav::core::wireCost(lm_nav::core::pack(raw), raw, raw.empty() ? 0 : raw.back().step);
  }
  catch (const std::runtime_error& e)
  {
    std::cerr << e.what() << "\n";
    return 2;
  }
  out << "records: " << w.records << "\nraw triples: " << w.raw_points << "\nscout steps: " << w.scout_steps
      << "\nraw CSV: " << w.raw_csv << " bytes\nPackedRoute message: " << w.packed_message << " bytes ("
      << perRecord(w.packed_message, w.records) << " a record)\ncompact: " << w.compact << " bytes ("
      << perRecord(w.compact, w.records) << " a record)\ntrajectory replay: " << w.trajectory << " bytes\n";
  return 0;
}

/// pack, streaming: finished records go to an anonymous temporary file as they come, and reach
/// standard output only once the whole input has been read and found good. Memory follows the
/// landmarks in view at once, whatever the route's length.
int packStreaming(std::istream& in, const std::string& file)
{
  std::unique_ptr<FILE, int (*)(FILE*)> spool(std::tmpfile(), &std::fclose);
  if (!spool)
  {
    std::cerr << "lm_route: cannot create a temporary file for the output: " << std::strerror(errno) << "\n";
    return 2;
  }
  std::string chunk = std::string(lm_nav::lab::kRecordHeader) + "\n";
  bool spooled = true;
  auto flush = [&]()
  {
    spooled = spooled && std::fwrite(chunk.data(), 1, chunk.size(), spool.get()) == chunk.size();
    chunk.clear();
  };
  lm_nav::core::StreamingRoutePacker packer(
      [&](const lm_nav::core::RouteRecord& r)
      {
        lm_nav::lab::appendRecord(chunk, r);
        if (chunk.size() >= (1u << 16))
          flush();
      });
  try
  {
    lm_nav::lab::readRawTriples(in, [&](const lm_nav::core::RawTriple& t) { packer.add(t); });
  }
  catch (const lm_nav::lab::RouteFormatError& e)
  {
    std::cerr << e.what() << "\n";
    return 2;
  }
  if (in.bad())
  {
    std::cerr << "lm_route: read error on " << inputName(file) << "\n";
    return 2;
  }
  packer.finish();
  flush();
  if (!spooled || std::fflush(spool.get()) != 0 || std::fseek(spool.get(), 0, SEEK_SET) != 0)
  {
    std::cerr << "lm_route: cannot write the temporary output file: " << std::strerror(errno) << "\n";
    return 2;
  }
  std::vector<char> buf(1 << 16);
  size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), spool.get())) > 0)
  {
    if (!writeOut(buf.data(), n))
      return 2;
  }
  if (std::ferror(spool.get()))
  {
    std::cerr << "lm_route: cannot read back the temporary output file\n";
    return 2;
  }
  return 0;
}

/// Only the counts are needed: nothing is kept of the records.
void countStats(std::istream& in, std::ostream& out)
{
  lm_nav::core::StreamingRoutePacker packer([](const lm_nav::core::RouteRecord&) {});
  lm_nav::lab::readRawTriples(in, [&](const lm_nav::core::RawTriple& t) { packer.add(t); });
  const size_t raw = packer.rawCount();
  const size_t packed = packer.recordCount();
  char ratio[64];
  std::snprintf(ratio, sizeof(ratio), "%.2f", raw ? 100.0 * packed / raw : 0.0);
  out << "raw: " << raw << "\npacked: " << packed << "\nratio: " << ratio << " %\n";
}

/// stats (with --wire or not) and plan: the output is built in memory and written only once the
/// whole input has been read, so bad input prints nothing on stdout.
int statsOrPlan(std::istream& in, const std::string& file, bool stats, bool wire, bool reverse, bool paper_sides)
{
  std::ostringstream out;
  try
  {
    if (wire)
    {
      if (wireStats(in, out) != 0)
        return 2;
    }
    else if (stats)
    {
      countStats(in, out);
    }
    else
    {
      const lm_nav::core::PackedRoute route(lm_nav::lab::readRecords(in));
      lm_nav::core::FollowerParams follower;
      follower.side_bypass = !paper_sides;
      lm_nav::lab::writePlan(out, lm_nav::core::followerPlan(route, follower, reverse));
    }
  }
  catch (const lm_nav::lab::RouteFormatError& e)
  {
    std::cerr << e.what() << "\n";
    return 2;
  }
  if (in.bad())
  {
    std::cerr << "lm_route: read error on " << (file == "-" ? "standard input" : file) << "\n";
    return 2;
  }
  const std::string text = out.str();
  return writeOut(text.data(), text.size()) ? 0 : 2;
}

}  // namespace

int run(int argc, char** argv)
{
  lm_nav::cli::CommandLine cl("lm_route", kDescription, kHelp);
  bool reverse = false;
  bool paper_sides = false;
  bool wire = false;
  std::optional<std::string> target_opt;
  std::vector<std::string> inputs;
  const std::string input_help = "the input, standard input when '-' or missing";
  lm_nav::cli::Command pack = cl.root().subcommand("pack", "pack raw triples into sighting records");
  lm_nav::cli::Command plan = cl.root().subcommand("plan", "the follower's plan of packed records");
  lm_nav::cli::Command stats = cl.root().subcommand("stats", "raw count, packed count and their ratio");
  lm_nav::cli::Command encode_cmd = cl.root().subcommand("encode", "packed records to the compact binary format");
  lm_nav::cli::Command decode_cmd = cl.root().subcommand("decode", "the compact binary format back to packed records");
  pack.positional("FILE", inputs, input_help);
  plan.flag("reverse", reverse, "the homing plan")
      .flag("paper-sides", paper_sides, "FL and FR are MoveTo, as the paper's Table 2 (side_bypass=no)")
      .positional("FILE", inputs, input_help);
  stats.flag("wire", wire, "what the route packed from raw triples costs on the wire")
      .positional("FILE", inputs, input_help);
  encode_cmd.text("target", "COLOUR", target_opt, "the route's target colour").positional("FILE", inputs, input_help);
  decode_cmd.positional("FILE", inputs, input_help);
  cl.requireSubcommand("subcommand", "pack, plan, stats, encode or decode");
  try
  {
    if (!cl.parse(argc, argv))
      return 0;
  }
  catch (const lm_nav::cli::UsageError& e)
  {
    return usage(e.what());
  }
  if (inputs.size() > 1)
    return usage("more than one input file");
  const std::string file = inputs.empty() ? "-" : inputs.front();
  const std::string target = target_opt.value_or("");
  const std::string cmd = pack.chosen()         ? "pack"
                          : plan.chosen()       ? "plan"
                          : stats.chosen()      ? "stats"
                          : encode_cmd.chosen() ? "encode"
                                                : "decode";
  if (cmd == "decode")
    return decode(file);

  std::ifstream fin;
  if (file != "-")
  {
    fin.open(file);
    if (!fin)
      return usage(file + ": cannot open the file");
  }
  std::istream& in = file == "-" ? std::cin : fin;
  if (cmd == "encode")
    return encode(in, target);
  if (cmd == "pack")
    return packStreaming(in, file);

  return statsOrPlan(in, file, cmd == "stats", wire, reverse, paper_sides);
}

int main(int argc, char** argv)
{
  try
  {
    return run(argc, argv);
  }
  catch (const std::exception& e)  // out of memory, or what else the checks above did not foresee
  {
    std::cerr << "lm_route: " << e.what() << "\n";
    return 2;
  }
}
