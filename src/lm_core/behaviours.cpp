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

// Each behaviour's table is built once (a function-local static) and never changes; its arcs carry
// their guards and effects, lambdas over the behaviour's own members.
namespace
{
constexpr int kS = AutomatonTable::kStart;
constexpr int kT = AutomatonTable::kFinal;
}  // namespace

// ---------------------------------------------------------------------------------------------
const ArcTable<Walk>& Walk::table()
{
  static const ArcTable<Walk> shared = []
  {
    ArcTable<Walk> t("Walk");
    const int run = t.addState("Run");
    const int turn_l = t.addState("TurnLeft");
    const int turn_r = t.addState("TurnRight");
    const Guard<Walk> counting{"N>0", [](const Walk& w, const Observation&) { return w.count_ > 0; }};
    const Guard<Walk> done_left{"N=0 & RandomTurn=L",
                                [](const Walk& w, const Observation&) { return w.count_ == 0 && w.left_; }};
    const Guard<Walk> done_right{"N=0 & RandomTurn=R",
                                 [](const Walk& w, const Observation&) { return w.count_ == 0 && !w.left_; }};
    const Effect<Walk> dec = [](Walk& w, const Observation&) { --w.count_; };
    const Effect<Walk> start_run = [](Walk& w, const Observation&) { w.startRun(); };
    const Effect<Walk> start_turn = [](Walk& w, const Observation&)
    { w.count_ = w.rng_.uniformInt(w.p_.turn_min, w.p_.turn_max) - 1; };
    t.addArc(kS, run, {"start", nullptr}, Action::GoFwd, start_run);
    t.addArc(run, run, counting, Action::GoFwd, dec);
    t.addArc(run, turn_l, done_left, Action::GoLeft, start_turn);
    t.addArc(run, turn_r, done_right, Action::GoRight, start_turn);
    t.addArc(turn_l, turn_l, counting, Action::GoLeft, dec);
    t.addArc(turn_l, run, {"N=0", nullptr}, Action::GoFwd, start_run);
    t.addArc(turn_r, turn_r, counting, Action::GoRight, dec);
    t.addArc(turn_r, run, {"N=0", nullptr}, Action::GoFwd, start_run);
    return t;
  }();
  return shared;
}

Walk::Walk(const WalkParams& params, Rng& rng) : Behaviour(table()), p_(params), rng_(rng)
{
  p_.validate();
}

Action Walk::step(const Observation& obs)
{
  return automaton_.step(*this, obs);
}

void Walk::startRun()
{
  // The run includes the gofwd emitted on entering it; the turn direction (RandomTurn) is drawn now.
  count_ = rng_.uniformInt(p_.run_min, p_.run_max) - 1;
  left_ = rng_.bernoulli(0.5);
}

// ---------------------------------------------------------------------------------------------
const ArcTable<Reflex>& Reflex::table()
{
  static const ArcTable<Reflex> shared = []
  {
    ArcTable<Reflex> t("Reflex");
    const int back = t.addState("Back");
    const int turn_l = t.addState("TurnLeft");
    const int turn_r = t.addState("TurnRight");
    const int fwd = t.addState("Forward");
    const auto blocked = [](const Reflex&, const Observation& o) { return triggered(o); };
    const auto last_fwd = [](const Reflex& r, const Observation&) { return r.fwd_ <= 1; };
    const Effect<Reflex> arm = [](Reflex& r, const Observation& o) { r.arm(o); };
    const Effect<Reflex> dec_back = [](Reflex& r, const Observation&) { --r.back_; };
    const Effect<Reflex> dec_turn = [](Reflex& r, const Observation&) { --r.turn_; };
    const Effect<Reflex> dec_fwd = [](Reflex& r, const Observation&) { --r.fwd_; };
    t.addArc(kS, back, {"IsLF | IsRF", blocked}, Action::GoBack, arm);
    t.addArc(back, back, {"N>0", [](const Reflex& r, const Observation&) { return r.back_ > 0; }}, Action::GoBack,
             dec_back);
    t.addArc(back, turn_l,
             {"N=0 & away=L", [](const Reflex& r, const Observation&) { return r.back_ == 0 && r.away_left_; }},
             Action::GoLeft, dec_turn);
    t.addArc(back, turn_r,
             {"N=0 & away=R", [](const Reflex& r, const Observation&) { return r.back_ == 0 && !r.away_left_; }},
             Action::GoRight, dec_turn);
    for (int s : {turn_l, turn_r})
    {
      const Action a = s == turn_l ? Action::GoLeft : Action::GoRight;
      t.addArc(s, s, {"N>0", [](const Reflex& r, const Observation&) { return r.turn_ > 0; }}, a, dec_turn);
      // Still blocked after turning: back off again rather than drive into it.
      t.addArc(s, back, {"N=0 & (IsLF | IsRF)", blocked}, Action::GoBack, arm);
      t.addArc(s, kT, {"N=0 & M=1", last_fwd}, Action::GoFwd);
      t.addArc(s, fwd, {"N=0", nullptr}, Action::GoFwd, dec_fwd);
    }
    t.addArc(fwd, back, {"IsLF | IsRF", blocked}, Action::GoBack, arm);
    t.addArc(fwd, kT, {"M=1", last_fwd}, Action::GoFwd);
    t.addArc(fwd, fwd, {"M>1", nullptr}, Action::GoFwd, dec_fwd);
    return t;
  }();
  return shared;
}

Reflex::Reflex(const ReflexParams& params, Rng& rng) : Behaviour(table()), p_(params), rng_(rng)
{
  p_.validate();
}

Action Reflex::step(const Observation& obs)
{
  return automaton_.step(*this, obs);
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
ArcTable<SteerTo> SteerTo::makeTable(const std::string& name)
{
  ArcTable<SteerTo> t(name);
  const int steering = t.addState("Steer");
  for (int s : {kS, steering})
  {
    t.addArc(s, kT, {"X not visible", [](const SteerTo& b, const Observation&) { return b.x_ == nullptr; }},
             Action::Stop);
    t.addArc(s, kT, {"D(X) <= reach", [](const SteerTo& b, const Observation&) { return b.x_->distance <= b.reach_; }},
             Action::Stop);
    t.addArc(s, steering,
             {"F(X)", [](const SteerTo& b, const Observation&) { return b.x_->direction == Direction::F; }},
             Action::GoFwd);
    t.addArc(s, steering,
             {"FL(X) | L(X)", [](const SteerTo& b, const Observation&) { return isLeftSide(b.x_->direction); }},
             Action::GoLeft);
    t.addArc(s, steering, {"FR(X) | R(X)", nullptr}, Action::GoRight);
  }
  return t;
}

const ArcTable<SteerTo>* SteerTo::sharedTable(const std::string& name)
{
  static const ArcTable<SteerTo> move_to = makeTable("MoveTo");
  static const ArcTable<SteerTo> end_of_path = makeTable("EndOfPath");
  if (name == move_to.name())
    return &move_to;
  if (name == end_of_path.name())
    return &end_of_path;
  return nullptr;
}

SteerTo::SteerTo(const std::string& name, Kind kind, std::string colour, double reach)
  : SteerTo(sharedTable(name), name, kind, std::move(colour), reach)
{
}

SteerTo::SteerTo(const AutomatonTable* shared, const std::string& name, Kind kind, std::string colour, double reach)
  : Behaviour(shared, shared ? nullptr : std::make_unique<const ArcTable<SteerTo>>(makeTable(name))),
    kind_(kind),
    colour_(std::move(colour)),
    reach_(reach)
{
  checkPositive("reach", reach_);
}

Action SteerTo::step(const Observation& obs)
{
  // X looked up once a tick: every guard after the first asks about the same X.
  x_ = kind_ == Kind::Landmark ? obs.findLandmark(colour_) : obs.findObject(colour_);
  return automaton_.step(*this, obs);
}

// ---------------------------------------------------------------------------------------------
ArcTable<Bypass> Bypass::makeTable(bool keep_on_right)
{
  ArcTable<Bypass> t(keep_on_right ? "BypassLeft" : "BypassRight");
  const int approach = t.addState("Approach");
  const int swerve = t.addState("Swerve");
  const int pass = t.addState("Pass");
  // Turning away from X: for BypassLeft (X on the right) that is a left turn.
  const Action away = keep_on_right ? Action::GoLeft : Action::GoRight;
  const Guard<Bypass> gone{"X not visible", [](const Bypass& b, const Observation&) { return b.x_ == nullptr; }};
  const Guard<Bypass> wrong_side{"X on the wrong side", [](const Bypass& b, const Observation&) {
                                   return b.keep_on_right_ ? isLeftSide(b.x_->direction) : isRightSide(b.x_->direction);
                                 }};
  const Guard<Bypass> ahead_far{"F(X) & D(X) > far", [](const Bypass& b, const Observation&)
                                { return b.x_->direction == Direction::F && b.x_->distance > b.far_; }};
  const Guard<Bypass> ahead{"F(X) & D(X) <= far",
                            [](const Bypass& b, const Observation&) { return b.x_->direction == Direction::F; }};
  const Guard<Bypass> too_close{"D(X) < clearance", [](const Bypass& b, const Observation&) {
                                  return b.x_->direction == (b.keep_on_right_ ? Direction::FR : Direction::FL) &&
                                         b.x_->distance < b.clearance_;
                                }};
  for (int s : {kS, approach, swerve, pass})
  {
    t.addArc(s, kT, gone, Action::GoFwd);
    t.addArc(s, swerve, wrong_side, away);
    t.addArc(s, approach, ahead_far, Action::GoFwd);
    t.addArc(s, swerve, ahead, away);
    t.addArc(s, swerve, too_close, away);
    t.addArc(s, pass, {"X on the required side", nullptr}, Action::GoFwd);
  }
  return t;
}

const ArcTable<Bypass>& Bypass::table(bool keep_on_right)
{
  static const ArcTable<Bypass> left = makeTable(true);
  static const ArcTable<Bypass> right = makeTable(false);
  return keep_on_right ? left : right;
}

Bypass::Bypass(bool keep_on_right, std::string colour, const FollowParams& params)
  : Behaviour(table(keep_on_right)),
    keep_on_right_(keep_on_right),
    colour_(std::move(colour)),
    far_(params.bypass_far),
    clearance_(params.bypass_clearance)
{
  params.validate();
}

Action Bypass::step(const Observation& obs)
{
  x_ = obs.findLandmark(colour_);
  return automaton_.step(*this, obs);
}

// ---------------------------------------------------------------------------------------------
ArcTable<Around> Around::makeTable(bool left)
{
  ArcTable<Around> t(left ? "AroundL" : "AroundR");
  const int fwd = t.addState("Forward");
  const int turn = t.addState("Turn");
  const Action a = left ? Action::GoLeft : Action::GoRight;
  const Guard<Around> counting{"N>0", [](const Around& b, const Observation&) { return b.count_ > 0; }};
  const Effect<Around> dec = [](Around& b, const Observation&) { --b.count_; };
  const Effect<Around> start = [](Around& b, const Observation&)
  {
    b.fwd_len_ = b.p_.around_fwd;
    b.segment_ = 0;
    b.count_ = b.fwd_len_ - 1;
  };
  const Effect<Around> start_turn = [](Around& b, const Observation&) { b.count_ = b.p_.around_turn - 1; };
  const Effect<Around> next_segment = [](Around& b, const Observation&)
  {
    // A widening spiral searches new ground when a circle showed nothing.
    if (++b.segment_ % b.p_.around_lap_segments == 0 && b.p_.around != AroundShape::Closed)
      b.fwd_len_ += b.p_.around_growth;
    b.count_ = b.fwd_len_ - 1;
  };
  t.addArc(kS, fwd, {"start", nullptr}, Action::GoFwd, start);
  t.addArc(fwd, fwd, counting, Action::GoFwd, dec);
  t.addArc(fwd, turn, {"N=0", nullptr}, a, start_turn);
  t.addArc(turn, turn, counting, a, dec);
  t.addArc(turn, fwd, {"N=0", nullptr}, Action::GoFwd, next_segment);
  return t;
}

const ArcTable<Around>& Around::table(bool left)
{
  static const ArcTable<Around> l = makeTable(true);
  static const ArcTable<Around> r = makeTable(false);
  return left ? l : r;
}

Around::Around(bool left, const FollowParams& params) : Behaviour(table(left)), p_(params)
{
  p_.validate();
}

Action Around::step(const Observation& obs)
{
  return automaton_.step(*this, obs);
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

ArcTable<AroundPlace> AroundPlace::makeTable(bool left)
{
  ArcTable<AroundPlace> t(left ? "AroundL" : "AroundR");
  const int fwd = t.addState("Forward");
  const int in = t.addState("In");
  const int out = t.addState("Out");
  const Action towards = left ? Action::GoLeft : Action::GoRight;
  const Action away = left ? Action::GoRight : Action::GoLeft;
  const Effect<AroundPlace> track = [](AroundPlace& b, const Observation&) { b.track(); };
  for (int s : {kS, fwd, in, out})
  {
    t.addArc(s, in,
             {"tangent on the centre's side",
              [](const AroundPlace& b, const Observation&) { return b.towards_ > b.p_.turn_step_deg / 2.0; }},
             towards, track);
    t.addArc(s, out,
             {"tangent on the other side",
              [](const AroundPlace& b, const Observation&) { return b.towards_ < -b.p_.turn_step_deg / 2.0; }},
             away, track);
    t.addArc(s, fwd, {"on the tangent", nullptr}, Action::GoFwd, track);
  }
  return t;
}

const ArcTable<AroundPlace>& AroundPlace::table(bool left)
{
  static const ArcTable<AroundPlace> l = makeTable(true);
  static const ArcTable<AroundPlace> r = makeTable(false);
  return left ? l : r;
}

AroundPlace::AroundPlace(bool left, double cx, double cy, const Odometry& odometry, const FollowParams& params)
  : Behaviour(table(left)), left_(left), cx_(cx), cy_(cy), odo_(odometry), p_(params)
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

Action AroundPlace::step(const Observation& obs)
{
  if (radius_ < 0.0)
  {
    radius_ = std::max(kMinRadius, std::hypot(odo_.x - cx_, odo_.y - cy_));
    angle_ = std::atan2(odo_.y - cy_, odo_.x - cx_) / kDegToRad;
  }
  const double error = headingError();
  towards_ = left_ ? error : -error;
  return automaton_.step(*this, obs);
}

// ---------------------------------------------------------------------------------------------
ArcTable<WallFollow> WallFollow::makeTable(bool wall_on_right)
{
  ArcTable<WallFollow> t(wall_on_right ? "WallFollowR" : "WallFollowL");
  const int follow = t.addState("Follow");
  const Action away = wall_on_right ? Action::GoLeft : Action::GoRight;
  const Action towards = wall_on_right ? Action::GoRight : Action::GoLeft;
  const Effect<WallFollow> touch = [](WallFollow& b, const Observation&) { b.free_ = 0; };
  for (int s : {kS, follow})
  {
    t.addArc(s, follow, {"IsLF | IsRF", [](const WallFollow&, const Observation& o) { return Reflex::triggered(o); }},
             away, touch);
    t.addArc(s, follow,
             {"free for hug ticks", [](const WallFollow& b, const Observation&) { return b.free_ + 1 >= b.hug_; }},
             towards, touch);
    t.addArc(s, follow, {"free", nullptr}, Action::GoFwd, [](WallFollow& b, const Observation&) { ++b.free_; });
  }
  return t;
}

const ArcTable<WallFollow>& WallFollow::table(bool wall_on_right)
{
  static const ArcTable<WallFollow> r = makeTable(true);
  static const ArcTable<WallFollow> l = makeTable(false);
  return wall_on_right ? r : l;
}

WallFollow::WallFollow(bool wall_on_right, int hug)
  : Behaviour(table(wall_on_right)), wall_on_right_(wall_on_right), hug_(hug)
{
  checkRange("wall_hug", hug_, "wall_hug", hug_, 1);
}

Action WallFollow::step(const Observation& obs)
{
  return automaton_.step(*this, obs);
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
