#include "lm_nav/core/follower.h"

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
/// One action a fixed number of ticks, then T: turning round for homing (GoLeft), the home walk
/// (GoFwd), the target look-back (towards its side). Built a few times a run: its table is its own.
class Repeat : public Behaviour
{
public:
  Repeat(const std::string& name, const std::string& state, Action action, int ticks)
    : Behaviour(nullptr, std::make_unique<const ArcTable<Repeat>>(table(name, state, action))), left_(ticks)
  {
  }
  Action step(const Observation& obs) override
  {
    return automaton_.step(*this, obs);
  }

private:
  static ArcTable<Repeat> table(const std::string& name, const std::string& state, Action action)
  {
    ArcTable<Repeat> t(name);
    const int s1 = t.addState(state);
    for (int s : {AutomatonTable::kStart, s1})
    {
      t.addArc(s, AutomatonTable::kFinal, {"N=1", [](const Repeat& r, const Observation&) { return r.left_ <= 1; }},
               action);
      t.addArc(s, s1, {"N>1", nullptr}, action, [](Repeat& r, const Observation&) { --r.left_; });
    }
    return t;
  }

  int left_;
};

/// `params`, checked before the follower's parts (its Reflex among them) are built from it.
const FollowerParams& validated(const FollowerParams& params)
{
  params.validate();
  return params;
}
}  // namespace

const char* toString(CutChoice c)
{
  return c == CutChoice::Furthest ? "furthest" : "nearest";
}

void FollowerParams::validate() const
{
  behaviours.validate();
  reflex.validate();
  if (!(reach > 0.0))
    throw std::invalid_argument(paramError("reach", reach, "must be > 0"));
  if (arrive_after < 1)
    throw std::invalid_argument(paramError("arrive_after", arrive_after, "must be >= 1"));
  if (home_walk_cap < 0)
    throw std::invalid_argument(paramError("home_walk_cap", home_walk_cap, "must be >= 0"));
  if (target_lookback < 0)
    throw std::invalid_argument(paramError("target_lookback", target_lookback, "must be >= 0"));
  if (target_memory < 1)
    throw std::invalid_argument(paramError("target_memory", target_memory, "must be >= 1"));
  if (backtrack_after < 0)
    throw std::invalid_argument(paramError("backtrack_after", backtrack_after, "must be >= 0"));
  if (wall_follow < 0)
    throw std::invalid_argument(paramError("wall_follow", wall_follow, "must be >= 0"));
  if (max_skip < -1)
    throw std::invalid_argument(paramError("max_skip", max_skip, "must be >= -1"));
  if (wall_hug < 1)
    throw std::invalid_argument(paramError("wall_hug", wall_hug, "must be >= 1"));
  if (reflex_back_cap < 0)
    throw std::invalid_argument(paramError("reflex_back_cap", reflex_back_cap, "must be >= 0"));
  if (reflex_turn_cap < 0)
    throw std::invalid_argument(paramError("reflex_turn_cap", reflex_turn_cap, "must be >= 0"));
}

ReflexParams FollowerParams::cappedReflex() const
{
  ReflexParams r = reflex;
  auto cap = [](int& lo, int& hi, int c)
  {
    if (c > 0)
    {
      hi = std::min(hi, c);
      lo = std::min(lo, hi);
    }
  };
  cap(r.back_min, r.back_max, reflex_back_cap);
  cap(r.turn_min, r.turn_max, reflex_turn_cap);
  return r;
}

std::vector<PlanStep> followerPlan(const PackedRoute& route, const FollowerParams& params, bool home)
{
  return home ? route.reversedPlan(params.frontSides()) : route.plan(params.frontSides());
}

int turnRoundTicks(const KinematicsParams& kinematics)
{
  return std::max(1, static_cast<int>(std::lround(180.0 / kinematics.turn_step_deg)));
}

Follower::Follower(std::vector<PlanStep> plan, std::string goal_colour, const FollowerParams& params, Rng rng,
                   int turn_round_ticks)
  : plan_(std::move(plan)),
    goal_colour_(std::move(goal_colour)),
    p_(validated(params)),
    rng_(rng),
    arbiter_(params.cappedReflex(), rng_, goal_colour_, params.reach, params.arrive_after),
    spent_(plan_.size(), false),
    searched_side_(plan_.size(), 0)
{
  if (turn_round_ticks > 0)
    turn_round_ = std::make_unique<Repeat>("TurnRound", "Turn", Action::GoLeft, turn_round_ticks);
  else if (p_.home_walk_cap > 0 && !plan_.empty())
  {
    // On the way out the follower starts where and as the scout did: the scout saw nothing of its
    // route before its first sighting.
    int first = plan_.front().first_step;
    for (const PlanStep& s : plan_)
      first = std::min(first, s.first_step);
    home_walk_ = std::clamp(first - 1, 0, p_.home_walk_cap);
  }
  active_ = &arbiter_.idle();
}

Follower::~Follower() = default;

const std::string& Follower::activeAutomaton() const
{
  return active_->name();
}

const std::string& Follower::activeState() const
{
  return active_->stateName();
}

// Inline: choose() asks it of every later record on each tick the thread is lost.
inline bool Follower::visible(const Observation& obs, int index) const
{
  return obs.findLandmark(plan_[static_cast<size_t>(index)].colour) != nullptr;
}

int Follower::choose(const Observation& obs) const
{
  const int n = static_cast<int>(plan_.size());
  const int x = current_;
  const int y = current_ + 1;
  // The next record first: seeing it means the route has moved on.
  if (y < n && visible(obs, y))
    return y;
  if (x < n && !spent_[static_cast<size_t>(x)] && visible(obs, x))
    return x;
  // Lost the thread: a later record in view cuts the path to it, skipping at most max_skip records
  // after the next one (a landmark seen again far ahead leads off along a later stretch).
  const int end = p_.max_skip >= 0 && p_.max_skip < n - y ? y + p_.max_skip + 1 : n;
  int match = -1;
  for (int j = x; j < end; ++j)
  {
    if (spent_[static_cast<size_t>(j)] || !visible(obs, j))
      continue;
    match = j;
    if (p_.cut == CutChoice::Nearest)
      break;
  }
  return match;
}

Behaviour& Follower::routeBehaviour(int index)
{
  if (index != route_index_ || !route_behaviour_ || route_behaviour_->finished())
  {
    const PlanStep& s = plan_[static_cast<size_t>(index)];
    switch (s.behaviour)
    {
      case RouteBehaviour::BypassLeft:
        route_behaviour_ = std::make_unique<Bypass>(true, s.colour, p_.behaviours);
        break;
      case RouteBehaviour::BypassRight:
        route_behaviour_ = std::make_unique<Bypass>(false, s.colour, p_.behaviours);
        break;
      case RouteBehaviour::MoveTo:
        route_behaviour_ =
            std::make_unique<SteerTo>("MoveTo", SteerTo::Kind::Landmark, s.colour, p_.behaviours.moveto_reach);
        break;
    }
    route_index_ = index;
  }
  return *route_behaviour_;
}

bool Follower::bypassEnding() const
{
  return route_behaviour_ && !route_behaviour_->finished() &&
         plan_[static_cast<size_t>(route_index_)].behaviour != RouteBehaviour::MoveTo;
}

Behaviour& Follower::routeOrSearch(const Observation& obs)
{
  int index = choose(obs);
  if (index < 0 && p_.backtrack_after > 0 && acted_ && ticks_ - acted_tick_ >= p_.backtrack_after)
  {
    // The latest earlier record in view: the route from it leads back to where the thread was
    // lost, so the records from it on may be acted on again.
    for (int j = std::min(current_, static_cast<int>(plan_.size()) - 1); j >= 0 && index < 0; --j)
    {
      if (visible(obs, j))
        index = j;
    }
    if (index >= 0)
      std::fill(spent_.begin() + index, spent_.end(), false);
  }
  if (index >= 0)
  {
    // The search starts afresh once the route moves on; while the follower keeps coming back to
    // the same record, the spiral keeps widening instead of restarting at its smallest circle.
    if (!p_.search_keeps_phase || index != current_ || !acted_)
      around_.reset();
    current_ = index;
    acted_ = true;
    acted_tick_ = ticks_;
    home_walk_ = 0;
    walk_.reset();
    return routeBehaviour(index);
  }
  // A bypass ends exactly when its landmark leaves the view: it takes that tick for its final arc,
  // so the record is spent. Circling instead would bring the landmark back into view and start the
  // same bypass again, for ever.
  if (p_.bypass_final_arc && bypassEnding())
    return *route_behaviour_;
  return lost();
}

Behaviour& Follower::lost()
{
  if (walk_ && !walk_->finished())
    return *walk_;
  if (!acted_ && home_walk_ > 0)
  {
    walk_ = std::make_unique<Repeat>("HomeWalk", "Forward", Action::GoFwd, home_walk_);
    home_walk_ = 0;
    return *walk_;
  }
  if (p_.target_lookback > 0 && !looked_back_ && target_seen_tick_ >= 0 &&
      ticks_ - target_seen_tick_ <= p_.target_memory)
  {
    looked_back_ = true;
    const Action towards = target_bearing_ > 90.0 ? Action::GoLeft : Action::GoRight;
    walk_ = std::make_unique<Repeat>("LookBack", "Turn", towards, p_.target_lookback);
    return *walk_;
  }
  if (!around_)
  {
    // AroundL or AroundR: towards where a MoveTo's landmark was last seen, away from the side of
    // a bypassed one (circling towards it would bypass it again); at random before anything was.
    bool left = rng_.bernoulli(0.5);
    if (p_.search_last_side && last_side_bearing_ >= 0.0)
    {
      const bool bypassed = plan_[static_cast<size_t>(route_index_)].behaviour != RouteBehaviour::MoveTo;
      left = (last_side_bearing_ > 90.0) != bypassed;
    }
    if (acted_)
    {
      // Lost again where an earlier search from this record failed (the follower came back to it
      // by backtracking): that search's side led away, so this one circles the other way.
      int& side = searched_side_[static_cast<size_t>(current_)];
      if (side != 0 && p_.retry_other_side)
        left = side < 0;
      side = left ? 1 : -1;
    }
    around_ = makeSearch(left);
  }
  searching_ = true;
  return *around_;
}

std::unique_ptr<Behaviour> Follower::makeSearch(bool left) const
{
  if (p_.behaviours.around != AroundShape::Expected)
    return std::make_unique<Around>(left, p_.behaviours);
  // Round where the landmark acted on last was seen; before any was, round where the search starts
  // (a spiral out from there, as the smallest circle grows).
  const double cx = place_known_ ? place_x_ : odometry_.x;
  const double cy = place_known_ ? place_y_ : odometry_.y;
  return std::make_unique<AroundPlace>(left, cx, cy, odometry_, p_.behaviours);
}

Behaviour* Follower::wallFollow(const Observation& obs)
{
  const SeenObject* goal = obs.findObject(goal_colour_);
  if (goal && goal->distance <= p_.reach)
    return nullptr;
  if (wall_ && wall_left_ > 0)
  {
    // Left when the target shows on the side away from the wall: steering to it leaves the wall.
    const bool clear =
        goal && (wall_->wallOnRight() ? goal->direction == Direction::FL || goal->direction == Direction::L
                                      : goal->direction == Direction::FR || goal->direction == Direction::R);
    if (!clear)
    {
      --wall_left_;
      return wall_.get();
    }
    wall_left_ = 0;
    return nullptr;
  }
  if (p_.wall_follow == 0 || arbiter_.reflexActive() || !Reflex::triggered(obs) || target_seen_tick_ < 0 ||
      ticks_ - target_seen_tick_ > p_.target_memory)
    return nullptr;
  // The wall on the side that fired; both: on the side away from the target, so as to turn to it.
  bool right = target_bearing_ > 90.0;
  if (obs.obstacle_left != obs.obstacle_right)
    right = obs.obstacle_right;
  wall_ = std::make_unique<WallFollow>(right, p_.wall_hug);
  wall_left_ = p_.wall_follow - 1;
  return wall_.get();
}

void Follower::remember(const Observation& obs)
{
  if (route_index_ >= 0)
  {
    if (const SeenObject* lm = obs.findLandmark(plan_[static_cast<size_t>(route_index_)].colour))
    {
      last_side_bearing_ = lm->bearing_deg;
      odometry_.locate(lm->bearing_deg, lm->distance, place_x_, place_y_);
      place_known_ = true;
    }
  }
  if (const SeenObject* goal = obs.findObject(goal_colour_))
  {
    target_seen_tick_ = ticks_;
    target_bearing_ = goal->bearing_deg;
    looked_back_ = false;
  }
}

Action Follower::step(const Observation& obs)
{
  searching_ = false;
  ++ticks_;
  odometry_.update(last_action_, obs.bump, p_.behaviours.turn_step_deg);
  remember(obs);
  if (turn_round_ && !turn_round_->finished())
  {
    active_ = turn_round_.get();
    last_action_ = turn_round_->step(obs);
    return last_action_;
  }
  // Arriving, Reflex and EndOfPath come first (whatever the route says), then the route.
  Behaviour* next = wallFollow(obs);
  if (!next)
    next = arbiter_.select(obs);
  if (!next)
    next = &routeOrSearch(obs);
  active_ = next;
  const Action a = next->step(obs);
  done_ = arbiter_.arrived(next, obs);
  if (p_.spent && next == route_behaviour_.get() && next->finished() &&
      plan_[static_cast<size_t>(route_index_)].behaviour == RouteBehaviour::MoveTo)
  {
    // A MoveTo that reached its landmark is not started again (it would stand there for ever). A
    // bypass is: its landmark seen again is "ObjX visible" and the follower acts on it again.
    // The finished behaviour is kept (in T, for the trace) until the next choice replaces it.
    spent_[static_cast<size_t>(route_index_)] = true;
  }
  last_action_ = a;
  return a;
}

}  // namespace core
}  // namespace lm_nav
