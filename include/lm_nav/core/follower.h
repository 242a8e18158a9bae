// The follower: repeats a packed route with the Table 2 behaviours (method sections 5, 7) and, with
// the reversed plan, homes (section 8).
#ifndef LM_NAV_CORE_FOLLOWER_H
#define LM_NAV_CORE_FOLLOWER_H

#include <memory>
#include <string>
#include <vector>

#include "lm_nav/core/behaviours.h"
#include "lm_nav/core/controller.h"
#include "lm_nav/core/route.h"
#include "lm_nav/core/sensors.h"

namespace lm_nav
{
namespace core
{
/// Which visible record the look-ahead cuts the path to.
enum class CutChoice
{
  Furthest,  ///< the furthest-along visible record (the paper's nested loop)
  Nearest    ///< the first visible record after the current point
};
const char* toString(CutChoice c);

struct FollowerParams
{
  FollowParams behaviours;
  ReflexParams reflex;  ///< the Reflex both robots share (reflex_*); the follower runs it capped
  /// A follower's Reflex backs off at most `reflex_back_cap` ticks and turns away at most
  /// `reflex_turn_cap` ticks, whatever `reflex` allows (0: no cap, the one Reflex of both robots).
  /// A third turn (135 degrees) points the follower back the way it came, the landmark it was
  /// acting on out of view. Every route follower runs it capped (the follower, and both robots on
  /// the way home); the scout's walk, which only wanders, keeps the full Reflex.
  int reflex_back_cap = 1;
  int reflex_turn_cap = 2;
  /// `reflex` within the caps (a min above its cap comes down to it).
  ReflexParams cappedReflex() const;
  double reach = 2.0;    ///< the goal object is reached when visible and this close
  int arrive_after = 1;  ///< ... on this many consecutive ticks (see GoalArbiter)
  CutChoice cut = CutChoice::Furthest;
  /// Bounded cut: the look-ahead acts on a later record in view only if it skips at most this many
  /// records after CurrPoint's next one (0: only the current and the next record; -1: no limit, the
  /// paper's look-ahead to the end of the route).
  int max_skip = -1;
  /// A MoveTo record whose automaton reached T is never acted on again (method section 7). The
  /// paper has no such rule (no: the record stays current, and MoveTo starts again on it).
  bool spent = true;
  /// A bypass whose landmark has just left the view takes that tick for its final arc instead of
  /// handing over to the search (no: the paper's literal reading).
  bool bypass_final_arc = true;
  /// Home walk: on the way out, until a record has been acted on, go straight as the scout left
  /// home, for the ticks before the scout's first sighting and at most this many (0: search at
  /// once, the paper's reading).
  int home_walk_cap = 30;
  /// The search circles towards the side where the last landmark acted on was last seen (no: a
  /// random side, the paper's AroundL or AroundR).
  bool search_last_side = false;
  /// The spiral search keeps its phase while the follower keeps returning to the same record (no:
  /// every return restarts the circle, the paper's reading).
  bool search_keeps_phase = true;
  /// Target look-back: a target seen within `target_memory` ticks and now out of view gets this
  /// many ticks of turning towards its last side before any search (0: none, the paper's reading).
  int target_lookback = 4;
  int target_memory = 20;
  /// Backtrack: lost this many ticks since a record was last acted on, an earlier record in view
  /// is acted on again (the route from there leads back past where it was lost; 0: never, the
  /// paper's reading, which acts only on the current record or a later one).
  int backtrack_after = 50;
  /// Wall following for a target seen behind a wall: an obstacle met within `target_memory` ticks
  /// of seeing the target is followed on IsLF/IsRF alone, for at most this many ticks, until the
  /// target shows on the side away from the wall (0: Reflex bounces off it, the paper's reading).
  int wall_follow = 60;
  int wall_hug = 3;  ///< the wall following turns back towards the wall after this many free ticks
  /// Retry on the other side: a search that starts at a record where an earlier search had started
  /// (the follower came back to it, by backtracking, and lost the thread there again) circles the
  /// other way from the last time (no: a random side again, which repeats the failed search half
  /// of the time).
  bool retry_other_side = true;
  /// A record whose landmark was last seen FL or FR is bypassed keeping it on that side (no:
  /// MoveTo, the paper's Table 2). The plan is built with it: see frontSides().
  bool side_bypass = true;
  FrontSides frontSides() const
  {
    return side_bypass ? FrontSides::Bypass : FrontSides::MoveTo;
  }
  void validate() const;
};

/// The follower's controller. It is built from a plan and the goal's colour, and each tick is given
/// the robot's observation: nothing else reaches it, so it cannot read the world.
class Follower : public Controller
{
public:
  /// `turn_round_ticks` > 0 first turns the robot round (homing starts facing away from home).
  Follower(std::vector<PlanStep> plan, std::string goal_colour, const FollowerParams& params, Rng rng,
           int turn_round_ticks = 0);
  Follower(const Follower&) = delete;
  Follower& operator=(const Follower&) = delete;
  ~Follower();

  Action step(const Observation& obs) override;
  bool done() const override
  {
    return done_;
  }
  /// CurrPoint: index into the plan.
  int currentPoint() const override
  {
    return current_;
  }
  const std::string& activeAutomaton() const override;
  const std::string& activeState() const override;
  /// AroundL/AroundR drove the last tick: no route landmark was there to act on.
  bool searching() const override
  {
    return searching_;
  }
  const std::vector<PlanStep>& plan() const
  {
    return plan_;
  }

private:
  /// The plan index to act on this tick (section 7), or -1 when no route landmark is in view; the
  /// caller moves CurrPoint there.
  int choose(const Observation& obs) const;
  bool visible(const Observation& obs, int index) const;
  /// The route's behaviour for this tick, or the search when the route has nothing to act on.
  Behaviour& routeOrSearch(const Observation& obs);
  Behaviour& routeBehaviour(int index);
  /// A bypass still under way whose landmark has just left the view (it takes its final arc).
  bool bypassEnding() const;
  /// What the follower does when the route has nothing to act on: the home walk, the target
  /// look-back, or the search.
  Behaviour& lost();
  /// The wall following for a target seen behind a wall, when it takes this tick.
  Behaviour* wallFollow(const Observation& obs);
  /// The search's circle: AroundL or AroundR as params.behaviours.around says.
  std::unique_ptr<Behaviour> makeSearch(bool left) const;
  /// Remembers where the landmark acted on and the target were last seen.
  void remember(const Observation& obs);

  std::vector<PlanStep> plan_;
  std::string goal_colour_;
  FollowerParams p_;
  Rng rng_;  // before the behaviours that hold a reference to it
  GoalArbiter arbiter_;
  std::unique_ptr<Behaviour> turn_round_;
  std::unique_ptr<Behaviour> route_behaviour_;  ///< acting on plan_[route_index_]
  int route_index_ = -1;
  std::unique_ptr<Behaviour> around_;  ///< AroundL/AroundR: Around, or AroundPlace (around=expected)
  std::vector<bool> spent_;            ///< records whose behaviour reached T: not acted on again
  const Behaviour* active_ = nullptr;
  int current_ = 0;
  bool done_ = false;
  bool searching_ = false;
  int ticks_ = 0;                    ///< steps taken (observations answered)
  bool acted_ = false;               ///< some record has been acted on
  int home_walk_ = 0;                ///< home walk ticks left
  std::unique_ptr<Behaviour> walk_;  ///< the home walk or the look-back under way
  double last_side_bearing_ = -1.0;  ///< bearing of the last landmark acted on when last seen
  int target_seen_tick_ = -1;        ///< when the goal object was last in view
  double target_bearing_ = 90.0;
  bool looked_back_ = false;  ///< one look-back per loss of the target
  int acted_tick_ = 0;        ///< when a record was last acted on
  std::unique_ptr<WallFollow> wall_;
  int wall_left_ = 0;  ///< wall following ticks left
  /// Per record, the side the last search started from it circled: 0 none yet, 1 left, -1 right.
  std::vector<int> searched_side_;
  Odometry odometry_;  ///< the follower's own dead reckoning (around=expected)
  Action last_action_ = Action::Stop;
  bool place_known_ = false;  ///< where the landmark last acted on was seen, in the odometry frame
  double place_x_ = 0.0;
  double place_y_ = 0.0;
};

/// The plan a follower with `params` acts on, the one place that says so: the route's records in
/// disappearance order (section 7), or, `home`, reversed for the way back (section 8), each record's
/// behaviour read with params.frontSides().
std::vector<PlanStep> followerPlan(const PackedRoute& route, const FollowerParams& params, bool home = false);

/// Ticks needed to turn round (180 degrees) with the robot's turn step.
int turnRoundTicks(const KinematicsParams& kinematics);

}  // namespace core
}  // namespace lm_nav

#endif  // LM_NAV_CORE_FOLLOWER_H
