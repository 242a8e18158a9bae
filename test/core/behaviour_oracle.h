// The behaviours as they were first written, plainly: each one an automaton whose arcs hold their
// guards and effects as std::function, built afresh for every instance. The core's behaviours
// (static shared tables whose arcs hold plain function pointers) must walk exactly the same
// states, emit the same actions and draw the same random numbers as these. The oracle's automaton
// also counts how often each arc fired, and an arc can be made wrong, so that the tests can show
// every arc is exercised and a wrong one is caught.
#ifndef LM_NAV_TEST_CORE_BEHAVIOUR_ORACLE_H
#define LM_NAV_TEST_CORE_BEHAVIOUR_ORACLE_H

#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "lm_nav/core/behaviours.h"

namespace lm_nav
{
namespace oracle
{
using core::Action;
using core::Direction;
using core::Observation;
using core::SeenObject;

class Automaton
{
public:
  using Guard = std::function<bool(const Observation&)>;
  using Effect = std::function<void(const Observation&)>;
  static constexpr int kStart = 0;
  static constexpr int kFinal = 1;

  explicit Automaton(std::string name) : name_(std::move(name)), states_{"S", "T"}, arcs_(2)
  {
  }
  int addState(const std::string& name)
  {
    states_.push_back(name);
    arcs_.emplace_back();
    return static_cast<int>(states_.size()) - 1;
  }
  void addArc(int from, int to, Guard guard, Action action, Effect effect = Effect(), std::string label = "")
  {
    arcs_[static_cast<size_t>(from)].push_back(
        Arc{from, to, std::move(guard), action, std::move(effect), std::move(label), 0});
  }
  Action step(const Observation& in)
  {
    if (state_ == kFinal)
      throw std::logic_error(name_ + ": stepped in its final state T");
    for (Arc& a : arcs_[static_cast<size_t>(state_)])
    {
      if (!a.guard || a.guard(in))
      {
        if (a.effect)
          a.effect(in);
        state_ = a.to;
        ++a.fired;
        return a.action;
      }
    }
    throw std::logic_error(name_ + ": no arc fires in state " + stateName());
  }
  void reset()
  {
    state_ = kStart;
  }
  bool finished() const
  {
    return state_ == kFinal;
  }
  const std::string& stateName() const
  {
    return states_[static_cast<size_t>(state_)];
  }
  const std::string& name() const
  {
    return name_;
  }
  std::string toDot() const
  {
    std::ostringstream os;
    os << "digraph \"" << name_ << "\" {\n  rankdir=LR;\n  T [shape=doublecircle];\n";
    for (const auto& from : arcs_)
    {
      for (const Arc& a : from)
      {
        os << "  \"" << states_[static_cast<size_t>(a.from)] << "\" -> \"" << states_[static_cast<size_t>(a.to)]
           << "\" [label=\"" << (a.label.empty() ? "true" : a.label) << " / " << core::toString(a.action) << "\"];\n";
      }
    }
    os << "}\n";
    return os.str();
  }

  /// Number of arcs, and how often arc `k` (in the order of toDot) fired.
  size_t arcCount() const
  {
    size_t n = 0;
    for (const auto& from : arcs_)
      n += from.size();
    return n;
  }
  int fired(size_t k)
  {
    return arc(k).fired;
  }
  /// A wrong arc k: it emits another action, or (to_other) it leads to another state.
  void breakArc(size_t k, bool to_other)
  {
    Arc& a = arc(k);
    if (to_other)
      a.to = a.to == kFinal ? kFinal + 1 : kFinal;
    else
      a.action = a.action == Action::GoFwd ? Action::GoBack : Action::GoFwd;
  }
  std::string arcName(size_t k)
  {
    const Arc& a = arc(k);
    return name_ + " " + states_[static_cast<size_t>(a.from)] + " -> " + states_[static_cast<size_t>(a.to)] + " [" +
           a.label + "]";
  }

private:
  struct Arc
  {
    int from;
    int to;
    Guard guard;
    Action action;
    Effect effect;
    std::string label;
    int fired;
  };
  Arc& arc(size_t k)
  {
    for (auto& from : arcs_)
    {
      if (k < from.size())
        return from[k];
      k -= from.size();
    }
    throw std::out_of_range("no such arc");
  }

  std::string name_;
  std::vector<std::string> states_;
  std::vector<std::vector<Arc>> arcs_;
  int state_ = kStart;
};

inline bool isLeftSide(Direction d)
{
  return d == Direction::FL || d == Direction::L;
}
inline bool isRightSide(Direction d)
{
  return d == Direction::FR || d == Direction::R;
}

/// Base of the plain behaviours: owns the automaton, which its arcs' lambdas refer to.
class Behaviour
{
public:
  explicit Behaviour(const std::string& name) : automaton_(name)
  {
  }
  virtual ~Behaviour() = default;
  Behaviour(const Behaviour&) = delete;
  Behaviour& operator=(const Behaviour&) = delete;
  Action step(const Observation& obs)
  {
    return automaton_.step(obs);
  }
  bool finished() const
  {
    return automaton_.finished();
  }
  void reset()
  {
    automaton_.reset();
  }
  Automaton& automaton()
  {
    return automaton_;
  }
  const std::string& stateName() const
  {
    return automaton_.stateName();
  }

protected:
  Automaton automaton_;
};

class Walk : public Behaviour
{
public:
  Walk(const core::WalkParams& params, core::Rng& rng) : Behaviour("Walk"), p_(params), rng_(rng)
  {
    const int run = automaton_.addState("Run");
    const int turn_l = automaton_.addState("TurnLeft");
    const int turn_r = automaton_.addState("TurnRight");
    auto counting = [this](const Observation&) { return count_ > 0; };
    auto done_left = [this](const Observation&) { return count_ == 0 && left_; };
    auto done_right = [this](const Observation&) { return count_ == 0 && !left_; };
    auto dec = [this](const Observation&) { --count_; };
    auto start_run = [this](const Observation&)
    {
      count_ = rng_.uniformInt(p_.run_min, p_.run_max) - 1;
      left_ = rng_.bernoulli(0.5);
    };
    auto start_turn = [this](const Observation&) { count_ = rng_.uniformInt(p_.turn_min, p_.turn_max) - 1; };
    automaton_.addArc(Automaton::kStart, run, {}, Action::GoFwd, start_run, "start");
    automaton_.addArc(run, run, counting, Action::GoFwd, dec, "N>0");
    automaton_.addArc(run, turn_l, done_left, Action::GoLeft, start_turn, "N=0 & RandomTurn=L");
    automaton_.addArc(run, turn_r, done_right, Action::GoRight, start_turn, "N=0 & RandomTurn=R");
    automaton_.addArc(turn_l, turn_l, counting, Action::GoLeft, dec, "N>0");
    automaton_.addArc(turn_l, run, {}, Action::GoFwd, start_run, "N=0");
    automaton_.addArc(turn_r, turn_r, counting, Action::GoRight, dec, "N>0");
    automaton_.addArc(turn_r, run, {}, Action::GoFwd, start_run, "N=0");
  }

private:
  core::WalkParams p_;
  core::Rng& rng_;
  int count_ = 0;
  bool left_ = false;
};

class Reflex : public Behaviour
{
public:
  Reflex(const core::ReflexParams& params, core::Rng& rng) : Behaviour("Reflex"), p_(params), rng_(rng)
  {
    const int back = automaton_.addState("Back");
    const int turn_l = automaton_.addState("TurnLeft");
    const int turn_r = automaton_.addState("TurnRight");
    const int fwd = automaton_.addState("Forward");
    auto blocked = [](const Observation& o) { return o.obstacle_left || o.obstacle_right; };
    auto arm = [this](const Observation& o) { this->arm(o); };
    auto backing = [this](const Observation&) { return back_ > 0; };
    auto dec_back = [this](const Observation&) { --back_; };
    auto to_left = [this](const Observation&) { return back_ == 0 && away_left_; };
    auto to_right = [this](const Observation&) { return back_ == 0 && !away_left_; };
    auto turning = [this](const Observation&) { return turn_ > 0; };
    auto dec_turn = [this](const Observation&) { --turn_; };
    auto last_fwd = [this](const Observation&) { return fwd_ <= 1; };
    auto dec_fwd = [this](const Observation&) { --fwd_; };
    automaton_.addArc(Automaton::kStart, back, blocked, Action::GoBack, arm, "IsLF | IsRF");
    automaton_.addArc(back, back, backing, Action::GoBack, dec_back, "N>0");
    automaton_.addArc(back, turn_l, to_left, Action::GoLeft, dec_turn, "N=0 & away=L");
    automaton_.addArc(back, turn_r, to_right, Action::GoRight, dec_turn, "N=0 & away=R");
    for (int t : {turn_l, turn_r})
    {
      const Action a = t == turn_l ? Action::GoLeft : Action::GoRight;
      automaton_.addArc(t, t, turning, a, dec_turn, "N>0");
      automaton_.addArc(t, back, blocked, Action::GoBack, arm, "N=0 & (IsLF | IsRF)");
      automaton_.addArc(t, Automaton::kFinal, last_fwd, Action::GoFwd, {}, "N=0 & M=1");
      automaton_.addArc(t, fwd, {}, Action::GoFwd, dec_fwd, "N=0");
    }
    automaton_.addArc(fwd, back, blocked, Action::GoBack, arm, "IsLF | IsRF");
    automaton_.addArc(fwd, Automaton::kFinal, last_fwd, Action::GoFwd, {}, "M=1");
    automaton_.addArc(fwd, fwd, {}, Action::GoFwd, dec_fwd, "M>1");
  }

private:
  void arm(const Observation& o)
  {
    back_ = rng_.uniformInt(p_.back_min, p_.back_max) - 1;
    turn_ = rng_.uniformInt(p_.turn_min, p_.turn_max);
    fwd_ = rng_.uniformInt(p_.fwd_min, p_.fwd_max);
    if (o.obstacle_left && !o.obstacle_right)
      away_left_ = false;
    else if (o.obstacle_right && !o.obstacle_left)
      away_left_ = true;
    else
      away_left_ = rng_.bernoulli(0.5);
  }
  core::ReflexParams p_;
  core::Rng& rng_;
  int back_ = 0;
  int turn_ = 0;
  int fwd_ = 0;
  bool away_left_ = false;
};

class SteerTo : public Behaviour
{
public:
  SteerTo(const std::string& name, core::SteerTo::Kind kind, std::string colour, double reach)
    : Behaviour(name), kind_(kind), colour_(std::move(colour)), reach_(reach)
  {
    const int steer = automaton_.addState("Steer");
    auto lost = [this](const Observation& o) { return find(o) == nullptr; };
    auto reached = [this](const Observation& o) { return find(o)->distance <= reach_; };
    auto ahead = [this](const Observation& o) { return find(o)->direction == Direction::F; };
    auto on_left = [this](const Observation& o) { return isLeftSide(find(o)->direction); };
    for (int s : {static_cast<int>(Automaton::kStart), steer})
    {
      automaton_.addArc(s, Automaton::kFinal, lost, Action::Stop, {}, "X not visible");
      automaton_.addArc(s, Automaton::kFinal, reached, Action::Stop, {}, "D(X) <= reach");
      automaton_.addArc(s, steer, ahead, Action::GoFwd, {}, "F(X)");
      automaton_.addArc(s, steer, on_left, Action::GoLeft, {}, "FL(X) | L(X)");
      automaton_.addArc(s, steer, {}, Action::GoRight, {}, "FR(X) | R(X)");
    }
  }

private:
  const SeenObject* find(const Observation& obs) const
  {
    return kind_ == core::SteerTo::Kind::Landmark ? obs.findLandmark(colour_) : obs.findObject(colour_);
  }
  core::SteerTo::Kind kind_;
  std::string colour_;
  double reach_;
};

class Bypass : public Behaviour
{
public:
  Bypass(bool keep_on_right, std::string colour, const core::FollowParams& params)
    : Behaviour(keep_on_right ? "BypassLeft" : "BypassRight"), keep_on_right_(keep_on_right), colour_(std::move(colour))
  {
    const int approach = automaton_.addState("Approach");
    const int swerve = automaton_.addState("Swerve");
    const int pass = automaton_.addState("Pass");
    const Action away = keep_on_right ? Action::GoLeft : Action::GoRight;
    const double far = params.bypass_far;
    const double clearance = params.bypass_clearance;
    auto x = [this](const Observation& o) { return o.findLandmark(colour_); };
    auto gone = [x](const Observation& o) { return x(o) == nullptr; };
    auto wrong_side = [this, x](const Observation& o)
    {
      const Direction d = x(o)->direction;
      return keep_on_right_ ? isLeftSide(d) : isRightSide(d);
    };
    auto ahead_far = [x, far](const Observation& o) { return x(o)->direction == Direction::F && x(o)->distance > far; };
    auto ahead = [x](const Observation& o) { return x(o)->direction == Direction::F; };
    auto too_close = [this, x, clearance](const Observation& o)
    {
      const Direction d = x(o)->direction;
      const Direction front_side = keep_on_right_ ? Direction::FR : Direction::FL;
      return d == front_side && x(o)->distance < clearance;
    };
    for (int s : {static_cast<int>(Automaton::kStart), approach, swerve, pass})
    {
      automaton_.addArc(s, Automaton::kFinal, gone, Action::GoFwd, {}, "X not visible");
      automaton_.addArc(s, swerve, wrong_side, away, {}, "X on the wrong side");
      automaton_.addArc(s, approach, ahead_far, Action::GoFwd, {}, "F(X) & D(X) > far");
      automaton_.addArc(s, swerve, ahead, away, {}, "F(X) & D(X) <= far");
      automaton_.addArc(s, swerve, too_close, away, {}, "D(X) < clearance");
      automaton_.addArc(s, pass, {}, Action::GoFwd, {}, "X on the required side");
    }
  }

private:
  bool keep_on_right_;
  std::string colour_;
};

class Around : public Behaviour
{
public:
  Around(bool left, const core::FollowParams& params) : Behaviour(left ? "AroundL" : "AroundR"), p_(params)
  {
    const int fwd = automaton_.addState("Forward");
    const int turn = automaton_.addState("Turn");
    const Action t = left ? Action::GoLeft : Action::GoRight;
    auto start = [this](const Observation&)
    {
      fwd_len_ = p_.around_fwd;
      segment_ = 0;
      count_ = fwd_len_ - 1;
    };
    auto counting = [this](const Observation&) { return count_ > 0; };
    auto dec = [this](const Observation&) { --count_; };
    auto start_turn = [this](const Observation&) { count_ = p_.around_turn - 1; };
    auto next_segment = [this](const Observation&)
    {
      if (++segment_ % p_.around_lap_segments == 0)
        fwd_len_ += p_.around_growth;
      count_ = fwd_len_ - 1;
    };
    automaton_.addArc(Automaton::kStart, fwd, {}, Action::GoFwd, start, "start");
    automaton_.addArc(fwd, fwd, counting, Action::GoFwd, dec, "N>0");
    automaton_.addArc(fwd, turn, {}, t, start_turn, "N=0");
    automaton_.addArc(turn, turn, counting, t, dec, "N>0");
    automaton_.addArc(turn, fwd, {}, Action::GoFwd, next_segment, "N=0");
  }

private:
  core::FollowParams p_;
  int count_ = 0;
  int segment_ = 0;
  int fwd_len_ = 0;
};

class WallFollow : public Behaviour
{
public:
  WallFollow(bool wall_on_right, int hug) : Behaviour(wall_on_right ? "WallFollowR" : "WallFollowL"), hug_(hug)
  {
    const int follow = automaton_.addState("Follow");
    const Action away = wall_on_right ? Action::GoLeft : Action::GoRight;
    const Action towards = wall_on_right ? Action::GoRight : Action::GoLeft;
    auto blocked = [](const Observation& o) { return o.obstacle_left || o.obstacle_right; };
    auto touch = [this](const Observation&) { free_ = 0; };
    auto hug_now = [this](const Observation&) { return free_ + 1 >= hug_; };
    auto count = [this](const Observation&) { ++free_; };
    for (int s : {static_cast<int>(Automaton::kStart), follow})
    {
      automaton_.addArc(s, follow, blocked, away, touch, "IsLF | IsRF");
      automaton_.addArc(s, follow, hug_now, towards, touch, "free for hug ticks");
      automaton_.addArc(s, follow, {}, Action::GoFwd, count, "free");
    }
  }

private:
  int hug_;
  int free_ = 0;
};

}  // namespace oracle
}  // namespace lm_nav

#endif  // LM_NAV_TEST_CORE_BEHAVIOUR_ORACLE_H
