#include "lm_nav/lab/baselines.h"

#include <stdexcept>

#include "lm_nav/core/follower.h"
#include "lm_nav/core/param_text.h"
#include "lm_nav/core/scout.h"
#include "lm_nav/core/streams.h"

namespace lm_nav
{
namespace lab
{
using namespace core;

namespace
{
const FollowerKind kAllKinds[] = {FollowerKind::Route, FollowerKind::None, FollowerKind::Walk, FollowerKind::Replay};
}

const char* toString(FollowerKind k)
{
  switch (k)
  {
    case FollowerKind::Route:
      return "route";
    case FollowerKind::None:
      return "none";
    case FollowerKind::Walk:
      return "walk";
    case FollowerKind::Replay:
      return "replay";
  }
  return "?";
}

std::optional<FollowerKind> parseFollowerKind(const std::string& text)
{
  for (FollowerKind k : kAllKinds)
  {
    if (text == toString(k))
      return k;
  }
  return std::nullopt;
}

std::vector<FollowerKind> parseFollowerKinds(const std::string& list)
{
  std::vector<FollowerKind> out;
  for (const std::string& name : splitList(list))
  {
    const auto k = parseFollowerKind(name);
    if (!k)
      throw std::invalid_argument("unknown follower '" + name + "' (expected route, none, walk or replay)");
    for (FollowerKind seen : out)
    {
      if (seen == *k)
        throw std::invalid_argument("follower '" + name + "' is listed twice");
    }
    out.push_back(*k);
  }
  return out;
}

Replay::Replay(std::vector<Action> actions, std::string goal_colour, double reach)
  : actions_(std::move(actions)), goal_colour_(std::move(goal_colour)), reach_(reach)
{
}

Action Replay::step(const Observation& obs)
{
  if (next_ < actions_.size())
    return actions_[next_++];
  state_ = "T";
  const SeenObject* goal = obs.findObject(goal_colour_);
  done_ = goal && goal->distance <= reach_;
  return Action::Stop;
}

std::unique_ptr<Mission> followerMissionOf(FollowerKind kind, const TrialParams& params, const MissionGoals& goals,
                                           const ScoutHandover& scout, uint64_t seed, Role* role)
{
  params.validate();
  *role = kind == FollowerKind::Walk ? Role::Walker : Role::Follower;
  const int budget = params.followerBudget(scout.scout_steps);
  const RobotStreams streams = robotStreams(seed, *role);
  switch (kind)
  {
    case FollowerKind::Route:
      return followerMission(params, goals, followerPlan(*scout.route, params.follower),
                             followerPlan(*scout.route, params.follower, true), scout.scout_steps, seed);
    case FollowerKind::None:
      return std::make_unique<Mission>(
          std::make_unique<Follower>(std::vector<PlanStep>(), goals.target_colour, params.follower, streams.control),
          budget, Mission::HomingFactory(), 0);
    case FollowerKind::Walk:
    {
      ScoutParams sp = params.scout;
      sp.target_colour = goals.target_colour;
      return std::make_unique<Mission>(std::make_unique<Scout>(sp, streams.control), budget, Mission::HomingFactory(),
                                       0);
    }
    case FollowerKind::Replay:
      return std::make_unique<Mission>(
          std::make_unique<Replay>(scout.actions, goals.target_colour, params.follower.reach), budget,
          Mission::HomingFactory(), 0);
  }
  throw std::invalid_argument("followerMissionOf: unknown follower kind");
}

}  // namespace lab
}  // namespace lm_nav
