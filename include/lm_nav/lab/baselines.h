// What the route buys: the followers a trial can run on the scout's route, the method and the
// baselines that stand beside it on the same world and seed (method section 9).
#ifndef LM_NAV_LAB_BASELINES_H
#define LM_NAV_LAB_BASELINES_H

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lm_nav/core/mission.h"
#include "lm_nav/core/streams.h"

namespace lm_nav
{
namespace lab
{
enum class FollowerKind
{
  Route,  ///< the method: the packed route with the Table 2 behaviours
  None,   ///< the same follower given an empty route: its search and the target seek only
  Walk,   ///< a fresh scout (Walk + Reflex from home, streams of its own): no memory at all
  Replay  ///< open-loop replay of the scout's actions, Reflex manoeuvres included
};
const char* toString(FollowerKind k);
std::optional<FollowerKind> parseFollowerKind(const std::string& text);
/// "route,none,..." to kinds; throws std::invalid_argument naming an unknown or repeated name.
std::vector<FollowerKind> parseFollowerKinds(const std::string& list);

/// Replays a fixed action sequence, then stops; believes it has arrived when, after the last
/// action, the goal object is in view within `reach` (what the scout saw when it stopped).
class Replay : public core::Controller
{
public:
  Replay(std::vector<core::Action> actions, std::string goal_colour, double reach);
  core::Action step(const core::Observation& obs) override;
  bool done() const override
  {
    return done_;
  }
  const std::string& activeAutomaton() const override
  {
    return name_;
  }
  const std::string& activeState() const override
  {
    return state_;
  }

private:
  std::vector<core::Action> actions_;
  std::string goal_colour_;
  double reach_;
  size_t next_ = 0;
  bool done_ = false;
  std::string name_ = "Replay";
  std::string state_ = "Play";
};

/// What the follower of a trial is given by its scout.
struct ScoutHandover
{
  const core::PackedRoute* route = nullptr;
  std::vector<core::Action> actions;  ///< the scout's actions, in order (for replay)
  int scout_steps = 0;
};

/// The mission of follower `kind`, starting at home. Only the route follower homes (the
/// baselines have no route to home by). The role whose streams the robot's simulator must use
/// is returned in `role`.
std::unique_ptr<core::Mission> followerMissionOf(FollowerKind kind, const core::TrialParams& params,
                                                 const core::MissionGoals& goals, const ScoutHandover& scout,
                                                 uint64_t seed, core::Role* role);

}  // namespace lab
}  // namespace lm_nav

#endif  // LM_NAV_LAB_BASELINES_H
