// The foraging colony: determinism, what each strategy does with routes, running out of food,
// the lossy link, and the oracle's bound.
#include <gtest/gtest.h>

#include <map>
#include <numeric>
#include <optional>
#include <string>
#include <vector>

#include "lm_nav/core/follower.h"
#include "lm_nav/core/rng.h"
#include "lm_nav/lab/colony.h"
#include "lm_nav/lab/generator.h"
#include "lm_nav/lab/world_io.h"
#include "lm_nav_test/error_of.h"

namespace
{
using lm_nav::core::Cell;
using lm_nav::core::TrialParams;
using lm_nav::core::World;
using lm_nav::lab::ColonyParams;
using lm_nav::lab::ColonyResult;
using lm_nav::lab::ColonyStrategy;
using lm_nav::lab::runColony;
using lm_nav::test::errorOf;

World colonyWorld(uint64_t seed, int sources, int amount, double lo = 30.0, double hi = 50.0)
{
  lm_nav::lab::GeneratorParams g;
  g.obstacles = true;
  g.home = Cell{5, 5};
  g.target_min_distance = lo;
  g.target_max_distance = hi;
  g.sources = sources;
  g.source_amount = amount;
  lm_nav::core::Rng rng(seed);
  return lm_nav::lab::generateWorld(g, rng);
}

ColonyParams smallColony(int ticks = 3000)
{
  ColonyParams cp;
  cp.scouts = 2;
  cp.foragers = 4;
  cp.ticks = ticks;
  return cp;
}

int totalFood(const World& w)
{
  int n = 0;
  for (const auto& s : w.sources())
    n += s.amount;
  return n;
}

TEST(Colony, TheGeneratorPlacesSourcesInTheBandApartAndNoTarget)
{
  const World w = colonyWorld(3, 5, 7);
  EXPECT_FALSE(w.target().has_value());
  ASSERT_EQ(w.sources().size(), 5u);
  for (size_t i = 0; i < w.sources().size(); ++i)
  {
    const auto& s = w.sources()[i];
    EXPECT_EQ(s.amount, 7);
    EXPECT_EQ(s.colour, "food");
    const double d = std::hypot(s.cell.x - 5, s.cell.y - 5);
    EXPECT_GE(d, 30.0);
    EXPECT_LE(d, 50.0);
    for (size_t j = 0; j < i; ++j)
    {
      const auto& o = w.sources()[j];
      EXPECT_GT(std::max(std::abs(s.cell.x - o.cell.x), std::abs(s.cell.y - o.cell.y)), 1);
    }
  }
}

TEST(Colony, TheGeneratorSaysWhenTheSourcesDoNotFit)
{
  lm_nav::lab::GeneratorParams g;
  g.home = Cell{5, 5};
  g.target_min_distance = 3.0;
  g.target_max_distance = 3.0;
  g.sources = 60;
  lm_nav::core::Rng rng(1);
  const std::string e = errorOf([&] { lm_nav::lab::generateWorld(g, rng); });
  EXPECT_NE(e.find(" of sources = 60 food sources fit, apart, between target_min_distance = 3"), std::string::npos)
      << e;
  g.sources = 65;
  EXPECT_EQ(errorOf([&] { g.validate(); }), "parameter 'sources' = 65: must be in 0..64 (the limit)");
  g.sources = 1;
  g.source_amount = 0;
  EXPECT_EQ(errorOf([&] { g.validate(); }), "parameter 'source_amount' = 0: must be in 1..1000000 (the limit)");
}

TEST(Colony, SameSeedSameRunAndAnotherSeedAnother)
{
  const World w = colonyWorld(1, 3, 50);
  const TrialParams p;
  for (ColonyStrategy s : {ColonyStrategy::Shared, ColonyStrategy::Private, ColonyStrategy::Search})
  {
    const ColonyResult a = runColony(w, p, smallColony(), s, 7);
    const ColonyResult b = runColony(w, p, smallColony(), s, 7);
    const ColonyResult c = runColony(w, p, smallColony(), s, 8);
    EXPECT_EQ(a.delivery_ticks, b.delivery_ticks) << toString(s);
    EXPECT_EQ(a.idle_ticks, b.idle_ticks) << toString(s);
    EXPECT_EQ(a.scout_trips, b.scout_trips) << toString(s);
    EXPECT_GT(a.delivered(), 0) << toString(s);
    EXPECT_NE(a.delivery_ticks, c.delivery_ticks) << toString(s);
  }
}

TEST(Colony, TheFoodsColourIsTheWorldsNotAName)
{
  // The same world with its food called "berry": the robots look for what the world holds, so
  // every arm runs as it does on "food", tick for tick.
  const World w = colonyWorld(2, 3, 50);
  std::string yaml = lm_nav::lab::worldToYaml(w);
  size_t renamed = 0;
  for (size_t at = yaml.find("colour: food"); at != std::string::npos; at = yaml.find("colour: food", at))
  {
    yaml.replace(at, 12, "colour: berry");
    ++renamed;
  }
  ASSERT_EQ(renamed, 3u);
  const World berries = lm_nav::lab::parseWorld(yaml, "berries");
  ASSERT_EQ(berries.sources().front().colour, "berry");
  for (ColonyStrategy s : {ColonyStrategy::Shared, ColonyStrategy::Private, ColonyStrategy::Search})
  {
    const ColonyResult food = runColony(w, TrialParams(), smallColony(), s, 1);
    const ColonyResult berry = runColony(berries, TrialParams(), smallColony(), s, 1);
    EXPECT_GT(berry.delivered(), 0) << toString(s);
    EXPECT_EQ(berry.delivery_ticks, food.delivery_ticks) << toString(s);
  }
}

TEST(Colony, EachStrategyUsesRoutesAsItSays)
{
  const World w = colonyWorld(2, 3, 50);
  const TrialParams p;
  const ColonyResult shared = runColony(w, p, smallColony(), ColonyStrategy::Shared, 1);
  EXPECT_GT(shared.forage_trips, 0);
  EXPECT_GT(shared.routes_stored, 0);
  EXPECT_EQ(shared.link_transfers, shared.link_delivered);  // a link that loses nothing
  EXPECT_EQ(shared.corrupt_followed, 0);
  const ColonyResult own = runColony(w, p, smallColony(), ColonyStrategy::Private, 1);
  EXPECT_GT(own.forage_trips, 0);
  EXPECT_EQ(own.link_transfers, 0);
  const ColonyResult search = runColony(w, p, smallColony(), ColonyStrategy::Search, 1);
  EXPECT_EQ(search.forage_trips, 0);
  EXPECT_EQ(search.routes_stored, 0);
  EXPECT_GT(search.scout_trips, 6);  // every robot searches, again and again
  for (const ColonyResult* r : {&shared, &own, &search})
  {
    EXPECT_LE(r->delivered(), totalFood(w));
    EXPECT_TRUE(std::is_sorted(r->delivery_ticks.begin(), r->delivery_ticks.end()));
    EXPECT_GE(r->firstDelivery(), 1);
    EXPECT_EQ(r->deliveredBy(r->ticks), r->delivered());
    EXPECT_EQ(r->deliveredBy(r->firstDelivery() - 1), 0);
  }
}

TEST(Colony, WhatScoutsDoWhileARouteIsLive)
{
  const World w = colonyWorld(2, 3, 50);
  ColonyParams cp = smallColony();
  const ColonyResult rest = runColony(w, TrialParams(), cp, ColonyStrategy::Shared, 1);
  cp.scouts_idle = lm_nav::lab::ScoutIdle::Search;
  const ColonyResult search = runColony(w, TrialParams(), cp, ColonyStrategy::Shared, 1);
  cp.scouts_idle = lm_nav::lab::ScoutIdle::Forage;
  const ColonyResult forage = runColony(w, TrialParams(), cp, ColonyStrategy::Shared, 1);
  // Resting scouts sit out while the first routes are live; searching ones bring more routes in;
  // foraging ones take trips on stored routes beside the foragers.
  EXPECT_GT(search.scout_trips, rest.scout_trips);
  EXPECT_GT(search.routes_stored, rest.routes_stored);
  EXPECT_GT(forage.forage_trips, rest.forage_trips);
  EXPECT_LT(forage.idle_ticks[0] + forage.idle_ticks[1], rest.idle_ticks[0] + rest.idle_ticks[1]);
  EXPECT_EQ(search.idle_ticks[0] + search.idle_ticks[1], 0);
  for (auto s : {lm_nav::lab::ScoutIdle::Rest, lm_nav::lab::ScoutIdle::Search, lm_nav::lab::ScoutIdle::Forage})
    EXPECT_EQ(lm_nav::lab::parseScoutIdle(toString(s)), s);
}

/// A medium of the test's: keeps copies, and can refuse or lose for a while.
class TestMedium : public lm_nav::lab::RouteMedium
{
public:
  bool keep(const std::string& id, const lm_nav::core::PackedRoute& route) override
  {
    ++keeps;
    if (refuse_keeps > 0)
    {
      --refuse_keeps;
      return false;
    }
    kept.emplace(id, route);
    return true;
  }
  std::optional<lm_nav::core::PackedRoute> fetch(const std::string& id) override
  {
    ++fetches;
    if (refuse_fetches > 0)
    {
      --refuse_fetches;
      return std::nullopt;
    }
    const auto it = kept.find(id);
    if (it == kept.end())
      return std::nullopt;
    if (damage)
      return lm_nav::core::PackedRoute({}, it->second.targetColour());
    return it->second;
  }
  std::map<std::string, lm_nav::core::PackedRoute> kept;
  int keeps = 0, fetches = 0, refuse_keeps = 0, refuse_fetches = 0;
  bool damage = false;
};

ColonyResult runWith(const World& w, TestMedium* medium, int ticks = 3000)
{
  lm_nav::lab::Colony colony(w, TrialParams(), smallColony(ticks), ColonyStrategy::Shared, 1, medium);
  while (colony.step())
  {
  }
  EXPECT_EQ(colony.tick(), ticks);
  return colony.take();
}

TEST(Colony, AMediumThatKeepsWhatItIsGivenChangesNothing)
{
  const World w = colonyWorld(2, 3, 50);
  const ColonyResult plain = runColony(w, TrialParams(), smallColony(), ColonyStrategy::Shared, 1);
  TestMedium medium;
  const ColonyResult through = runWith(w, &medium);
  EXPECT_EQ(through.delivery_ticks, plain.delivery_ticks);
  EXPECT_EQ(through.delivery_robots, plain.delivery_robots);
  EXPECT_EQ(static_cast<int>(medium.kept.size()), plain.routes_stored);
  EXPECT_EQ(medium.fetches, plain.forage_trips);
  for (const auto& kv : medium.kept)
    EXPECT_EQ(kv.first.rfind("colony_1_r", 0), 0u) << kv.first;
}

TEST(Colony, AMediumThatRefusesForAWhileDelaysAndAWrongRouteIsCounted)
{
  const World w = colonyWorld(2, 3, 50);
  const ColonyResult plain = runColony(w, TrialParams(), smallColony(), ColonyStrategy::Shared, 1);
  TestMedium slow;
  slow.refuse_keeps = 5;
  slow.refuse_fetches = 7;
  const ColonyResult r = runWith(w, &slow);
  EXPECT_EQ(slow.keeps, static_cast<int>(slow.kept.size()) + 5);  // each refused keep was tried again
  EXPECT_EQ(r.store_waits, 7);
  EXPECT_GT(r.delivered(), 0);
  EXPECT_EQ(r.corrupt_followed, 0);
  TestMedium bad;
  bad.damage = true;
  const ColonyResult wrong = runWith(w, &bad, 1500);
  EXPECT_EQ(wrong.corrupt_followed, wrong.forage_trips);
  EXPECT_GT(wrong.forage_trips, 0);
  EXPECT_THROW(lm_nav::lab::Colony(w, TrialParams(), smallColony(), ColonyStrategy::Oracle, 1), std::invalid_argument);
}

TEST(Colony, ScoutsWithoutForagersDoNotRestAndTakeWaitsForTheEnd)
{
  const World w = colonyWorld(2, 3, 50);
  ColonyParams cp = smallColony();
  cp.foragers = 0;
  lm_nav::lab::Colony colony(w, TrialParams(), cp, ColonyStrategy::Shared, 1);
  EXPECT_THROW(colony.take(), std::logic_error);
  while (colony.step())
  {
  }
  const ColonyResult r = colony.take();
  EXPECT_GT(r.scout_trips, 2 * cp.scouts);  // no forager uses the routes: the scouts go on searching
  EXPECT_EQ(r.forage_trips, 0);
  EXPECT_FALSE(colony.step());
  EXPECT_THROW(colony.take(), std::logic_error);
}

TEST(Colony, ForagersWithoutScoutsWaitAtTheNest)
{
  const World w = colonyWorld(2, 3, 50);
  ColonyParams cp = smallColony(500);
  cp.scouts = 0;
  const ColonyResult r = runColony(w, TrialParams(), cp, ColonyStrategy::Shared, 1);
  EXPECT_EQ(r.delivered(), 0);
  EXPECT_EQ(r.forage_trips + r.scout_trips, 0);
  EXPECT_DOUBLE_EQ(r.idleShare(), 1.0);
}

TEST(Colony, ALinkThatLosesEverythingStoresNoRouteAndNeverAWrongOne)
{
  const World w = colonyWorld(2, 3, 50);
  ColonyParams cp = smallColony();
  cp.link.loss = 1.0;
  const ColonyResult r = runColony(w, TrialParams(), cp, ColonyStrategy::Shared, 1);
  EXPECT_GT(r.link_transfers, 0);
  EXPECT_EQ(r.link_delivered, 0);
  EXPECT_EQ(r.routes_stored, 0);
  EXPECT_EQ(r.forage_trips, 0);
  EXPECT_GT(r.delivered(), 0);  // the scouts bring their own finds
  cp.link.loss = 0.3;
  const ColonyResult lossy = runColony(w, TrialParams(), cp, ColonyStrategy::Shared, 1);
  EXPECT_GT(lossy.link_damaged, 0);
  EXPECT_EQ(lossy.link_damaged, lossy.link_damaged_refused);
  EXPECT_EQ(lossy.corrupt_followed, 0);
  EXPECT_GT(lossy.routes_stored, 0);
}

TEST(Colony, ATimedLinkKeepsTheScoutInWhileItsRouteIsOnTheAir)
{
  const World w = colonyWorld(2, 3, 50);
  ColonyParams cp = smallColony();
  cp.link.loss = 0.3;
  const ColonyResult instant = runColony(w, TrialParams(), cp, ColonyStrategy::Shared, 1);
  EXPECT_EQ(instant.link_busy_ticks, 0);
  // Never more than one sending a transfer needs a tick: as instant, tick for tick.
  cp.link_rate = 1000;
  const ColonyResult fast = runColony(w, TrialParams(), cp, ColonyStrategy::Shared, 1);
  EXPECT_EQ(fast.delivery_ticks, instant.delivery_ticks);
  EXPECT_EQ(fast.link_busy_ticks, 0);
  // One sending a tick: a transfer of S sendings keeps its scout in S - 1 ticks more (fewer for one
  // still on the air at the end), and the routes reach the foragers later.
  cp.link_rate = 1;
  const ColonyResult slow = runColony(w, TrialParams(), cp, ColonyStrategy::Shared, 1);
  EXPECT_GT(slow.link_busy_ticks, 0);
  EXPECT_LE(slow.link_busy_ticks, slow.link_frames_sent - slow.link_transfers);
  EXPECT_NE(slow.delivery_ticks, instant.delivery_ticks);
  EXPECT_GT(slow.routes_stored, 0);
  EXPECT_EQ(slow.corrupt_followed, 0);
  cp.link_rate = -1;
  EXPECT_EQ(errorOf([&] { cp.validate(); }),
            "parameter 'link_rate' = -1: must be in 0..1000 (0: a transfer takes no time)");
  cp.link_rate = 1001;
  EXPECT_EQ(errorOf([&] { cp.validate(); }),
            "parameter 'link_rate' = 1001: must be in 0..1000 (0: a transfer takes no time)");
}

TEST(Colony, ARouteWhoseFoodRunsOutIsRetiredAndScoutsGoOutAgain)
{
  const World w = colonyWorld(4, 1, 4, 20.0, 30.0);
  ColonyParams cp = smallColony(6000);
  const ColonyResult r = runColony(w, TrialParams(), cp, ColonyStrategy::Shared, 2);
  EXPECT_EQ(r.delivered(), 4);
  EXPECT_GE(r.stale_retired, 1);
  EXPECT_EQ(r.stale_at_end, 0);
  EXPECT_GT(r.stale_life_ticks, 0);
  EXPECT_GT(r.failed_trips, 0);         // the foragers that found nothing
  EXPECT_GT(r.scout_trips, cp.scouts);  // no live route left: the scouts search again
}

TEST(Colony, TheOracleIsTheArithmeticOfShortestTrips)
{
  World w(30, 30, lm_nav::core::Topology::Bounded);
  w.setHome({Cell{2, 2}, 90.0, "nest"});
  w.addSource({"food", Cell{2, 12}, 2});
  const TrialParams p;
  // 10 cells: out until closer than reach (2) + 0.5, 8 ticks; a tick to take the unit; back from
  // up to 2.5 nearer home until closer than 2.5 to the nest, 6 ticks; turning costs nothing.
  const int trip = 8 + 1 + 6;
  ColonyParams cp;
  cp.scouts = 0;
  cp.foragers = 1;
  cp.ticks = 1000;
  ColonyResult r = runColony(w, p, cp, ColonyStrategy::Oracle, 1);
  EXPECT_EQ(r.delivery_ticks, (std::vector<int>{1 + trip, 1 + 2 * trip}));
  cp.foragers = 3;
  r = runColony(w, p, cp, ColonyStrategy::Oracle, 1);
  EXPECT_EQ(r.delivery_ticks, (std::vector<int>{1 + trip, 1 + trip}));
  EXPECT_EQ(r.idle_ticks[2], cp.ticks);
  cp.ticks = trip;  // the first trip ends a tick after the run
  EXPECT_EQ(runColony(w, p, cp, ColonyStrategy::Oracle, 1).delivered(), 0);
}

TEST(Colony, NoColonyDeliversMoreThanTheOracle)
{
  const TrialParams p;
  for (uint64_t seed = 1; seed <= 3; ++seed)
  {
    const World w = colonyWorld(seed, 3, 100);
    const ColonyResult oracle = runColony(w, p, smallColony(), ColonyStrategy::Oracle, seed);
    for (ColonyStrategy s : {ColonyStrategy::Shared, ColonyStrategy::Private, ColonyStrategy::Search})
      EXPECT_LT(runColony(w, p, smallColony(), s, seed).delivered(), oracle.delivered()) << seed;
  }
}

TEST(Colony, RefusesBadParametersAndAWorldWithoutFood)
{
  const World w = colonyWorld(2, 1, 5);
  ColonyParams cp;
  cp.scouts = -1;
  EXPECT_EQ(errorOf([&] { runColony(w, TrialParams(), cp, ColonyStrategy::Shared, 1); }),
            "parameter 'scouts' = -1: must be >= 0");
  cp = ColonyParams();
  cp.scouts = 200;
  cp.foragers = 57;
  EXPECT_EQ(errorOf([&] { cp.validate(); }), "parameters 'scouts' + 'foragers' = 257: must be in 1..256 (the limit)");
  cp = ColonyParams();
  cp.ticks = 0;
  EXPECT_EQ(errorOf([&] { cp.validate(); }), "parameter 'ticks' = 0: must be in 1..1000000 (the limit)");
  cp = ColonyParams();
  cp.budget_factor = 0.0;
  EXPECT_EQ(errorOf([&] { cp.validate(); }), "parameter 'budget_factor' = 0: must be in (0, 100]");
  cp = ColonyParams();
  cp.link.loss = 2.0;
  EXPECT_NE(errorOf([&] { cp.validate(); }).find("loss"), std::string::npos);
  World bare(20, 20, lm_nav::core::Topology::Bounded);
  EXPECT_EQ(errorOf([&] { runColony(bare, TrialParams(), ColonyParams(), ColonyStrategy::Shared, 1); }),
            "runColony: the world has no food sources");
}

TEST(Colony, NamesReadBack)
{
  for (ColonyStrategy s :
       {ColonyStrategy::Shared, ColonyStrategy::Private, ColonyStrategy::Search, ColonyStrategy::Oracle})
    EXPECT_EQ(lm_nav::lab::parseColonyStrategy(toString(s)), s);
  EXPECT_FALSE(lm_nav::lab::parseColonyStrategy("Shared").has_value());
  for (auto p :
       {lm_nav::lab::RoutePolicy::Newest, lm_nav::lab::RoutePolicy::Shortest, lm_nav::lab::RoutePolicy::LeastUsed})
    EXPECT_EQ(lm_nav::lab::parseRoutePolicy(toString(p)), p);
  EXPECT_FALSE(lm_nav::lab::parseRoutePolicy("oldest").has_value());
}

}  // namespace
