#include "lm_nav/core/follower.h"

#include <cmath>
#include <stdexcept>

namespace lm_nav
{
namespace core
{
namespace
{
/// Turns on the spot a fixed number of ticks, then T.
class TurnRound : public Behaviour
{
public:
  explicit TurnRound(int ticks) : Behaviour("TurnRound"), left_(ticks)
  {
    const int turn = automaton_.addState("Turn");
    auto last = [this](const Observation&) { return left_ <= 1; };
    auto dec = [this](const Observation&) { --left_; };
    for (int s : {static_cast<int>(Automaton::kStart), turn})
    {
      automaton_.addArc(s, Automaton::kFinal, last, Action::GoLeft, {}, "N=1");
      automaton_.addArc(s, turn, {}, Action::GoLeft, dec, "N>1");
    }
  }

private:
  int left_;
};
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
    throw std::invalid_argument("parameter 'reach' = " + std::to_string(reach) + ": must be > 0");
}

int turnRoundTicks(const KinematicsParams& kinematics)
{
  return std::max(1, static_cast<int>(std::lround(180.0 / kinematics.turn_step_deg)));
}

Follower::Follower(std::vector<PlanStep> plan, std::string goal_colour, const FollowerParams& params, Rng rng,
                   int turn_round_ticks)
  : plan_(std::move(plan)),
    goal_colour_(std::move(goal_colour)),
    p_(params),
    rng_(rng),
    arbiter_(params.reflex, rng_, goal_colour_, params.reach),
    spent_(plan_.size(), false)
{
  p_.validate();
  if (turn_round_ticks > 0)
    turn_round_ = std::make_unique<TurnRound>(turn_round_ticks);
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

bool Follower::visible(const Observation& obs, int index) const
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
  // Lost the thread: any later record in view cuts the path to it.
  int match = -1;
  for (int j = x; j < n; ++j)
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
  const int index = choose(obs);
  if (index >= 0)
  {
    current_ = index;
    around_.reset();
    return routeBehaviour(index);
  }
  // A bypass ends exactly when its landmark leaves the view: it takes that tick for its final arc,
  // so the record is spent. Circling instead would bring the landmark back into view and start the
  // same bypass again, for ever.
  if (p_.bypass_final_arc && bypassEnding())
    return *route_behaviour_;
  searching_ = true;
  if (!around_)
    around_ = std::make_unique<Around>(rng_.bernoulli(0.5), p_.behaviours);  // AroundL or AroundR at random
  return *around_;
}

Action Follower::step(const Observation& obs)
{
  searching_ = false;
  if (turn_round_ && !turn_round_->finished())
  {
    active_ = turn_round_.get();
    return turn_round_->step(obs);
  }
  // Arriving, Reflex and EndOfPath come first (whatever the route says), then the route.
  Behaviour* next = arbiter_.select(obs);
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
  return a;
}

}  // namespace core
}  // namespace lm_nav
