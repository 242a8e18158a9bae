#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "behaviour_oracle.h"
#include "lm_nav/core/automaton.h"
#include "lm_nav/core/behaviours.h"
#include "lm_nav_test/error_of.h"

using lm_nav::core::Action;
using lm_nav::core::Automaton;
using lm_nav::core::AutomatonTable;
using lm_nav::core::Direction;
using lm_nav::core::Observation;
using lm_nav::test::errorOf;

namespace
{
/// What the test automata's guards and effects read and change.
struct Counter
{
  int count = 0;
};
using CounterTable = lm_nav::core::ArcTable<Counter>;
const lm_nav::core::Guard<Counter> kAlways{"", nullptr};

TEST(Automaton, FirstMatchingArcFiresAndEmitsItsAction)
{
  CounterTable t("Test");
  const int run = t.addState("Run");
  t.addArc(AutomatonTable::kStart, run, kAlways, Action::GoFwd, [](Counter& c, const Observation&) { c.count = 2; });
  t.addArc(run, AutomatonTable::kFinal, {"N=0", [](const Counter& c, const Observation&) { return c.count == 0; }},
           Action::Stop);
  t.addArc(run, run, {"IsLF", [](const Counter&, const Observation& o) { return o.obstacle_left; }}, Action::GoRight);
  t.addArc(run, run, kAlways, Action::GoFwd, [](Counter& c, const Observation&) { --c.count; });
  Counter counter;
  Automaton a(t);
  auto step = [&](const Observation& o) { return a.step(counter, o); };
  Observation clear, blocked;
  blocked.obstacle_left = true;
  EXPECT_EQ(a.stateName(), "S");
  EXPECT_EQ(step(clear), Action::GoFwd);
  EXPECT_EQ(a.stateName(), "Run");
  EXPECT_EQ(step(blocked), Action::GoRight);
  EXPECT_EQ(counter.count, 2) << "the blocked arc has no effect";
  EXPECT_EQ(step(clear), Action::GoFwd);
  EXPECT_EQ(step(clear), Action::GoFwd);
  EXPECT_FALSE(a.finished());
  EXPECT_EQ(step(clear), Action::Stop);
  EXPECT_TRUE(a.finished());
  EXPECT_EQ(a.stateName(), "T");
  EXPECT_EQ(errorOf<std::logic_error>([&] { step(clear); }), "Test: stepped in its final state T");
  a.reset();
  EXPECT_EQ(a.state(), Automaton::kStart);
}

TEST(Automaton, ModellingErrorsAreRefused)
{
  CounterTable t("Bad");
  const int x = t.addState("X");
  EXPECT_EQ(errorOf<std::invalid_argument>([&] { t.addState("X"); }), "Bad: duplicate state 'X'");
  EXPECT_EQ(errorOf<std::invalid_argument>([&] { t.addState("T"); }), "Bad: duplicate state 'T'");
  EXPECT_EQ(errorOf<std::invalid_argument>([&] { t.addArc(AutomatonTable::kFinal, x, kAlways, Action::Stop); }),
            "Bad: no arc may leave T");
  EXPECT_EQ(errorOf<std::invalid_argument>([&] { t.addArc(0, 99, kAlways, Action::Stop); }),
            "Bad: arc between unknown states");
  EXPECT_EQ(errorOf<std::invalid_argument>([&] { t.addArc(-1, x, kAlways, Action::Stop); }),
            "Bad: arc between unknown states");
  EXPECT_TRUE(t.shape(AutomatonTable::kFinal).empty()) << "a refused arc leaves no trace";
  t.addArc(AutomatonTable::kStart, x, kAlways, Action::GoFwd);
  Automaton a(t);
  Counter c;
  a.step(c, Observation());
  EXPECT_EQ(errorOf<std::logic_error>([&] { a.step(c, Observation()); }), "Bad: no arc fires in state X")
      << "no arc leaves X";
  t.addArc(x, x, {"never", [](const Counter&, const Observation&) { return false; }}, Action::GoFwd);
  EXPECT_EQ(errorOf<std::logic_error>([&] { a.step(c, Observation()); }), "Bad: no arc fires in state X")
      << "no guard of X holds";
}

TEST(Automaton, InstancesShareATableAndKeepTheirOwnStates)
{
  CounterTable t("Shared");
  const int x = t.addState("X");
  t.addArc(AutomatonTable::kStart, x, kAlways, Action::GoLeft);
  t.addArc(x, AutomatonTable::kFinal, kAlways, Action::Stop);
  Automaton a(t), b(t);
  Counter c;
  const Observation o;
  EXPECT_EQ(a.step(c, o), Action::GoLeft);
  EXPECT_EQ(a.stateName(), "X");
  EXPECT_EQ(b.stateName(), "S") << "stepping one instance leaves the other where it was";
  EXPECT_EQ(a.step(c, o), Action::Stop);
  EXPECT_EQ(b.step(c, o), Action::GoLeft);
  EXPECT_TRUE(a.finished());
  EXPECT_FALSE(b.finished());
  EXPECT_EQ(&a.table(), &b.table());
}

TEST(Automaton, DotNamesStatesAndArcs)
{
  CounterTable t("Dot");
  const int x = t.addState("X");
  t.addArc(AutomatonTable::kStart, x, {"always", nullptr}, Action::GoLeft);
  t.addArc(x, AutomatonTable::kFinal, {"", [](const Counter&, const Observation&) { return true; }}, Action::Stop);
  const std::string dot = t.toDot();
  EXPECT_EQ(dot,
            "digraph \"Dot\" {\n  rankdir=LR;\n  T [shape=doublecircle];\n"
            "  \"S\" -> \"X\" [label=\"always / goleft\"];\n  \"X\" -> \"T\" [label=\"true / stop\"];\n}\n");
  EXPECT_EQ(Automaton(t).toDot(), dot);
}

// ---------------------------------------------------------------------------------------------
// Each behaviour against its plain automaton (behaviour_oracle.h): the same table, and the same
// walk through it for random inputs, draw for draw.

/// Random inputs: obstacles, and X (colour "x") as a landmark and as an object, missing or in any
/// direction, at distances on both sides of every threshold the behaviours use.
class Inputs
{
public:
  explicit Inputs(uint64_t seed) : rng_(seed)
  {
  }
  Observation next()
  {
    static const double kDistances[] = {0.5, 2.0, 2.5, 3.0, 3.5, 6.0, 8.0, 8.5, 12.0};
    Observation o;
    o.obstacle_left = rng_.bernoulli(0.15);
    o.obstacle_right = rng_.bernoulli(0.15);
    for (std::vector<lm_nav::core::SeenObject>* list : {&o.landmarks, &o.objects})
    {
      if (rng_.bernoulli(0.3))
        list->push_back(seen("y"));  // another colour, never X
      if (rng_.bernoulli(0.85))
        list->push_back(seen("x"));
    }
    for (lm_nav::core::SeenObject& s : o.landmarks)
      s.distance = kDistances[rng_.uniformInt(0, 8)];
    for (lm_nav::core::SeenObject& s : o.objects)
      s.distance = kDistances[rng_.uniformInt(0, 8)];
    return o;
  }

private:
  lm_nav::core::SeenObject seen(const char* colour)
  {
    lm_nav::core::SeenObject s;
    s.colour = colour;
    s.direction = static_cast<Direction>(rng_.uniformInt(0, 4));
    return s;
  }
  lm_nav::core::Rng rng_;
};

/// One behaviour of each kind, with its plain twin; both draw from generators with the same seed.
struct Pair
{
  std::string what;
  std::function<std::unique_ptr<lm_nav::core::Behaviour>(lm_nav::core::Rng&)> table;
  std::function<std::unique_ptr<lm_nav::oracle::Behaviour>(lm_nav::core::Rng&)> plain;
};

std::vector<Pair> pairs()
{
  namespace core = lm_nav::core;
  namespace oracle = lm_nav::oracle;
  core::WalkParams walk;
  walk.run_min = 1;  // short runs and turns: every arc fires often
  walk.run_max = 3;
  core::ReflexParams reflex;
  core::ReflexParams quick;  // one forward tick: the reflex may end straight after turning
  quick.fwd_min = 1;
  quick.fwd_max = 2;
  quick.turn_max = 1;
  core::FollowParams follow;
  core::FollowParams spiral;
  spiral.around_growth = 2;
  spiral.around_lap_segments = 3;
  spiral.around_turn = 2;
  std::vector<Pair> out;
  out.push_back({"Walk", [=](core::Rng& r) { return std::make_unique<core::Walk>(walk, r); },
                 [=](core::Rng& r) { return std::make_unique<oracle::Walk>(walk, r); }});
  for (const core::ReflexParams& r : {reflex, quick})
  {
    out.push_back({"Reflex", [=](core::Rng& g) { return std::make_unique<core::Reflex>(r, g); },
                   [=](core::Rng& g) { return std::make_unique<oracle::Reflex>(r, g); }});
  }
  for (const char* name : {"MoveTo", "EndOfPath", "SteerElsewhere"})
  {
    for (core::SteerTo::Kind kind : {core::SteerTo::Kind::Landmark, core::SteerTo::Kind::Object})
    {
      const std::string what = std::string(name) + (kind == core::SteerTo::Kind::Landmark ? " landmark" : " object");
      out.push_back({what, [=](core::Rng&) { return std::make_unique<core::SteerTo>(name, kind, "x", 2.0); },
                     [=](core::Rng&) { return std::make_unique<oracle::SteerTo>(name, kind, "x", 2.0); }});
    }
  }
  for (bool side : {true, false})
  {
    out.push_back({side ? "BypassLeft" : "BypassRight",
                   [=](core::Rng&) { return std::make_unique<core::Bypass>(side, "x", follow); },
                   [=](core::Rng&) { return std::make_unique<oracle::Bypass>(side, "x", follow); }});
    for (const core::FollowParams& p : {follow, spiral})
    {
      out.push_back({side ? "AroundL" : "AroundR", [=](core::Rng&) { return std::make_unique<core::Around>(side, p); },
                     [=](core::Rng&) { return std::make_unique<oracle::Around>(side, p); }});
    }
    for (int hug : {1, 3})
    {
      out.push_back({std::string(side ? "WallFollowR" : "WallFollowL") + " hug " + std::to_string(hug),
                     [=](core::Rng&) { return std::make_unique<core::WallFollow>(side, hug); },
                     [=](core::Rng&) { return std::make_unique<oracle::WallFollow>(side, hug); }});
    }
  }
  return out;
}

/// What one step did: the action and the state it led to, or the error it threw (Reflex in S on an
/// input that does not trigger it has no arc to fire: its driver never steps it then).
template <typename B>
std::string outcome(B& b, const Observation& o)
{
  try
  {
    const Action a = b.step(o);
    return std::string(lm_nav::core::toString(a)) + " to " + b.stateName();
  }
  catch (const std::logic_error& e)
  {
    return e.what();
  }
}

/// Steps both on the same inputs and compares what each step did:
/// "" when they agree throughout, else the first difference.
std::string firstDifference(lm_nav::core::Behaviour& table, lm_nav::oracle::Behaviour& plain, uint64_t seed, int ticks)
{
  Inputs inputs(seed);
  lm_nav::core::Rng restarts(seed + 1000);
  for (int i = 0; i < ticks; ++i)
  {
    // Also started afresh now and then: S is left on the first tick, and so its arcs fire only as
    // often as the behaviour starts. (A start keeps the counters, in both.)
    const bool restart = restarts.bernoulli(0.05);
    if (table.finished() || restart)
      table.reset();
    if (plain.finished() || restart)
      plain.reset();
    const Observation o = inputs.next();
    const std::string a = outcome(table, o);
    const std::string b = outcome(plain, o);
    if (a != b)
      return "tick " + std::to_string(i) + ": " + a + ", plain " + b;
  }
  return "";
}

constexpr int kTicks = 3000;

TEST(BehaviourTables, EachTableIsThePlainAutomaton)
{
  for (const Pair& p : pairs())
  {
    lm_nav::core::Rng r1(1), r2(1);
    auto table = p.table(r1);
    auto plain = p.plain(r2);
    EXPECT_EQ(table->name(), plain->automaton().name()) << p.what;
    EXPECT_EQ(table->automaton().toDot(), plain->automaton().toDot()) << p.what;
  }
}

TEST(BehaviourTables, EachBehaviourWalksThePlainAutomatonsStatesAndDraws)
{
  // Per automaton, how often each arc fired over all its parameter sets and seeds.
  std::map<std::string, std::vector<int>> fired;
  std::map<std::string, std::vector<std::string>> names;
  for (const Pair& p : pairs())
  {
    for (uint64_t seed : {1, 2, 3})
    {
      lm_nav::core::Rng r1(seed), r2(seed);
      auto table = p.table(r1);
      auto plain = p.plain(r2);
      EXPECT_EQ(firstDifference(*table, *plain, seed, kTicks), "") << p.what << " seed " << seed;
      EXPECT_EQ(r1.uniformInt(0, 1 << 30), r2.uniformInt(0, 1 << 30)) << p.what << ": as many draws";
      lm_nav::oracle::Automaton& a = plain->automaton();
      std::vector<int>& f = fired[a.name()];
      f.resize(a.arcCount());
      names[a.name()].resize(a.arcCount());
      for (size_t k = 0; k < a.arcCount(); ++k)
      {
        f[k] += a.fired(k);
        names[a.name()][k] = a.arcName(k);
      }
    }
  }
  // Every arc fired: the inputs reach every state and every condition of each automaton (some arcs
  // only with some parameters, e.g. a second turning tick of Around only with around_turn > 1).
  EXPECT_EQ(fired.size(), 11u);
  for (const auto& kind : fired)
  {
    for (size_t k = 0; k < kind.second.size(); ++k)
      EXPECT_GT(kind.second[k], 0) << names[kind.first][k] << " never fired";
  }
}

TEST(BehaviourTables, AWrongArcIsCaught)
{
  // The comparison above is symmetric: a wrong arc in the table shows exactly as a wrong arc in the
  // plain automaton does. Every arc of every automaton made wrong in turn, either way, is caught
  // with one of its parameter sets.
  std::map<std::string, std::vector<int>> caught;  // per automaton, per arc and way
  for (const Pair& p : pairs())
  {
    lm_nav::core::Rng r0(1);
    const auto probe = p.plain(r0);
    const size_t arcs = probe->automaton().arcCount();
    std::vector<int>& c = caught[probe->automaton().name()];
    c.resize(2 * arcs);
    for (size_t k = 0; k < 2 * arcs; ++k)
    {
      lm_nav::core::Rng r1(1), r2(1);
      auto table = p.table(r1);
      auto plain = p.plain(r2);
      plain->automaton().breakArc(k / 2, k % 2 == 1);
      if (!firstDifference(*table, *plain, 1, kTicks).empty())
        ++c[k];
    }
  }
  EXPECT_EQ(caught.size(), 11u);
  for (const Pair& p : pairs())
  {
    lm_nav::core::Rng r0(1);
    const auto plain = p.plain(r0);
    const std::vector<int>& c = caught[plain->automaton().name()];
    for (size_t k = 0; k < c.size(); ++k)
    {
      EXPECT_GT(c[k], 0) << plain->automaton().arcName(k / 2)
                         << (k % 2 == 1 ? " to another state" : " with another action") << " is not caught";
    }
  }
}

TEST(BehaviourTables, BehavioursOfAKindShareOneTable)
{
  lm_nav::core::FollowParams p;
  lm_nav::core::Bypass a(true, "x", p), b(true, "y", p), c(false, "x", p);
  EXPECT_EQ(&a.automaton().table(), &b.automaton().table());
  EXPECT_NE(&a.automaton().table(), &c.automaton().table());
  lm_nav::core::SteerTo m1("MoveTo", lm_nav::core::SteerTo::Kind::Landmark, "x", 2.0);
  lm_nav::core::SteerTo m2("MoveTo", lm_nav::core::SteerTo::Kind::Landmark, "y", 3.0);
  lm_nav::core::SteerTo other("Elsewhere", lm_nav::core::SteerTo::Kind::Landmark, "x", 2.0);
  EXPECT_EQ(&m1.automaton().table(), &m2.automaton().table());
  EXPECT_EQ(other.name(), "Elsewhere") << "a name of its own gets a table of its own";
  EXPECT_EQ(other.stateName(), "S");
}
}  // namespace
