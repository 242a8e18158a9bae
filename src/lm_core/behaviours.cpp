#include "lm_nav/core/behaviours.h"

#include <sstream>
#include <stdexcept>

namespace lm_nav
{
namespace core
{
namespace
{
void checkRange(const char* min_name, int min, const char* max_name, int max, int floor)
{
  if (min < floor)
  {
    std::ostringstream os;
    os << "parameter '" << min_name << "' = " << min << ": must be >= " << floor;
    throw std::invalid_argument(os.str());
  }
  if (max < min)
  {
    std::ostringstream os;
    os << "parameter '" << max_name << "' = " << max << ": must be >= " << min_name << " (" << min << ")";
    throw std::invalid_argument(os.str());
  }
}

void checkPositive(const char* name, double v)
{
  if (!(v > 0.0))
  {
    std::ostringstream os;
    os << "parameter '" << name << "' = " << v << ": must be > 0";
    throw std::invalid_argument(os.str());
  }
}

bool isLeftSide(Direction d)
{
  return d == Direction::FL || d == Direction::L;
}
bool isRightSide(Direction d)
{
  return d == Direction::FR || d == Direction::R;
}
}  // namespace

void WalkParams::validate() const
{
  checkRange("walk_run_min", run_min, "walk_run_max", run_max, 1);
  checkRange("walk_turn_min", turn_min, "walk_turn_max", turn_max, 1);
}

void ReflexParams::validate() const
{
  checkRange("reflex_back_min", back_min, "reflex_back_max", back_max, 1);
  checkRange("reflex_turn_min", turn_min, "reflex_turn_max", turn_max, 1);
  checkRange("reflex_fwd_min", fwd_min, "reflex_fwd_max", fwd_max, 1);
}

void FollowParams::validate() const
{
  checkPositive("moveto_reach", moveto_reach);
  checkPositive("bypass_far", bypass_far);
  checkPositive("bypass_clearance", bypass_clearance);
  checkRange("around_fwd", around_fwd, "around_fwd", around_fwd, 1);
  checkRange("around_turn", around_turn, "around_turn", around_turn, 1);
  checkRange("around_growth", around_growth, "around_growth", around_growth, 0);
  checkRange("around_lap_segments", around_lap_segments, "around_lap_segments", around_lap_segments, 1);
}

// ---------------------------------------------------------------------------------------------
Walk::Walk(const WalkParams& params, Rng& rng) : Behaviour("Walk"), p_(params), rng_(rng)
{
  p_.validate();
  const int run = automaton_.addState("Run");
  const int turn_l = automaton_.addState("TurnLeft");
  const int turn_r = automaton_.addState("TurnRight");
  auto counting = [this](const Observation&) { return count_ > 0; };
  auto done_left = [this](const Observation&) { return count_ == 0 && left_; };
  auto done_right = [this](const Observation&) { return count_ == 0 && !left_; };
  auto dec = [this](const Observation&) { --count_; };
  auto start_run = [this](const Observation&) { startRun(); };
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

void Walk::startRun()
{
  // The run includes the gofwd emitted on entering it; the turn direction (RandomTurn) is drawn now.
  count_ = rng_.uniformInt(p_.run_min, p_.run_max) - 1;
  left_ = rng_.bernoulli(0.5);
}

// ---------------------------------------------------------------------------------------------
Reflex::Reflex(const ReflexParams& params, Rng& rng) : Behaviour("Reflex"), p_(params), rng_(rng)
{
  p_.validate();
  const int back = automaton_.addState("Back");
  const int turn_l = automaton_.addState("TurnLeft");
  const int turn_r = automaton_.addState("TurnRight");
  const int fwd = automaton_.addState("Forward");
  auto blocked = [](const Observation& o) { return triggered(o); };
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
    // Still blocked after turning: back off again rather than drive into it.
    automaton_.addArc(t, back, blocked, Action::GoBack, arm, "N=0 & (IsLF | IsRF)");
    automaton_.addArc(t, Automaton::kFinal, last_fwd, Action::GoFwd, {}, "N=0 & M=1");
    automaton_.addArc(t, fwd, {}, Action::GoFwd, dec_fwd, "N=0");
  }
  automaton_.addArc(fwd, back, blocked, Action::GoBack, arm, "IsLF | IsRF");
  automaton_.addArc(fwd, Automaton::kFinal, last_fwd, Action::GoFwd, {}, "M=1");
  automaton_.addArc(fwd, fwd, {}, Action::GoFwd, dec_fwd, "M>1");
}

void Reflex::arm(const Observation& o)
{
  // Counts are drawn when the reflex fires, including the goback being emitted now.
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

// ---------------------------------------------------------------------------------------------
SteerTo::SteerTo(const std::string& name, Kind kind, std::string colour, double reach)
  : Behaviour(name), kind_(kind), colour_(std::move(colour)), reach_(reach)
{
  checkPositive("reach", reach_);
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

const SeenObject* SteerTo::find(const Observation& obs) const
{
  return kind_ == Kind::Landmark ? obs.findLandmark(colour_) : obs.findObject(colour_);
}

// ---------------------------------------------------------------------------------------------
Bypass::Bypass(bool keep_on_right, std::string colour, const FollowParams& params)
  : Behaviour(keep_on_right ? "BypassLeft" : "BypassRight"), keep_on_right_(keep_on_right), colour_(std::move(colour))
{
  params.validate();
  const int approach = automaton_.addState("Approach");
  const int swerve = automaton_.addState("Swerve");
  const int pass = automaton_.addState("Pass");
  // Turning away from X: for BypassLeft (X on the right) that is a left turn.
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

// ---------------------------------------------------------------------------------------------
Around::Around(bool left, const FollowParams& params) : Behaviour(left ? "AroundL" : "AroundR"), p_(params)
{
  p_.validate();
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
    // A widening spiral searches new ground when a circle showed nothing.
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

// ---------------------------------------------------------------------------------------------
WallFollow::WallFollow(bool wall_on_right, int hug)
  : Behaviour(wall_on_right ? "WallFollowR" : "WallFollowL"), wall_on_right_(wall_on_right), hug_(hug)
{
  checkRange("wall_hug", hug_, "wall_hug", hug_, 1);
  const int follow = automaton_.addState("Follow");
  const Action away = wall_on_right ? Action::GoLeft : Action::GoRight;
  const Action towards = wall_on_right ? Action::GoRight : Action::GoLeft;
  auto blocked = [](const Observation& o) { return Reflex::triggered(o); };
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

// ---------------------------------------------------------------------------------------------
GoalArbiter::GoalArbiter(const ReflexParams& reflex, Rng& rng, std::string goal_colour, double reach)
  : reflex_(reflex, rng),
    end_of_path_("EndOfPath", SteerTo::Kind::Object, goal_colour, reach),
    goal_colour_(std::move(goal_colour)),
    reach_(reach)
{
  if (goal_colour_.empty())
    throw std::invalid_argument("parameter 'goal_colour' is empty");
}

Behaviour* GoalArbiter::select(const Observation& obs)
{
  // A behaviour that reached T last tick starts afresh (kept in T until now so traces show it).
  if (reflex_.finished())
    reflex_.reset();
  if (end_of_path_.finished())
    end_of_path_.reset();
  const SeenObject* goal = obs.findObject(goal_colour_);
  Behaviour* next = nullptr;
  if (goal && goal->distance <= reach_)
    next = &end_of_path_;
  else if (reflex_.automaton().state() != Automaton::kStart || Reflex::triggered(obs))
    next = &reflex_;
  else if (goal)
    next = &end_of_path_;
  if (next != &end_of_path_)
    end_of_path_.reset();
  return next;
}

bool GoalArbiter::arrived(const Behaviour* chosen, const Observation& obs) const
{
  const SeenObject* goal = obs.findObject(goal_colour_);
  return chosen == &end_of_path_ && end_of_path_.finished() && goal && goal->distance <= reach_;
}

}  // namespace core
}  // namespace lm_nav
