#include "lm_nav/lab/colony.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <queue>
#include <stdexcept>
#include <utility>

#include "lm_nav/core/follower.h"
#include "lm_nav/core/mission.h"
#include "lm_nav/core/param_text.h"
#include "lm_nav/core/route_codec.h"
#include "lm_nav/core/simulator.h"
#include "lm_nav/core/streams.h"
#include "lm_nav/lab/shortest_path.h"

namespace lm_nav
{
namespace lab
{
using namespace core;

namespace
{
const std::vector<std::pair<ColonyStrategy, const char*>> kStrategyNames = {{ColonyStrategy::Shared, "shared"},
                                                                            {ColonyStrategy::Private, "private"},
                                                                            {ColonyStrategy::Search, "search"},
                                                                            {ColonyStrategy::Oracle, "oracle"}};
const std::vector<std::pair<ScoutIdle, const char*>> kScoutIdleNames = {
    {ScoutIdle::Rest, "rest"}, {ScoutIdle::Search, "search"}, {ScoutIdle::Forage, "forage"}};
const std::vector<std::pair<RoutePolicy, const char*>> kPolicyNames = {
    {RoutePolicy::Newest, "newest"}, {RoutePolicy::Shortest, "shortest"}, {RoutePolicy::LeastUsed, "least_used"}};

template <typename E>
const char* nameOf(const std::vector<std::pair<E, const char*>>& names, E e)
{
  for (const auto& n : names)
  {
    if (n.first == e)
      return n.second;
  }
  return "?";
}

template <typename E>
std::optional<E> parseName(const std::vector<std::pair<E, const char*>>& names, const std::string& text)
{
  for (const auto& n : names)
  {
    if (text == n.second)
      return n.first;
  }
  return std::nullopt;
}

/// A route in the store, with what the store knows of it and what the report is told.
struct StoredRoute
{
  std::string id;     ///< its name in the medium
  PackedRoute route;  ///< what was handed over (the medium's copy is what a forager follows)
  int steps = 0;      ///< the scout's outbound steps
  int source = 0;     ///< the source the scout took food from (ground truth, for the report only)
  int stored_tick = 0;
  int uses = 0;
  bool live = true;
};

/// The routes one store holds (the colony's, or one robot's own).
class RouteStore
{
public:
  /// An identical route is live (a sender that lost the acknowledgements sends the same route
  /// again): the store does not take it twice.
  bool holdsLive(const PackedRoute& route) const
  {
    return std::any_of(routes_.begin(), routes_.end(),
                       [&](const StoredRoute& s) { return s.live && s.route == route; });
  }
  void add(StoredRoute r)
  {
    routes_.push_back(std::move(r));
  }
  /// The live route `policy` picks, or -1.
  int pick(RoutePolicy policy) const
  {
    int best = -1;
    for (size_t i = 0; i < routes_.size(); ++i)
    {
      const StoredRoute& r = routes_[i];
      if (!r.live)
        continue;
      if (best < 0 || better(policy, r, routes_[static_cast<size_t>(best)]))
        best = static_cast<int>(i);
    }
    return best;
  }
  bool anyLive() const
  {
    return std::any_of(routes_.begin(), routes_.end(), [](const StoredRoute& r) { return r.live; });
  }
  StoredRoute& at(int i)
  {
    return routes_.at(static_cast<size_t>(i));
  }
  const std::vector<StoredRoute>& routes() const
  {
    return routes_;
  }

private:
  /// `a` is preferred to `b` (a later route is newer: ties go to it).
  static bool better(RoutePolicy policy, const StoredRoute& a, const StoredRoute& b)
  {
    switch (policy)
    {
      case RoutePolicy::Shortest:
        return a.steps <= b.steps;
      case RoutePolicy::LeastUsed:
        return a.uses <= b.uses;
      case RoutePolicy::Newest:
        break;
    }
    return a.stored_tick >= b.stored_tick;
  }
  std::vector<StoredRoute> routes_;
};

enum class Phase
{
  Nest,  ///< inside the nest: in nobody's way
  Out,
  Lost  ///< stopped out in the world for good (still in the way)
};

struct ColonyRobot
{
  int id = 0;
  bool scout = false;  ///< Shared: one of the K scouts
  Phase phase = Phase::Nest;
  std::unique_ptr<Mission> mission;
  bool search_trip = false;         ///< the trip is a search (else it follows a stored route)
  const Scout* searcher = nullptr;  ///< the trip's scout, while its mission lasts
  int route = -1;                   ///< the stored route followed, on a foraging trip
  bool fallback = false;            ///< the trip gave up and the robot is making for home
  bool report_stale = false;        ///< the route's end held no food: say so at home
  bool carrying = false;
  int source = -1;      ///< the source the food came from
  int found_steps = 0;  ///< a search's outbound steps
  uint32_t trips = 0;
  uint64_t trip_seed = 0;
  int trip_start = 0;                   ///< the tick the trip left the nest
  std::optional<PackedRoute> to_store;  ///< a route found and not yet taken by the store
  int hand_overs = 0;                   ///< transfers of to_store so far
  /// A transfer on the air (link_rate): what the store will have taken, once link_done is reached.
  std::optional<LinkTransfer> in_flight;
  int link_done = 0;
  RoutePacker own;                    ///< a forager's own route on the way out (refine)
  bool searched = false;              ///< the way out had a searching tick
  std::vector<PlanStep> homing_plan;  ///< a forager's way home: its route reversed
};

}  // namespace

class Colony::Impl
{
public:
  Impl(const World& world, const TrialParams& params, const ColonyParams& cp, ColonyStrategy strategy, uint64_t seed,
       RouteMedium* medium)
    : world_(world),
      params_(params),
      cp_(cp),
      strategy_(strategy),
      seed_(seed),
      sim_(world_, params.sim, colonyWorldStream(seed)),
      link_(linkStream(seed)),
      medium_(medium),
      goals_{world_.sources().front().colour, world_.home().nest_colour}
  {
    params_.homing = true;
    const int robots = cp.scouts + cp.foragers;
    stores_.resize(strategy == ColonyStrategy::Private ? static_cast<size_t>(robots) : 1);
    const Pose home = poseAt(world_.home().cell, world_.home().heading_deg);
    for (int i = 0; i < robots; ++i)
    {
      ColonyRobot r;
      r.id = sim_.addRobot(home);
      r.scout = i < cp.scouts;
      robots_.push_back(std::move(r));
    }
    result_.robots = robots;
    result_.ticks = cp.ticks;
    result_.idle_ticks.assign(static_cast<size_t>(robots), 0);
    empty_tick_.assign(world_.sources().size(), -1);
  }

  bool step()
  {
    if (tick_ >= cp_.ticks || taken_)
      return false;
    const int t = ++tick_;
    for (ColonyRobot& r : robots_)
    {
      if (r.phase == Phase::Nest)
        atNest(r, t);
      else if (r.phase == Phase::Out)
        stepOut(r, t);
    }
    sim_.advance();
    if (tick_ == cp_.ticks)
    {
      for (const RouteStore& store : stores_)
      {
        for (const StoredRoute& s : store.routes())
          result_.stale_at_end += s.live && world_.sources()[static_cast<size_t>(s.source)].amount == 0 ? 1 : 0;
      }
    }
    return true;
  }

private:
  RouteStore& storeOf(const ColonyRobot& r)
  {
    return stores_[strategy_ == ColonyStrategy::Private ? static_cast<size_t>(r.id) : 0];
  }

  /// Another robot out stands on the nest's cell. A robot lost there does not count: the nest has
  /// its way out past it (else one lost robot would shut the colony in for good).
  bool doorTaken(const ColonyRobot& self) const
  {
    const Cell door = world_.home().cell;
    for (const ColonyRobot& o : robots_)
    {
      if (o.id == self.id || o.phase != Phase::Out)
        continue;
      const Pose& p = sim_.pose(o.id);
      const auto c = world_.wrap(World::cellOf(p.x, p.y));
      if (c && *c == door)
        return true;
    }
    return false;
  }

  bool anyForagerLeft() const
  {
    return std::any_of(robots_.begin(), robots_.end(),
                       [](const ColonyRobot& o) { return !o.scout && o.phase != Phase::Lost; });
  }

  /// The cells of the robots out in the world but `self`.
  std::vector<Cell> othersCells(const ColonyRobot& self) const
  {
    std::vector<Cell> cells;
    for (const ColonyRobot& o : robots_)
    {
      if (o.id != self.id && o.phase != Phase::Nest)
      {
        const Pose& p = sim_.pose(o.id);
        if (auto c = world_.wrap(World::cellOf(p.x, p.y)))
          cells.push_back(*c);
      }
    }
    return cells;
  }

  void atNest(ColonyRobot& r, int t)
  {
    if (r.in_flight)
    {
      if (t < r.link_done)
        ++result_.link_busy_ticks;
      else
        land(r, t);
      return;
    }
    if (r.to_store)
    {
      handOver(r, t);
      return;
    }
    RouteStore& store = storeOf(r);
    int route = -1;
    bool search = false;
    switch (strategy_)
    {
      case ColonyStrategy::Shared:
        if (!r.scout || cp_.scouts_idle == ScoutIdle::Forage)
          route = store.pick(cp_.policy);
        // A scout rests while a route is live and some forager is there to use it.
        if (r.scout && route < 0)
          search = cp_.scouts_idle == ScoutIdle::Search || !store.anyLive() || !anyForagerLeft();
        break;
      case ColonyStrategy::Private:
        route = store.pick(cp_.policy);
        search = route < 0;
        break;
      case ColonyStrategy::Search:
      case ColonyStrategy::Oracle:
        search = true;
        break;
    }
    if (!search && route < 0)
    {
      ++result_.idle_ticks[static_cast<size_t>(r.id)];
      return;
    }
    // One robot at a time leaves by the nest's cell.
    if (doorTaken(r))
    {
      ++result_.door_waits;
      return;
    }
    if (!startTrip(r, route, t))
    {
      ++result_.store_waits;
      return;
    }
    stepOut(r, t);
  }

  /// A found route goes to the store: over the link for the colony's, straight into the robot's
  /// own memory otherwise. A transfer the sender gave up is tried again once it is over.
  void handOver(ColonyRobot& r, int t)
  {
    if (strategy_ != ColonyStrategy::Shared)
    {
      PackedRoute route = std::move(*r.to_store);
      r.to_store.reset();
      keep(r, std::move(route), t);
      return;
    }
    LinkTransfer x;
    try
    {
      x = sendRoute(*r.to_store, cp_.link, link_);
    }
    catch (const RouteCodecError&)
    {
      // A route the compact format cannot carry (past its records or colours) cannot be sent.
      ++result_.routes_given_up;
      r.to_store.reset();
      return;
    }
    ++result_.link_transfers;
    result_.link_frames_sent += x.sent;
    result_.link_damaged += x.damaged;
    result_.link_damaged_refused += x.damaged_refused;
    // Its sendings take ceil(sent / link_rate) ticks, this one the first.
    const int ticks = cp_.link_rate > 0 ? (x.sent + cp_.link_rate - 1) / cp_.link_rate : 1;
    r.link_done = t + std::max(ticks, 1) - 1;
    r.in_flight = std::move(x);
    if (r.link_done <= t)
      land(r, t);
  }

  /// The transfer is over: the store has the route if every frame arrived intact. The sender
  /// tries again while it has no acknowledgement, kMaxHandOvers times at most.
  void land(ColonyRobot& r, int t)
  {
    LinkTransfer x = std::move(*r.in_flight);
    r.in_flight.reset();
    if (x.route)
    {
      ++result_.link_delivered;
      result_.corrupt_followed += *x.route == *r.to_store ? 0 : 1;
    }
    if (!x.given_up || ++r.hand_overs >= kMaxHandOvers)
    {
      result_.routes_given_up += x.given_up && !x.route ? 1 : 0;
      r.to_store.reset();
    }
    if (x.route)
      keep(r, std::move(*x.route), t);
  }

  /// `route` into the robot's store (the colony's through the medium), unless a live one is the
  /// same (a resend whose acknowledgements were lost).
  void keep(ColonyRobot& r, PackedRoute route, int t)
  {
    StoredRoute s;
    s.id = "colony_" + std::to_string(seed_) + "_r" + std::to_string(r.id) + "_t" + std::to_string(r.trips - 1);
    s.steps = r.found_steps;
    s.source = r.source;
    s.stored_tick = t;
    s.route = std::move(route);
    if (storeOf(r).holdsLive(s.route))
      return;
    if (medium_ && strategy_ == ColonyStrategy::Shared && !medium_->keep(s.id, s.route))
    {
      // Not kept: the finder still has it, and hands it over again at the next tick.
      r.to_store = s.route;
      return;
    }
    storeOf(r).add(std::move(s));
    ++result_.routes_stored;
  }

  /// Leaves the nest on a search (route < 0) or on stored route `route`; false when the route
  /// cannot be had from the medium now (the robot stays in).
  bool startTrip(ColonyRobot& r, int route, int t)
  {
    std::optional<PackedRoute> followed;
    if (route >= 0)
    {
      const StoredRoute& s = storeOf(r).at(route);
      followed = medium_ && strategy_ == ColonyStrategy::Shared ? medium_->fetch(s.id) : s.route;
      if (!followed)
        return false;
      result_.corrupt_followed += *followed == s.route ? 0 : 1;
    }
    r.trip_start = t;
    r.trip_seed = colonyTripSeed(seed_, static_cast<uint32_t>(r.id), r.trips++);
    r.phase = Phase::Out;
    r.route = route;
    r.fallback = false;
    r.report_stale = false;
    r.carrying = false;
    r.source = -1;
    r.searcher = nullptr;
    r.search_trip = route < 0;
    r.own = RoutePacker();
    r.searched = false;
    sim_.place(r.id, poseAt(world_.home().cell, world_.home().heading_deg));
    if (route < 0)
    {
      ++result_.scout_trips;
      r.mission = scoutMission(params_, goals_, r.trip_seed, &r.searcher);
      return true;
    }
    ++result_.forage_trips;
    StoredRoute& s = storeOf(r).at(route);
    ++s.uses;
    const int budget = static_cast<int>(std::min<double>(
        params_.max_ticks, std::ceil(cp_.budget_factor * s.steps) + static_cast<double>(cp_.budget_margin)));
    r.homing_plan = followerPlan(*followed, params_.follower, true);
    r.mission = followerMission(params_, goals_, followerPlan(*followed, params_.follower, false), r.homing_plan,
                                LegBudgets{budget, params_.max_ticks}, r.trip_seed);
    return true;
  }

  void stepOut(ColonyRobot& r, int t)
  {
    sim_.setOccupied(othersCells(r));
    Observation obs = sim_.observe(r.id);
    // The robot's own clock counts the trip's steps from 1, as a route's steps are counted.
    obs.tick = t - r.trip_start + 1;
    if (cp_.refine && r.route >= 0 && !r.fallback && r.mission->leg() == Leg::Outbound)
    {
      for (const SeenObject& lm : obs.landmarks)
        r.own.add(obs.tick, lm.direction, lm.colour);
    }
    const MissionStep s = r.mission->step(obs);
    r.searched = r.searched || (s.searching && s.leg == Leg::Outbound);
    switch (s.event)
    {
      case MissionEvent::None:
        sim_.apply(r.id, s.action);
        break;
      case MissionEvent::Found:
        if (r.fallback)
          arrive(r, t);
        else
          takeFood(r, s.leg_steps);
        break;
      case MissionEvent::Home:
        arrive(r, t);
        break;
      case MissionEvent::GaveUp:
        if (s.leg == Leg::Outbound && !r.fallback)
          makeForHome(r);
        else
          loseRobot(r);
        break;
    }
  }

  /// The robot believes it is at food: the tick it takes a unit, if there is one within its reach.
  /// The mission goes on to its homing leg either way.
  void takeFood(ColonyRobot& r, int steps)
  {
    const double reach = r.search_trip ? params_.scout.reach : params_.follower.reach;
    const std::vector<FoodSource>& sources = world_.sources();
    for (size_t i = 0; i < sources.size(); ++i)
    {
      if (sources[i].amount > 0 && sim_.reached(r.id, sources[i].cell, reach))
      {
        world_.takeUnit(i);
        if (sources[i].amount == 0)
          empty_tick_[i] = sim_.tick();
        r.carrying = true;
        r.source = static_cast<int>(i);
        break;
      }
    }
    if (!r.carrying || strategy_ == ColonyStrategy::Search)
      return;
    if (r.search_trip)
    {
      r.found_steps = steps;
      r.to_store = r.searcher->packedRoute();
      r.hand_overs = 0;
    }
    else if (cp_.refine && !r.searched && steps < storeOf(r).at(r.route).steps)
    {
      // The way it came is shorter than the route it followed: it becomes a route of its own.
      r.found_steps = steps;
      r.to_store = r.own.packed(goals_.target_colour);
      r.hand_overs = 0;
    }
  }

  /// The outbound leg gave up: home by the reversed route it has (its own, or the one it
  /// followed, whose end held no food).
  void makeForHome(ColonyRobot& r)
  {
    std::vector<PlanStep> plan;
    if (r.search_trip)
    {
      plan = followerPlan(r.searcher->packedRoute(), params_.follower, true);
    }
    else
    {
      plan = r.homing_plan;
      r.report_stale = true;
    }
    const RobotStreams streams = robotStreams(r.trip_seed, r.search_trip ? Role::Scout : Role::Follower);
    r.searcher = nullptr;  // the scout goes with its mission
    r.mission = std::make_unique<Mission>(homingFollower(std::move(plan), params_, goals_, streams.homing),
                                          params_.max_ticks, Mission::HomingFactory{}, 0);
    r.fallback = true;
  }

  void arrive(ColonyRobot& r, int t)
  {
    if (!sim_.reached(r.id, world_.home().cell, params_.follower.reach))
    {
      loseRobot(r);
      return;
    }
    r.phase = Phase::Nest;
    r.mission.reset();
    if (r.route < 0)
    {
      ++result_.scout_trips_home;
      result_.scout_trip_ticks += t - r.trip_start + 1;
    }
    else
    {
      ++result_.forage_trips_home;
      result_.forage_trip_ticks += t - r.trip_start + 1;
    }
    if (r.carrying)
    {
      result_.delivery_ticks.push_back(t);
      result_.delivery_robots.push_back(r.id);
    }
    else
      ++result_.failed_trips;
    if (r.report_stale)
      retire(r, t);
    r.searcher = nullptr;
  }

  void retire(ColonyRobot& r, int t)
  {
    StoredRoute& s = storeOf(r).at(r.route);
    if (!s.live)
      return;
    s.live = false;
    ++result_.routes_retired;
    const int emptied = empty_tick_[static_cast<size_t>(s.source)];
    if (emptied < 0)
    {
      ++result_.false_stale;
      return;
    }
    ++result_.stale_retired;
    result_.stale_life_ticks += t - emptied;
  }

  void loseRobot(ColonyRobot& r)
  {
    if (!r.carrying)
      ++result_.failed_trips;
    r.phase = Phase::Lost;
    r.mission.reset();
    r.to_store.reset();
    ++result_.lost;
  }

  World world_;  ///< the colony's own copy: its sources run out
  TrialParams params_;
  ColonyParams cp_;
  ColonyStrategy strategy_;
  uint64_t seed_;
  Simulator sim_;
  Rng link_;
  std::vector<ColonyRobot> robots_;
  std::vector<RouteStore> stores_;
  RouteMedium* medium_;
  /// What every robot looks for: the food's colour (one for every source), then the nest's.
  MissionGoals goals_;
  std::vector<int> empty_tick_;  ///< per source: the tick its last unit was taken, or -1
  ColonyResult result_;
  int tick_ = 0;
  bool taken_ = false;

  friend class Colony;
};

namespace
{

/// What every colony run checks first.
void checkColony(const World& world, const TrialParams& params, const ColonyParams& cp)
{
  cp.validate();
  params.validate();
  if (world.sources().empty())
    throw std::invalid_argument("runColony: the world has no food sources");
}

/// The fewest whole ticks that take a robot, a cell's length a tick, from `length` cells away to
/// closer than `reach` + 0.5 (the judge's rounding): none when it is there already.
int ticksToWithin(double length, double reach)
{
  const double x = length - reach - 0.5;
  return x < 0.0 ? 0 : static_cast<int>(std::floor(x)) + 1;
}

/// The oracle's bound: each robot in turn takes the source with food left (none reserved beyond
/// its units) whose round trip is shortest. It moves a cell's length every tick along a shortest
/// path (the other sources out of the way), is there once within reach, takes one tick to pick up,
/// turns on the spot for nothing, starts home from where it stopped, is home once within reach of
/// the nest, and leaves again at once. No robot is ever in another's way. Every one of these gives
/// the oracle the benefit of the doubt: no robot with these kinematics can do better.
ColonyResult oracleColony(const World& world, const TrialParams& params, const ColonyParams& cp)
{
  ColonyResult result;
  result.robots = cp.scouts + cp.foragers;
  result.ticks = cp.ticks;
  result.idle_ticks.assign(static_cast<size_t>(result.robots), 0);
  const std::vector<FoodSource>& sources = world.sources();
  // The paths on the world with every source taken away: none is in another's way.
  World open = world;
  for (size_t i = 0; i < sources.size(); ++i)
  {
    while (open.takeUnit(i))
    {
    }
  }
  std::vector<int> trip(sources.size(), -1);  // -1: out of reach
  std::vector<int> left(sources.size(), 0);
  const double reach = std::max(params.scout.reach, params.follower.reach);
  for (size_t i = 0; i < sources.size(); ++i)
  {
    left[i] = sources[i].amount;
    const GridPath path = shortestPath(open, world.home().cell, sources[i].cell);
    if (path.cells.empty())
      continue;
    const double cells = static_cast<double>(path.cost) / static_cast<double>(kStraightCost);
    // Out to within reach of the source; back from there (already up to reach + 0.5 nearer home)
    // to within reach of the nest.
    trip[i] = ticksToWithin(cells, reach) + 1 + ticksToWithin(cells - reach - 0.5, reach);
  }
  // (tick the robot is at the nest and free, robot): earliest first, then the lower index.
  using Free = std::pair<int, int>;
  std::vector<std::pair<int, int>> deliveries;  // (tick, robot)
  std::priority_queue<Free, std::vector<Free>, std::greater<Free>> free;
  for (int i = 0; i < result.robots; ++i)
    free.push({1, i});
  while (!free.empty())
  {
    const Free f = free.top();
    free.pop();
    int best = -1;
    for (size_t i = 0; i < sources.size(); ++i)
    {
      if (trip[i] >= 0 && left[i] > 0 && (best < 0 || trip[i] < trip[static_cast<size_t>(best)]))
        best = static_cast<int>(i);
    }
    if (best < 0)
    {
      result.idle_ticks[static_cast<size_t>(f.second)] += std::max(0, cp.ticks - f.first + 1);
      continue;
    }
    const int back = f.first + trip[static_cast<size_t>(best)];
    if (back > cp.ticks)
      continue;  // a trip the run ends before
    --left[static_cast<size_t>(best)];
    ++result.forage_trips;
    deliveries.emplace_back(back, f.second);
    free.push({back, f.second});
  }
  std::sort(deliveries.begin(), deliveries.end());
  for (const auto& d : deliveries)
  {
    result.delivery_ticks.push_back(d.first);
    result.delivery_robots.push_back(d.second);
  }
  return result;
}
}  // namespace

const char* toString(ColonyStrategy s)
{
  return nameOf(kStrategyNames, s);
}

std::optional<ColonyStrategy> parseColonyStrategy(const std::string& text)
{
  return parseName(kStrategyNames, text);
}

const char* toString(RoutePolicy p)
{
  return nameOf(kPolicyNames, p);
}

std::optional<RoutePolicy> parseRoutePolicy(const std::string& text)
{
  return parseName(kPolicyNames, text);
}

const char* toString(ScoutIdle s)
{
  return nameOf(kScoutIdleNames, s);
}

std::optional<ScoutIdle> parseScoutIdle(const std::string& text)
{
  return parseName(kScoutIdleNames, text);
}

RoutePolicy routePolicyParam(const std::string& key, const std::string& text)
{
  const auto p = parseRoutePolicy(text);
  if (!p)
    throw std::invalid_argument(paramTextError(key, text, "expected newest, shortest or least_used"));
  return *p;
}

ScoutIdle scoutIdleParam(const std::string& key, const std::string& text)
{
  const auto s = parseScoutIdle(text);
  if (!s)
    throw std::invalid_argument(paramTextError(key, text, "expected rest, search or forage"));
  return *s;
}

void ColonyParams::validate() const
{
  if (scouts < 0)
    throw std::invalid_argument(paramError("scouts", scouts, "must be >= 0"));
  if (foragers < 0)
    throw std::invalid_argument(paramError("foragers", foragers, "must be >= 0"));
  if (scouts > kMaxColonyRobots)
    throw std::invalid_argument(paramError("scouts", scouts, "must be <= " + std::to_string(kMaxColonyRobots)));
  if (foragers > kMaxColonyRobots)
    throw std::invalid_argument(paramError("foragers", foragers, "must be <= " + std::to_string(kMaxColonyRobots)));
  if (scouts + foragers < 1 || scouts + foragers > kMaxColonyRobots)
    throw std::invalid_argument("parameters 'scouts' + 'foragers' = " + std::to_string(scouts + foragers) +
                                ": must be in 1.." + std::to_string(kMaxColonyRobots) + " (the limit)");
  if (ticks < 1 || ticks > kMaxColonyTicks)
    throw std::invalid_argument(
        paramError("ticks", ticks, "must be in 1.." + std::to_string(kMaxColonyTicks) + " (the limit)"));
  if (!(budget_factor > 0.0 && budget_factor <= 100.0))
    throw std::invalid_argument(paramError("budget_factor", budget_factor, "must be in (0, 100]"));
  if (budget_margin < 0)
    throw std::invalid_argument(paramError("budget_margin", budget_margin, "must be >= 0"));
  link.validate();
  if (link_rate < 0 || link_rate > 1000)
    throw std::invalid_argument(paramError("link_rate", link_rate, "must be in 0..1000 (0: a transfer takes no time)"));
}

double ColonyResult::throughput() const
{
  return ticks > 0 ? 1000.0 * delivered() / ticks : 0.0;
}

int ColonyResult::deliveredBy(int t) const
{
  return static_cast<int>(std::upper_bound(delivery_ticks.begin(), delivery_ticks.end(), t) - delivery_ticks.begin());
}

double ColonyResult::idleShare() const
{
  int64_t idle = 0;
  for (int i : idle_ticks)
    idle += i;
  const int64_t all = static_cast<int64_t>(robots) * ticks;
  return all > 0 ? static_cast<double>(idle) / static_cast<double>(all) : 0.0;
}

ColonyResult runColony(const World& world, const TrialParams& params, const ColonyParams& cp, ColonyStrategy strategy,
                       uint64_t seed)
{
  if (strategy == ColonyStrategy::Oracle)
  {
    checkColony(world, params, cp);
    return oracleColony(world, params, cp);
  }
  Colony colony(world, params, cp, strategy, seed);
  while (colony.step())
  {
  }
  return colony.take();
}

}  // namespace lab
}  // namespace lm_nav

namespace lm_nav
{
namespace lab
{
Colony::Colony(const World& world, const TrialParams& params, const ColonyParams& cp, ColonyStrategy strategy,
               uint64_t seed, RouteMedium* medium)
{
  checkColony(world, params, cp);
  if (strategy == ColonyStrategy::Oracle)
    throw std::invalid_argument("the oracle's colony is computed, not run tick by tick (runColony)");
  impl_ = std::make_unique<Impl>(world, params, cp, strategy, seed, medium);
}

Colony::~Colony() = default;

bool Colony::step()
{
  return impl_->step();
}

int Colony::tick() const
{
  return impl_->tick_;
}

int Colony::robots() const
{
  return static_cast<int>(impl_->robots_.size());
}

const Pose& Colony::pose(int i) const
{
  return impl_->sim_.pose(impl_->robots_.at(static_cast<size_t>(i)).id);
}

bool Colony::out(int i) const
{
  return impl_->robots_.at(static_cast<size_t>(i)).phase != Phase::Nest;
}

const World& Colony::world() const
{
  return impl_->world_;
}

const ColonyResult& Colony::result() const
{
  return impl_->result_;
}

ColonyResult Colony::take()
{
  if (impl_->tick_ < impl_->cp_.ticks || impl_->taken_)
    throw std::logic_error("Colony::take: the run is not over, or its figures were taken");
  impl_->taken_ = true;
  return std::move(impl_->result_);
}

}  // namespace lab
}  // namespace lm_nav
