// A foraging colony (issue 25, the paper's "foraging" made whole): scouts and foragers in one
// world with several food sources, sharing routes through a store. A scout random-walks until it
// finds food, takes a unit, goes home by its reversed route and hands the route to the store over
// a lossy link; a forager takes a live route, follows it, takes a unit, comes home by the reversed
// route and delivers it. A forager that finds nothing at the route's end reports the route stale
// once home, and the store retires it. Deterministic in (world, params, colony params, seed).
#ifndef LM_NAV_LAB_COLONY_H
#define LM_NAV_LAB_COLONY_H

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lm_nav/core/route.h"
#include "lm_nav/core/sensors.h"
#include "lm_nav/core/trial_params.h"
#include "lm_nav/core/world.h"
#include "lm_nav/lab/lossy_link.h"

namespace lm_nav
{
namespace lab
{
/// How the colony uses routes.
enum class ColonyStrategy
{
  Shared,   ///< K scouts search, M foragers follow the scouts' routes from one store
  Private,  ///< no sharing: each of the K + M robots searches, then forages with its own routes
  Search,   ///< no memory: every trip of every robot is a fresh search, home by its reversed route
  Oracle    ///< the bound: K + M robots on shortest paths from ground truth, never in each other's way
};
const char* toString(ColonyStrategy s);
std::optional<ColonyStrategy> parseColonyStrategy(const std::string& text);

/// Which live route a forager takes from the store.
enum class RoutePolicy
{
  Newest,    ///< the last stored
  Shortest,  ///< the fewest scout steps (then the newest)
  LeastUsed  ///< the fewest trips taken on it (then the newest)
};
const char* toString(RoutePolicy p);
std::optional<RoutePolicy> parseRoutePolicy(const std::string& text);

/// What a scout of the shared colony does at the nest while the store holds a live route.
enum class ScoutIdle
{
  Rest,    ///< it waits (the issue's colony)
  Search,  ///< it searches again: the store gathers routes to choose from
  Forage   ///< it forages on a stored route, as a forager does
};
const char* toString(ScoutIdle s);
std::optional<ScoutIdle> parseScoutIdle(const std::string& text);
/// The policy or scouts' mode a parameter `key` gives as text; std::invalid_argument naming the
/// key, the text and the choices otherwise.
RoutePolicy routePolicyParam(const std::string& key, const std::string& text);
ScoutIdle scoutIdleParam(const std::string& key, const std::string& text);

/// The most times a finder hands one route over before it gives the route up (one a tick).
constexpr int kMaxHandOvers = 100;

/// The most robots (scouts and foragers) of one colony, and its longest run.
constexpr int kMaxColonyRobots = 256;
constexpr int kMaxColonyTicks = 1000000;

struct ColonyParams
{
  int scouts = 2;    ///< K
  int foragers = 8;  ///< M
  int ticks = 5000;  ///< the run's length
  RoutePolicy policy = RoutePolicy::Newest;
  /// Shared: what a scout at the nest does while the store holds a live route (with none left it
  /// searches again).
  ScoutIdle scouts_idle = ScoutIdle::Rest;
  /// A forager's outbound budget: budget_factor x the route's scout steps + budget_margin actions,
  /// at most the trial's max_ticks (it gives up sooner on a route whose food is gone).
  double budget_factor = 2.0;
  int budget_margin = 50;
  /// A forager that reached food in fewer steps than its route's scout records its own way out as
  /// a route and stores it (as a scout does): routes get shorter with use. Off: the scouts' alone.
  bool refine = true;
  LinkParams link;  ///< the robots' link to the store (Shared only)
  /// Data frames (each with its acknowledgement) the link carries a tick, 0..1000: a transfer
  /// of S sendings keeps its scout at the nest ceil(S / link_rate) ticks, the route reaching the
  /// store at the last. 0 (the default): a transfer takes no time beyond its tick.
  int link_rate = 0;
  /// Throws std::invalid_argument naming the parameter and its value.
  void validate() const;
};

/// What a colony run did.
struct ColonyResult
{
  int robots = 0;
  int ticks = 0;
  std::vector<int> delivery_ticks;   ///< the tick of every unit delivered at the nest, in order
  std::vector<int> delivery_robots;  ///< who brought each (robots are numbered scouts first)
  int scout_trips = 0;               ///< searches started
  int forage_trips = 0;              ///< trips started on a stored route
  int failed_trips = 0;              ///< trips that came home with no food
  int lost = 0;                      ///< robots that never came home (they stay where they stopped)
  int door_waits = 0;                ///< robot ticks a trip waited for the nest's cell to clear
  int64_t scout_trip_ticks = 0;      ///< summed over the searches that came home
  int64_t forage_trip_ticks = 0;     ///< summed over the foraging trips that came home
  int scout_trips_home = 0;
  int forage_trips_home = 0;
  std::vector<int> idle_ticks;  ///< per robot: ticks at the nest with nothing to do
  // The store.
  int routes_stored = 0;
  int routes_retired = 0;
  int stale_retired = 0;         ///< retired after their source ran out
  int false_stale = 0;           ///< retired while their source still held food
  int64_t stale_life_ticks = 0;  ///< summed over stale_retired: from the source's last unit to retirement
  int stale_at_end = 0;          ///< still live at the end, their source empty
  // The link (Shared).
  int64_t link_transfers = 0;
  int64_t link_delivered = 0;
  int64_t link_frames_sent = 0;
  int64_t link_damaged = 0;
  int64_t link_damaged_refused = 0;
  int routes_given_up = 0;      ///< found routes dropped after kMaxHandOvers transfers or that no frame can carry
  int corrupt_followed = 0;     ///< routes followed that were not the route sent: counted, always 0
  int store_waits = 0;          ///< robot ticks a forager waited for the medium to give its route
  int64_t link_busy_ticks = 0;  ///< robot ticks a scout spent at the nest on a transfer (link_rate)

  int delivered() const
  {
    return static_cast<int>(delivery_ticks.size());
  }
  /// Units delivered per 1000 ticks.
  double throughput() const;
  /// The tick of the first delivery, or -1.
  int firstDelivery() const
  {
    return delivery_ticks.empty() ? -1 : delivery_ticks.front();
  }
  /// Units delivered by tick `t` (inclusive).
  int deliveredBy(int t) const;
  /// Share of robot ticks at the nest with nothing to do.
  double idleShare() const;
};

/// Where the shared colony keeps its routes' content. Headless, the colony's own memory; through
/// ROS, lm_route_store's services. The colony keeps the store's index itself (which routes are
/// live, their steps and uses): a forager fetches the route it follows by its id.
class RouteMedium
{
public:
  virtual ~RouteMedium() = default;
  /// Keeps `route` under `id`; true once it is kept (on disk, for the ROS store). A route not
  /// kept is handed over again at the next tick.
  virtual bool keep(const std::string& id, const core::PackedRoute& route) = 0;
  /// The route kept under `id`, or nothing when it cannot be had now (the forager waits a tick).
  virtual std::optional<core::PackedRoute> fetch(const std::string& id) = 0;
};

/// One colony run tick by tick, as runColony() runs it to the end (the oracle is not run: it is
/// computed). Throws std::invalid_argument as runColony() does.
class Colony
{
public:
  /// `medium` (optional, not owned) keeps the shared colony's routes; without it, the colony's
  /// own memory.
  Colony(const core::World& world, const core::TrialParams& params, const ColonyParams& cp, ColonyStrategy strategy,
         uint64_t seed, RouteMedium* medium = nullptr);
  ~Colony();
  Colony(const Colony&) = delete;
  Colony& operator=(const Colony&) = delete;
  /// Runs the next tick; false once every tick has run.
  bool step();
  int tick() const;  ///< ticks run
  int robots() const;
  /// Ground truth, for tf and drawing only: robot i's pose, and whether it is out of the nest.
  const core::Pose& pose(int i) const;
  bool out(int i) const;
  /// Ground truth, for drawing only: the world as it is now (its sources' food left).
  const core::World& world() const;
  /// The figures so far (stale_at_end once the last tick has run).
  const ColonyResult& result() const;
  /// The figures, once every tick has run (std::logic_error before).
  ColonyResult take();

private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

/// Runs the colony on `world` (which must hold food sources) for cp.ticks ticks. `params` are the
/// robots' (their sensing, behaviours, budgets); homing is always on. Throws std::invalid_argument
/// for bad parameters or a world without food.
ColonyResult runColony(const core::World& world, const core::TrialParams& params, const ColonyParams& cp,
                       ColonyStrategy strategy, uint64_t seed);

}  // namespace lab
}  // namespace lm_nav

#endif  // LM_NAV_LAB_COLONY_H
