// lm_route: inspect routes without ROS (pack raw triples, print plans, packing statistics).
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "lm_nav/lab/route_io.h"

namespace
{
const char* kHelp = R"(usage:
  lm_route pack [FILE|-]             pack raw triples into sighting records
  lm_route plan [--reverse] [FILE|-] the follower's plan of packed records (--reverse: homing)
  lm_route stats [FILE|-]            raw count, packed count and their ratio
  lm_route --help

Input is FILE, or standard input when FILE is '-' or missing. Blank lines and lines starting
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
  behaviour  BypassLeft (last seen R), BypassRight (last seen L), MoveTo (F, FR, FL)
  With --reverse: the homing plan, records in reverse order with the bypass sides swapped.

stats prints 'raw: N', 'packed: M' and 'ratio: X.XX %' (M / N).

Exit status: 0 ok; 2 bad arguments or bad input, with one message 'line N: what is wrong' on
standard error and nothing on standard output.
)";

int usage(const std::string& problem)
{
  std::cerr << "lm_route: " << problem << "\n(see lm_route --help)\n";
  return 2;
}
}  // namespace

int main(int argc, char** argv)
{
  std::ios::sync_with_stdio(false);
  if (argc < 2)
    return usage("missing subcommand (pack, plan or stats)");
  const std::string cmd = argv[1];
  if (cmd == "--help" || cmd == "-h" || cmd == "help")
  {
    std::cout << kHelp;
    return 0;
  }
  bool reverse = false;
  std::string file = "-";
  int files = 0;
  for (int i = 2; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h")
    {
      std::cout << kHelp;
      return 0;
    }
    if (a == "--reverse" && cmd == "plan")
      reverse = true;
    else if (a.size() > 1 && a[0] == '-')
      return usage("unknown option '" + a + "' for " + cmd);
    else if (++files > 1)
      return usage("more than one input file");
    else
      file = a;
  }
  if (cmd != "pack" && cmd != "plan" && cmd != "stats")
    return usage("unknown subcommand '" + cmd + "' (expected pack, plan or stats)");

  std::ifstream fin;
  if (file != "-")
  {
    fin.open(file);
    if (!fin)
      return usage(file + ": cannot open the file");
  }
  std::istream& in = file == "-" ? std::cin : fin;

  // Output is built in memory and written only once the whole input has been read, so bad input
  // prints nothing on stdout.
  std::ostringstream out;
  try
  {
    if (cmd == "pack" || cmd == "stats")
    {
      lm_nav::core::RoutePacker packer;
      lm_nav::core::readRawTriples(in, [&](const lm_nav::core::RawTriple& t) { packer.add(t); });
      if (cmd == "pack")
      {
        lm_nav::core::writeRecords(out, packer.packed().records());
      }
      else
      {
        const size_t raw = packer.rawCount();
        const size_t packed = packer.records().size();
        char ratio[64];
        std::snprintf(ratio, sizeof(ratio), "%.2f", raw ? 100.0 * packed / raw : 0.0);
        out << "raw: " << raw << "\npacked: " << packed << "\nratio: " << ratio << " %\n";
      }
    }
    else
    {
      const lm_nav::core::PackedRoute route(lm_nav::core::readRecords(in));
      lm_nav::core::writePlan(out, reverse ? route.reversedPlan() : route.plan());
    }
  }
  catch (const lm_nav::core::RouteFormatError& e)
  {
    std::cerr << e.what() << "\n";
    return 2;
  }
  if (in.bad())
  {
    std::cerr << "lm_route: read error on " << (file == "-" ? "standard input" : file) << "\n";
    return 2;
  }
  std::cout << out.str();
  return std::cout.good() ? 0 : 1;
}
