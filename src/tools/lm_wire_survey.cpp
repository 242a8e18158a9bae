// lm_wire_survey: what the scout's routes cost on the wire, per kind of world and route class, over
// seeded scout runs on the experiment's worlds (the same seeds give the same worlds and routes as
// lm_experiment). Prints figures; asserts nothing.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "cli.h"
#include "lm_nav/core/mission_run.h"
#include "lm_nav/core/param_text.h"
#include "lm_nav/core/route_codec.h"
#include "lm_nav/core/streams.h"
#include "lm_nav/lab/experiment.h"
#include "lm_nav/lab/generator.h"
#include "lm_nav/lab/limits.h"
#include "lm_nav/lab/lossy_link.h"
#include "lm_nav/lab/output_files.h"
#include "lm_nav/lab/trial.h"

namespace
{
const char* kDescription =
    R"(Runs N seeded scouts (default 500, seeds S.., default 1) on each kind of generated world of the
paper's experiment (bounded and torus alternating, as lm_experiment), and prints per kind and route
class what the routes of the scouts that found the target cost on the wire, in bytes:
  records         records a route, mean and max
  compact         the compact binary format (doc/route_format.md), a route and a record
  records only    the compact format's record section alone (no header, no colour table), a record
  message         the PackedRoute message as ROS serialises it, a route and a record
  raw CSV         the raw triples as step,direction,colour lines, a route
  trajectory      a trajectory replay: the scout's poses, 2 x float32 a step, a route
With --loss, each route is then handed over a link that loses or damages that share of sendings
each way (lab/lossy_link.h: frames of --frame-payload bytes, each sent until acknowledged, up to
--max-tries times, a CRC-32 a frame and the route format's own), all kinds together, per share:
  delivered       routes the receiver took; given up: routes whose sender stopped on a frame
  sendings        data frames sent a route, resendings included, and their bytes on the air
  damaged         frames that arrived damaged, and how many of them a CRC refused
  wrong           routes taken that differ from the route sent (the goal: none))";

const char* kFooter = R"(Limits: --trials 1..100000, --max-ticks 1..1000000, seeds below 2^64, --loss at most 16 shares
each in [0, 1], --frame-payload 1..65535, --max-tries 1..1000.
Exit status: 0 ok, 2 bad arguments or standard output cannot be written (nothing is printed
before the survey is done).
)";

struct Tally
{
  size_t routes = 0;
  double records = 0, compact = 0, message = 0, raw = 0, trajectory = 0;
  double per_record_compact = 0, per_record_message = 0;
  size_t max_records = 0, max_compact = 0, max_message = 0;
  double max_per_record_compact = 0, max_per_record_message = 0;
  double per_record_only = 0, max_per_record_only = 0;
  size_t with_records = 0;

  /// `overhead`: the compact bytes that are not records (header, colour table, CRC).
  void add(const lm_nav::core::WireCost& w, size_t overhead)
  {
    ++routes;
    records += w.records;
    compact += w.compact;
    message += w.packed_message;
    raw += w.raw_csv;
    trajectory += w.trajectory;
    max_records = std::max(max_records, w.records);
    max_compact = std::max(max_compact, w.compact);
    max_message = std::max(max_message, w.packed_message);
    if (w.records == 0)
      return;
    ++with_records;
    const double c = static_cast<double>(w.compact) / w.records, m = static_cast<double>(w.packed_message) / w.records;
    const double only = static_cast<double>(w.compact - overhead) / w.records;
    per_record_compact += c;
    per_record_message += m;
    per_record_only += only;
    max_per_record_only = std::max(max_per_record_only, only);
    max_per_record_compact = std::max(max_per_record_compact, c);
    max_per_record_message = std::max(max_per_record_message, m);
  }
};

size_t varintBytes(size_t v)
{
  size_t n = 1;
  for (; v >= 0x80; v >>= 7)
    ++n;
  return n;
}

/// The bytes of the route's compact form that are not records: header, colour table and CRC
/// (doc/route_format.md).
size_t compactOverhead(const lm_nav::core::PackedRoute& route, size_t compact)
{
  std::set<std::string> colours;
  size_t table = 0;
  for (const lm_nav::core::RouteRecord& r : route.records())
  {
    if (colours.insert(r.colour).second)
      table += varintBytes(r.colour.size()) + r.colour.size();
  }
  const std::string& target = route.targetColour();
  return 3 + varintBytes(compact) + varintBytes(route.size()) + varintBytes(colours.size()) +
         varintBytes(target.size()) + target.size() + table + 4;
}

void printRow(std::string& out, const std::string& kind, const std::string& cls, const Tally& t)
{
  const double n = t.routes ? static_cast<double>(t.routes) : 1.0, k = t.with_records ? t.with_records : 1.0;
  out += lm_nav::cli::format(
      "%-36s %-6s %6zu %7.1f %5zu | %7.1f %5zu %5.2f %5.2f | %5.2f %5.2f | %7.1f %5zu %5.1f %5.1f | %7.0f | "
      "%7.0f\n",
      kind.c_str(), cls.c_str(), t.routes, t.records / n, t.max_records, t.compact / n, t.max_compact,
      t.per_record_compact / k, t.max_per_record_compact, t.per_record_only / k, t.max_per_record_only, t.message / n,
      t.max_message, t.per_record_message / k, t.max_per_record_message, t.raw / n, t.trajectory / n);
}
/// A scout's tick budget: the survey's work grows with it.
constexpr long kMaxTicks = 1000000;
constexpr size_t kMaxLossShares = 16;

/// "--loss 0,0.1,0.3": each share a number in [0, 1], at most kMaxLossShares, none twice.
std::vector<double> parseShares(const std::string& text)
{
  std::vector<double> out;
  for (const std::string& item : lm_nav::core::splitList(text))
  {
    const auto v = lm_nav::core::parseNumber(item);
    if (!v || *v < 0.0 || *v > 1.0)
      throw lm_nav::cli::UsageError("--loss '" + item + "': expected a share in [0, 1]");
    if (std::find(out.begin(), out.end(), *v) != out.end())
      throw lm_nav::cli::UsageError("--loss " + item + " is given twice");
    out.push_back(*v);
    if (out.size() > kMaxLossShares)
      throw lm_nav::cli::UsageError("--loss: more than " + std::to_string(kMaxLossShares) + " shares");
  }
  return out;
}

/// Every route of the survey handed over the link at each share: the table --loss adds.
std::string linkTable(const std::vector<std::pair<uint64_t, lm_nav::core::PackedRoute>>& routes,
                      const std::vector<double>& shares, const lm_nav::lab::LinkParams& base)
{
  std::string out =
      lm_nav::cli::format("\nhand-over over a lossy link: %zu routes, frames of %zu bytes, up to %d tries a frame\n",
                          routes.size(), base.frame_payload, base.max_tries);
  out += lm_nav::cli::format("%-6s %11s %10s %7s %9s %12s %8s %8s %6s\n", "loss", "delivered %", "given up %", "frames",
                             "sendings", "bytes on air", "damaged", "refused", "wrong");
  for (double share : shares)
  {
    lm_nav::lab::LinkParams p = base;
    p.loss = share;
    size_t delivered = 0, given_up = 0, wrong = 0;
    double frames = 0, sent = 0, bytes = 0, damaged = 0, refused = 0;
    for (const auto& [seed, route] : routes)
    {
      lm_nav::core::Rng rng = lm_nav::core::linkStream(seed);
      const lm_nav::lab::LinkTransfer t = lm_nav::lab::sendRoute(route, p, rng);
      delivered += t.route.has_value();
      given_up += t.given_up;
      wrong += t.route && lm_nav::core::encodeRoute(*t.route) != lm_nav::core::encodeRoute(route);
      frames += t.frames;
      sent += t.sent;
      bytes += static_cast<double>(t.bytes_on_air);
      damaged += t.damaged;
      refused += t.damaged_refused;
    }
    const double n = routes.empty() ? 1.0 : static_cast<double>(routes.size());
    out += lm_nav::cli::format("%-6.2f %11.1f %10.1f %7.2f %9.2f %12.1f %8.0f %8.0f %6zu\n", share,
                               100.0 * static_cast<double>(delivered) / n, 100.0 * static_cast<double>(given_up) / n,
                               frames / n, sent / n, bytes / n, damaged, refused, wrong);
  }
  return out;
}
}  // namespace

int main(int argc, char** argv)
{
  long trials = 500, max_ticks = 1000, frame_payload = 32, max_tries = 10;
  uint64_t first_seed = 1;
  std::optional<std::string> loss_text;
  std::vector<double> shares;
  try
  {
    lm_nav::cli::CommandLine cl("lm_wire_survey", kDescription, kFooter);
    cl.root()
        .integer("trials", "N", trials, 1, lm_nav::lab::kMaxTrials, "scouts per kind of world (default 500)")
        .seed("first-seed", "S", first_seed, "the first seed (default 1)")
        .integer("max-ticks", "T", max_ticks, 1, kMaxTicks, "each scout's tick budget (default 1000)")
        .text("loss", "P,...", loss_text, "also hands every route over a lossy link at each share P (below)")
        .integer("frame-payload", "B", frame_payload, 1, 65535, "route bytes a frame carries (default 32)")
        .integer("max-tries", "N", max_tries, 1, 1000, "sendings of a frame before the sender gives up (default 10)")
        .needs("frame-payload", "loss")
        .needs("max-tries", "loss");
    if (!cl.parse(argc, argv))
      return 0;
    if (loss_text)
      shares = parseShares(*loss_text);
    lm_nav::cli::checkSeedRange("--first-seed", first_seed, "--trials", static_cast<uint64_t>(trials));
  }
  catch (const std::exception& e)
  {
    std::cerr << "lm_wire_survey: " << e.what() << "\n(see lm_wire_survey --help)\n";
    return 2;
  }
  lm_nav::core::TrialParams tp;
  tp.max_ticks = static_cast<int>(max_ticks);
  std::map<std::string, Tally> all_by_class;
  std::vector<std::pair<uint64_t, lm_nav::core::PackedRoute>> routes;  // kept for --loss
  std::string out =
      lm_nav::cli::format("%-36s %-6s %6s %7s %5s | %7s %5s %5s %5s | %5s %5s | %7s %5s %5s %5s | %7s | %7s\n", "kind",
                          "class", "routes", "records", "max", "compact", "max", "/rec", "max", "only", "max",
                          "message", "max", "/rec", "max", "raw CSV", "traj");
  for (const lm_nav::lab::WorldKind& kind : lm_nav::lab::tableKinds())
  {
    std::map<std::string, Tally> by_class;
    for (long i = 0; i < trials; ++i)
    {
      const uint64_t seed = first_seed + static_cast<uint64_t>(i);
      lm_nav::lab::GeneratorParams gp;
      gp.obstacles = kind.obstacles;
      gp.layout = kind.layout;
      gp.topology = seed % 2 == 0 ? lm_nav::core::Topology::Torus : lm_nav::core::Topology::Bounded;
      lm_nav::lab::useSensors(gp, tp.sim.sensors);
      lm_nav::core::Rng rng(seed);
      const lm_nav::core::World world = lm_nav::lab::generateWorld(gp, rng);
      const lm_nav::core::ScoutRun run = lm_nav::core::runScout(world, tp, seed);
      if (!run.found)
        continue;
      const lm_nav::core::WireCost w = lm_nav::core::wireCost(run.packed, run.raw, run.steps);
      const std::string cls = lm_nav::lab::toString(lm_nav::lab::routeClassOf(run.steps));
      const size_t overhead = compactOverhead(run.packed, w.compact);
      for (Tally* t : {&by_class[cls], &by_class["all"], &all_by_class[cls], &all_by_class["all"]})
        t->add(w, overhead);
      if (!shares.empty())
        routes.emplace_back(seed, run.packed);
    }
    for (const char* cls : {"short", "medium", "long", "all"})
      printRow(out, kind.name(), cls, by_class[cls]);
  }
  for (const char* cls : {"short", "medium", "long", "all"})
    printRow(out, "all kinds", cls, all_by_class[cls]);
  if (!shares.empty())
  {
    lm_nav::lab::LinkParams link;
    link.frame_payload = static_cast<size_t>(frame_payload);
    link.max_tries = static_cast<int>(max_tries);
    out += linkTable(routes, shares, link);
  }
  try
  {
    lm_nav::lab::writeStdout(out);
  }
  catch (const std::exception& e)
  {
    std::cerr << "lm_wire_survey: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
