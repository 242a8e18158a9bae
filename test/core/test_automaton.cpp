#include <gtest/gtest.h>

#include <stdexcept>

#include "lm_nav/core/automaton.h"

using lm_nav::core::Action;
using lm_nav::core::Automaton;
using lm_nav::core::Observation;

TEST(Automaton, FirstMatchingArcFiresAndEmitsItsAction)
{
  Automaton a("Test");
  const int run = a.addState("Run");
  int count = 0;
  a.addArc(Automaton::kStart, run, {}, Action::GoFwd, [&](const Observation&) { count = 2; });
  a.addArc(
      run, Automaton::kFinal, [&](const Observation&) { return count == 0; }, Action::Stop);
  a.addArc(
      run, run, [&](const Observation& o) { return o.obstacle_left; }, Action::GoRight);
  a.addArc(run, run, {}, Action::GoFwd, [&](const Observation&) { --count; });
  Observation clear, blocked;
  blocked.obstacle_left = true;
  EXPECT_EQ(a.stateName(), "S");
  EXPECT_EQ(a.step(clear), Action::GoFwd);
  EXPECT_EQ(a.stateName(), "Run");
  EXPECT_EQ(a.step(blocked), Action::GoRight);
  EXPECT_EQ(count, 2) << "the blocked arc has no effect";
  EXPECT_EQ(a.step(clear), Action::GoFwd);
  EXPECT_EQ(a.step(clear), Action::GoFwd);
  EXPECT_FALSE(a.finished());
  EXPECT_EQ(a.step(clear), Action::Stop);
  EXPECT_TRUE(a.finished());
  EXPECT_EQ(a.stateName(), "T");
  EXPECT_THROW(a.step(clear), std::logic_error);
  a.reset();
  EXPECT_EQ(a.state(), Automaton::kStart);
}

TEST(Automaton, ModellingErrorsAreRefused)
{
  Automaton a("Bad");
  const int x = a.addState("X");
  EXPECT_THROW(a.addState("X"), std::invalid_argument);
  EXPECT_THROW(a.addState("T"), std::invalid_argument);
  EXPECT_THROW(a.addArc(Automaton::kFinal, x, {}, Action::Stop), std::invalid_argument);
  EXPECT_THROW(a.addArc(0, 99, {}, Action::Stop), std::invalid_argument);
  a.addArc(Automaton::kStart, x, {}, Action::GoFwd);
  a.step(Observation());
  EXPECT_THROW(a.step(Observation()), std::logic_error) << "no arc leaves X";
}

TEST(Automaton, DotNamesStatesAndArcs)
{
  Automaton a("Dot");
  const int x = a.addState("X");
  a.addArc(Automaton::kStart, x, {}, Action::GoLeft, {}, "always");
  const std::string dot = a.toDot();
  EXPECT_NE(dot.find("\"S\" -> \"X\" [label=\"always / goleft\"]"), std::string::npos) << dot;
}
