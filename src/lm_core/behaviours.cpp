#include "lm_nav/core/behaviours.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "lm_nav/core/param_text.h"

namespace lm_nav
{
namespace core
{
namespace
{
void checkRange(const char* min_name, int min, const char* max_name, int max, int floor)
{
  if (min < floor)
    throw std::invalid_argument(paramError(min_name, min, "must be >= " + std::to_string(floor)));
  if (max < min)
    throw std::invalid_argument(
        paramError(max_name, max, std::string("must be >= ") + min_name + " (" + std::to_string(min) + ")"));
}

void checkPositive(const char* name, double v)
{
  if (!(v > 0.0))
    throw std::invalid_argument(paramError(name, v, "must be > 0"));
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
  checkPositive("turn_step", turn_step_deg);
}

const char* toString(AroundShape s)
{
  switch (s)
  {
    case AroundShape::Spiral:
      return "spiral";
    case AroundShape::Closed:
      return "closed";
    case AroundShape::Expected:
      return "expected";
  }
  return "?";
}

// Each behaviour's guards and effects by number: the arcs of its table name them, its step says
// what they mean. The tables are built once (function-local statics) and never change.
namespace
{
using Table = AutomatonTable;
constexpr int kS = Table::kStart;
constexpr int kT = Table::kFinal;
constexpr int kAlways = Table::kAlways;
constexpr int kNothing = Table::kNothing;

namespace walk
{
enum Guard
{
  Counting,
  DoneLeft,
  DoneRight
};
enum Effect
{
  Dec,
  StartRun,
  StartTurn
};

Table table()
{
  Table t("Walk");
  const int run = t.addState("Run");
  const int turn_l = t.addState("TurnLeft");
  const int turn_r = t.addState("TurnRight");
  t.addArc(kS, run, kAlways, Action::GoFwd, StartRun, "start");
  t.addArc(run, run, Counting, Action::GoFwd, Dec, "N>0");
  t.addArc(run, turn_l, DoneLeft, Action::GoLeft, StartTurn, "N=0 & RandomTurn=L");
  t.addArc(run, turn_r, DoneRight, Action::GoRight, StartTurn, "N=0 & RandomTurn=R");
  t.addArc(turn_l, turn_l, Counting, Action::GoLeft, Dec, "N>0");
  t.addArc(turn_l, run, kAlways, Action::GoFwd, StartRun, "N=0");
  t.addArc(turn_r, turn_r, Counting, Action::GoRight, Dec, "N>0");
  t.addArc(turn_r, run, kAlways, Action::GoFwd, StartRun, "N=0");
  return t;
}

const Table& shared()
{
  static const Table t = table();
  return t;
}
}  // namespace walk

namespace reflex
{
enum Guard
{
  Blocked,
  Backing,
  ToLeft,
  ToRight,
  Turning,
  LastFwd
};
enum Effect
{
  Arm,
  DecBack,
  DecTurn,
  DecFwd
};

Table table()
{
  Table t("Reflex");
  const int back = t.addState("Back");
  const int turn_l = t.addState("TurnLeft");
  const int turn_r = t.addState("TurnRight");
  const int fwd = t.addState("Forward");
  t.addArc(kS, back, Blocked, Action::GoBack, Arm, "IsLF | IsRF");
  t.addArc(back, back, Backing, Action::GoBack, DecBack, "N>0");
  t.addArc(back, turn_l, ToLeft, Action::GoLeft, DecTurn, "N=0 & away=L");
  t.addArc(back, turn_r, ToRight, Action::GoRight, DecTurn, "N=0 & away=R");
  for (int s : {turn_l, turn_r})
  {
    const Action a = s == turn_l ? Action::GoLeft : Action::GoRight;
    t.addArc(s, s, Turning, a, DecTurn, "N>0");
    // Still blocked after turning: back off again rather than drive into it.
    t.addArc(s, back, Blocked, Action::GoBack, Arm, "N=0 & (IsLF | IsRF)");
    t.addArc(s, kT, LastFwd, Action::GoFwd, kNothing, "N=0 & M=1");
    t.addArc(s, fwd, kAlways, Action::GoFwd, DecFwd, "N=0");
  }
  t.addArc(fwd, back, Blocked, Action::GoBack, Arm, "IsLF | IsRF");
  t.addArc(fwd, kT, LastFwd, Action::GoFwd, kNothing, "M=1");
  t.addArc(fwd, fwd, kAlways, Action::GoFwd, DecFwd, "M>1");
  return t;
}

const Table& shared()
{
  static const Table t = table();
  return t;
}
}  // namespace reflex

namespace steer
{
enum Guard
{
  Lost,
  Reached,
  Ahead,
  OnLeft
};

Table table(const std::string& name)
{
  Table t(name);
  const int steering = t.addState("Steer");
  for (int s : {kS, steering})
  {
    t.addArc(s, kT, Lost, Action::Stop, kNothing, "X not visible");
    t.addArc(s, kT, Reached, Action::Stop, kNothing, "D(X) <= reach");
    t.addArc(s, steering, Ahead, Action::GoFwd, kNothing, "F(X)");
    t.addArc(s, steering, OnLeft, Action::GoLeft, kNothing, "FL(X) | L(X)");
    t.addArc(s, steering, kAlways, Action::GoRight, kNothing, "FR(X) | R(X)");
  }
  return t;
}

/// The table of the names the robots use, shared; nullptr for any other name.
const Table* shared(const std::string& name)
{
  static const Table move_to = table("MoveTo");
  static const Table end_of_path = table("EndOfPath");
  if (name == move_to.name())
    return &move_to;
  if (name == end_of_path.name())
    return &end_of_path;
  return nullptr;
}
}  // namespace steer

namespace bypass
{
enum Guard
{
  Gone,
  WrongSide,
  AheadFar,
  Ahead,
  TooClose
};

Table table(bool keep_on_right)
{
  Table t(keep_on_right ? "BypassLeft" : "BypassRight");
  const int approach = t.addState("Approach");
  const int swerve = t.addState("Swerve");
  const int pass = t.addState("Pass");
  // Turning away from X: for BypassLeft (X on the right) that is a left turn.
  const Action away = keep_on_right ? Action::GoLeft : Action::GoRight;
  for (int s : {kS, approach, swerve, pass})
  {
    t.addArc(s, kT, Gone, Action::GoFwd, kNothing, "X not visible");
    t.addArc(s, swerve, WrongSide, away, kNothing, "X on the wrong side");
    t.addArc(s, approach, AheadFar, Action::GoFwd, kNothing, "F(X) & D(X) > far");
    t.addArc(s, swerve, Ahead, away, kNothing, "F(X) & D(X) <= far");
    t.addArc(s, swerve, TooClose, away, kNothing, "D(X) < clearance");
    t.addArc(s, pass, kAlways, Action::GoFwd, kNothing, "X on the required side");
  }
  return t;
}

const Table& shared(bool keep_on_right)
{
  static const Table left = table(true);
  static const Table right = table(false);
  return keep_on_right ? left : right;
}
}  // namespace bypass

namespace around
{
enum Guard
{
  Counting
};
enum Effect
{
  Start,
  Dec,
  StartTurn,
  NextSegment
};

Table table(bool left)
{
  Table t(left ? "AroundL" : "AroundR");
  const int fwd = t.addState("Forward");
  const int turn = t.addState("Turn");
  const Action a = left ? Action::GoLeft : Action::GoRight;
  t.addArc(kS, fwd, kAlways, Action::GoFwd, Start, "start");
  t.addArc(fwd, fwd, Counting, Action::GoFwd, Dec, "N>0");
  t.addArc(fwd, turn, kAlways, a, StartTurn, "N=0");
  t.addArc(turn, turn, Counting, a, Dec, "N>0");
  t.addArc(turn, fwd, kAlways, Action::GoFwd, NextSegment, "N=0");
  return t;
}

const Table& shared(bool left)
{
  static const Table l = table(true);
  static const Table r = table(false);
  return left ? l : r;
}
}  // namespace around

namespace around_place
{
enum Guard
{
  TurnIn,
  TurnOut
};
enum Effect
{
  Track
};

Table table(bool left)
{
  Table t(left ? "AroundL" : "AroundR");
  const int fwd = t.addState("Forward");
  const int in = t.addState("In");
  const int out = t.addState("Out");
  const Action towards = left ? Action::GoLeft : Action::GoRight;
  const Action away = left ? Action::GoRight : Action::GoLeft;
  for (int s : {kS, fwd, in, out})
  {
    t.addArc(s, in, TurnIn, towards, Track, "tangent on the centre's side");
    t.addArc(s, out, TurnOut, away, Track, "tangent on the other side");
    t.addArc(s, fwd, kAlways, Action::GoFwd, Track, "on the tangent");
  }
  return t;
}

const Table& shared(bool left)
{
  static const Table l = table(true);
  static const Table r = table(false);
  return left ? l : r;
}
}  // namespace around_place

namespace wall
{
enum Guard
{
  Blocked,
  HugNow
};
enum Effect
{
  Touch,
  Count
};

Table table(bool wall_on_right)
{
  Table t(wall_on_right ? "WallFollowR" : "WallFollowL");
  const int follow = t.addState("Follow");
  const Action away = wall_on_right ? Action::GoLeft : Action::GoRight;
  const Action towards = wall_on_right ? Action::GoRight : Action::GoLeft;
  for (int s : {kS, follow})
  {
    t.addArc(s, follow, Blocked, away, Touch, "IsLF | IsRF");
    t.addArc(s, follow, HugNow, towards, Touch, "free for hug ticks");
    t.addArc(s, follow, kAlways, Action::GoFwd, Count, "free");
  }
  return t;
}

const Table& shared(bool wall_on_right)
{
  static const Table r = table(true);
  static const Table l = table(false);
  return wall_on_right ? r : l;
}
}  // namespace wall
}  // namespace

// ---------------------------------------------------------------------------------------------
Walk::Walk(const WalkParams& params, Rng& rng) : Behaviour(walk::shared()), p_(params), rng_(rng)
{
  p_.validate();
}

Action Walk::step(const Observation&)
{
  auto holds = [this](int guard)
  {
    switch (guard)
    {
      case walk::Counting:
        return count_ > 0;
      case walk::DoneLeft:
        return count_ == 0 && left_;
      case walk::DoneRight:
        return count_ == 0 && !left_;
    }
    return false;
  };
  auto apply = [this](int effect)
  {
    switch (effect)
    {
      case walk::Dec:
        --count_;
        break;
      case walk::StartRun:
        startRun();
        break;
      case walk::StartTurn:
        count_ = rng_.uniformInt(p_.turn_min, p_.turn_max) - 1;
        break;
    }
  };
  return automaton_.step(holds, apply);
}

void Walk::startRun()
{
  // The run includes the gofwd emitted on entering it; the turn direction (RandomTurn) is drawn now.
  count_ = rng_.uniformInt(p_.run_min, p_.run_max) - 1;
  left_ = rng_.bernoulli(0.5);
}

// ---------------------------------------------------------------------------------------------
Reflex::Reflex(const ReflexParams& params, Rng& rng) : Behaviour(reflex::shared()), p_(params), rng_(rng)
{
  p_.validate();
}

Action Reflex::step(const Observation& obs)
{
  auto holds = [this, &obs](int guard)
  {
    switch (guard)
    {
      case reflex::Blocked:
        return triggered(obs);
      case reflex::Backing:
        return back_ > 0;
      case reflex::ToLeft:
        return back_ == 0 && away_left_;
      case reflex::ToRight:
        return back_ == 0 && !away_left_;
      case reflex::Turning:
        return turn_ > 0;
      case reflex::LastFwd:
        return fwd_ <= 1;
    }
    return false;
  };
  auto apply = [this, &obs](int effect)
  {
    switch (effect)
    {
      case reflex::Arm:
        arm(obs);
        break;
      case reflex::DecBack:
        --back_;
        break;
      case reflex::DecTurn:
        --turn_;
        break;
      case reflex::DecFwd:
        --fwd_;
        break;
    }
  };
  return automaton_.step(holds, apply);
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
  : SteerTo(steer::shared(name), name, kind, std::move(colour), reach)
{
}

SteerTo::SteerTo(const AutomatonTable* shared, const std::string& name, Kind kind, std::string colour, double reach)
  : Behaviour(shared, shared ? nullptr : std::make_unique<const AutomatonTable>(steer::table(name))),
    kind_(kind),
    colour_(std::move(colour)),
    reach_(reach)
{
  checkPositive("reach", reach_);
}

Action SteerTo::step(const Observation& obs)
{
  // X looked up once a tick: every guard after the first asks about the same X.
  const SeenObject* x = kind_ == Kind::Landmark ? obs.findLandmark(colour_) : obs.findObject(colour_);
  auto holds = [this, x](int guard)
  {
    switch (guard)
    {
      case steer::Lost:
        return x == nullptr;
      case steer::Reached:
        return x->distance <= reach_;
      case steer::Ahead:
        return x->direction == Direction::F;
      case steer::OnLeft:
        return isLeftSide(x->direction);
    }
    return false;
  };
  return automaton_.step(holds, [](int) {});
}

// ---------------------------------------------------------------------------------------------
Bypass::Bypass(bool keep_on_right, std::string colour, const FollowParams& params)
  : Behaviour(bypass::shared(keep_on_right)),
    keep_on_right_(keep_on_right),
    colour_(std::move(colour)),
    far_(params.bypass_far),
    clearance_(params.bypass_clearance)
{
  params.validate();
}

Action Bypass::step(const Observation& obs)
{
  const SeenObject* x = obs.findLandmark(colour_);
  auto holds = [this, x](int guard)
  {
    switch (guard)
    {
      case bypass::Gone:
        return x == nullptr;
      case bypass::WrongSide:
        return keep_on_right_ ? isLeftSide(x->direction) : isRightSide(x->direction);
      case bypass::AheadFar:
        return x->direction == Direction::F && x->distance > far_;
      case bypass::Ahead:
        return x->direction == Direction::F;
      case bypass::TooClose:
        return x->direction == (keep_on_right_ ? Direction::FR : Direction::FL) && x->distance < clearance_;
    }
    return false;
  };
  return automaton_.step(holds, [](int) {});
}

// ---------------------------------------------------------------------------------------------
Around::Around(bool left, const FollowParams& params) : Behaviour(around::shared(left)), p_(params)
{
  p_.validate();
}

Action Around::step(const Observation&)
{
  auto holds = [this](int guard) { return guard == around::Counting && count_ > 0; };
  auto apply = [this](int effect)
  {
    switch (effect)
    {
      case around::Start:
        fwd_len_ = p_.around_fwd;
        segment_ = 0;
        count_ = fwd_len_ - 1;
        break;
      case around::Dec:
        --count_;
        break;
      case around::StartTurn:
        count_ = p_.around_turn - 1;
        break;
      case around::NextSegment:
        // A widening spiral searches new ground when a circle showed nothing.
        if (++segment_ % p_.around_lap_segments == 0 && p_.around != AroundShape::Closed)
          fwd_len_ += p_.around_growth;
        count_ = fwd_len_ - 1;
        break;
    }
  };
  return automaton_.step(holds, apply);
}

// ---------------------------------------------------------------------------------------------
namespace
{
constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

/// `deg` in (-180, 180].
double wrapDeg(double deg)
{
  deg = std::fmod(deg, 360.0);
  if (deg > 180.0)
    deg -= 360.0;
  else if (deg <= -180.0)
    deg += 360.0;
  return deg;
}
}  // namespace

void Odometry::update(Action last, bool bumped, double turn_step_deg)
{
  switch (last)
  {
    case Action::GoFwd:
    case Action::GoBack:
      if (!bumped)
      {
        const double sign = last == Action::GoFwd ? 1.0 : -1.0;
        x += sign * std::cos(heading_deg * kDegToRad);
        y += sign * std::sin(heading_deg * kDegToRad);
      }
      break;
    case Action::GoLeft:
      heading_deg = std::fmod(heading_deg + turn_step_deg, 360.0);
      break;
    case Action::GoRight:
      heading_deg = std::fmod(heading_deg - turn_step_deg + 360.0, 360.0);
      break;
    case Action::Stop:
      break;
  }
}

void Odometry::locate(double bearing_deg, double distance, double& ox, double& oy) const
{
  const double a = (heading_deg + bearing_deg - 90.0) * kDegToRad;
  ox = x + distance * std::cos(a);
  oy = y + distance * std::sin(a);
}

AroundPlace::AroundPlace(bool left, double cx, double cy, const Odometry& odometry, const FollowParams& params)
  : Behaviour(around_place::shared(left)), left_(left), cx_(cx), cy_(cy), odo_(odometry), p_(params)
{
  p_.validate();
}

double AroundPlace::headingError() const
{
  const double dx = odo_.x - cx_;
  const double dy = odo_.y - cy_;
  const double rho = std::hypot(dx, dy);
  if (rho < 1e-9)
    return 0.0;  // on the centre: any way out is as good
  // The tangent of the circle (left: anticlockwise round the centre), bent towards the circle by
  // 15 degrees a cell off it, at most 60: the robot closes on its circle within a few ticks.
  const double tangent = std::atan2(dy, dx) / kDegToRad + (left_ ? 90.0 : -90.0);
  const double bend = std::clamp((rho - radius_) * 15.0, -60.0, 60.0);
  return wrapDeg(tangent + (left_ ? bend : -bend) - odo_.heading_deg);
}

void AroundPlace::track()
{
  const double angle = std::atan2(odo_.y - cy_, odo_.x - cx_) / kDegToRad;
  // The signed turn round the centre in the circle's direction: a lap is 360 of it.
  const double turned = wrapDeg(angle - angle_) * (left_ ? 1.0 : -1.0);
  angle_ = angle;
  swept_ += turned;
  if (swept_ >= 360.0)
  {
    swept_ -= 360.0;
    ++laps_;
    radius_ += p_.around_growth;
  }
}

Action AroundPlace::step(const Observation&)
{
  if (radius_ < 0.0)
  {
    radius_ = std::max(kMinRadius, std::hypot(odo_.x - cx_, odo_.y - cy_));
    angle_ = std::atan2(odo_.y - cy_, odo_.x - cx_) / kDegToRad;
  }
  const double half = p_.turn_step_deg / 2.0;
  const double error = headingError();
  auto holds = [this, error, half](int guard)
  {
    const double towards = left_ ? error : -error;  // > 0: the tangent lies on the centre's side
    return guard == around_place::TurnIn ? towards > half : towards < -half;
  };
  auto apply = [this](int) { track(); };
  return automaton_.step(holds, apply);
}

// ---------------------------------------------------------------------------------------------
WallFollow::WallFollow(bool wall_on_right, int hug)
  : Behaviour(wall::shared(wall_on_right)), wall_on_right_(wall_on_right), hug_(hug)
{
  checkRange("wall_hug", hug_, "wall_hug", hug_, 1);
}

Action WallFollow::step(const Observation& obs)
{
  auto holds = [this, &obs](int guard)
  {
    switch (guard)
    {
      case wall::Blocked:
        return Reflex::triggered(obs);
      case wall::HugNow:
        return free_ + 1 >= hug_;
    }
    return false;
  };
  auto apply = [this](int effect)
  {
    switch (effect)
    {
      case wall::Touch:
        free_ = 0;
        break;
      case wall::Count:
        ++free_;
        break;
    }
  };
  return automaton_.step(holds, apply);
}

// ---------------------------------------------------------------------------------------------
GoalArbiter::GoalArbiter(const ReflexParams& reflex, Rng& rng, std::string goal_colour, double reach, int arrive_after)
  : reflex_(reflex, rng),
    end_of_path_("EndOfPath", SteerTo::Kind::Object, goal_colour, reach),
    goal_colour_(std::move(goal_colour)),
    reach_(reach),
    arrive_after_(arrive_after)
{
  if (goal_colour_.empty())
    throw std::invalid_argument(paramName("goal_colour") + " is empty");
  checkRange("arrive_after", arrive_after_, "arrive_after", arrive_after_, 1);
}

Behaviour* GoalArbiter::select(const Observation& obs)
{
  // A behaviour that reached T last tick starts afresh (kept in T until now so traces show it).
  if (reflex_.finished())
    reflex_.reset();
  if (end_of_path_.finished())
    end_of_path_.reset();
  const SeenObject* goal = obs.findObject(goal_colour_);
  in_reach_ = goal && goal->distance <= reach_ ? in_reach_ + 1 : 0;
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
  return chosen == &end_of_path_ && end_of_path_.finished() && goal && goal->distance <= reach_ &&
         in_reach_ >= arrive_after_;
}

}  // namespace core
}  // namespace lm_nav
