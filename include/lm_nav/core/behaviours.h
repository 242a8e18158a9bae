// The elementary behaviours, each an explicit Mealy automaton (method sections 5-6): Walk and
// Reflex (scout and follower), SteerTo (MoveTo and EndOfPath), Bypass (left/right), Around (L/R).
#ifndef LM_NAV_CORE_BEHAVIOURS_H
#define LM_NAV_CORE_BEHAVIOURS_H

#include <memory>
#include <string>

#include "lm_nav/core/automaton.h"
#include "lm_nav/core/rng.h"

namespace lm_nav
{
namespace core
{
struct WalkParams
{
  int run_min = 5;  ///< ticks going forward, drawn uniformly in [run_min, run_max]
  int run_max = 30;
  int turn_min = 1;  ///< ticks turning (one direction, drawn at random), in [turn_min, turn_max]
  int turn_max = 2;
  void validate() const;
};

struct ReflexParams
{
  int back_min = 1;  ///< ticks backing off
  int back_max = 2;
  int turn_min = 1;  ///< ticks turning away from the blocked side
  int turn_max = 3;
  int fwd_min = 2;  ///< ticks going forward before handing control back
  int fwd_max = 4;
  void validate() const;
};

/// How AroundL / AroundR circle (method section 5): the paper gives neither the circles' size nor
/// their centre, only "circles around the place where, by its expectation, the landmark should be".
enum class AroundShape
{
  Spiral,   ///< from where the search starts, each lap `around_growth` ticks longer a segment
  Closed,   ///< the same circle on the spot for ever (around_growth is not used)
  Expected  ///< around where the landmark last acted on was seen, the radius `around_growth` larger a lap
};
const char* toString(AroundShape s);

struct FollowParams
{
  double moveto_reach = 2.0;  ///< MoveTo ends when D(X) <= this
  /// Bypass goes straight at X while it is farther than this (4: a quarter fewer failures than 8,
  /// measured on seeds 300001-600500 and checked on 1700001-1700500).
  double bypass_far = 4.0;
  double bypass_clearance = 3.0;  ///< Bypass swerves again when X is this close on its side
  int around_fwd = 2;             ///< AroundL/R: ticks forward per segment
  int around_turn = 1;            ///< AroundL/R: ticks turning per segment
  /// AroundL/R: forward ticks added after every full lap. 0 is the paper's circle; the default widens
  /// it into a spiral, which finds a lost route far more often (doc/results.md, "Every deviation from the paper": a
  /// widening circle when lost).
  int around_growth = 3;
  int around_lap_segments = 8;  ///< segments in a lap (360 / turn_step with the default turn)
  AroundShape around = AroundShape::Spiral;
  /// The robot's own turn per goleft/goright, for its odometry (the trial's turn_step sets both).
  double turn_step_deg = 45.0;
  void validate() const;
};

/// Base of all behaviours: an automaton (a table shared by the instances of a behaviour, and a
/// state). Each behaviour's table (ArcTable of its own class) holds its guards and effects, written
/// over the behaviour's members; its step sets what the guards read this tick and steps.
class Behaviour
{
public:
  virtual ~Behaviour() = default;
  Behaviour(const Behaviour&) = delete;
  Behaviour& operator=(const Behaviour&) = delete;

  virtual Action step(const Observation& obs) = 0;
  bool finished() const
  {
    return automaton_.finished();
  }
  void reset()
  {
    automaton_.reset();
  }
  const Automaton& automaton() const
  {
    return automaton_;
  }
  const std::string& name() const
  {
    return automaton_.name();
  }
  const std::string& stateName() const
  {
    return automaton_.stateName();
  }

protected:
  explicit Behaviour(const AutomatonTable& shared) : automaton_(shared)
  {
  }
  /// `own` when set (a table built for this instance's name or action), else `shared`.
  Behaviour(const AutomatonTable* shared, std::unique_ptr<const AutomatonTable> own)
    : own_table_(std::move(own)), automaton_(own_table_ ? *own_table_ : *shared)
  {
  }

  std::unique_ptr<const AutomatonTable> own_table_;  // before automaton_, which refers to it
  Automaton automaton_;
};

/// Random wander: forward a random number of ticks, turn a random number of ticks in a random
/// direction, repeat. Never reaches T.
class Walk : public Behaviour
{
public:
  Walk(const WalkParams& params, Rng& rng);
  Action step(const Observation& obs) override;

private:
  static const ArcTable<Walk>& table();
  void startRun();
  WalkParams p_;
  Rng& rng_;
  int count_ = 0;
  bool left_ = false;
};

/// Obstacle avoidance, highest priority: on IsLF or IsRF back off, turn away from the blocked side
/// (random when both), go forward a few ticks, then T. Blocked again on the way: start over.
class Reflex : public Behaviour
{
public:
  Reflex(const ReflexParams& params, Rng& rng);
  Action step(const Observation& obs) override;
  /// True when an obstacle sensor fires: Reflex should take control (it is in S).
  static bool triggered(const Observation& obs)
  {
    return obs.obstacle_left || obs.obstacle_right;
  }

private:
  static const ArcTable<Reflex>& table();
  void arm(const Observation& obs);
  ReflexParams p_;
  Rng& rng_;
  int back_ = 0;
  int turn_ = 0;
  int fwd_ = 0;
  bool away_left_ = false;
};

/// Turn towards X (FL/L: left, FR/R: right), go forward while F(X), until D(X) <= reach: T.
/// X is a landmark (MoveTo) or an object such as the target (EndOfPath). If X is out of view the
/// automaton stops and ends (its driver only runs it while X is in view).
class SteerTo : public Behaviour
{
public:
  enum class Kind
  {
    Landmark,
    Object
  };
  SteerTo(const std::string& name, Kind kind, std::string colour, double reach);
  Action step(const Observation& obs) override;
  const std::string& colour() const
  {
    return colour_;
  }

private:
  static ArcTable<SteerTo> makeTable(const std::string& name);
  /// The table of the names the robots use, shared; nullptr for any other name.
  static const ArcTable<SteerTo>* sharedTable(const std::string& name);
  SteerTo(const AutomatonTable* shared, const std::string& name, Kind kind, std::string colour, double reach);
  Kind kind_;
  std::string colour_;
  double reach_;
  const SeenObject* x_ = nullptr;  ///< X this tick, for the guards
};

/// BypassLeft(X) (keep X on the right) or BypassRight(X) (keep X on the left): straight on while X
/// is ahead and far, swerve away when it is close ahead or on the wrong side, keep the clearance,
/// T when X has left the field of view.
class Bypass : public Behaviour
{
public:
  Bypass(bool keep_on_right, std::string colour, const FollowParams& params);
  Action step(const Observation& obs) override;
  const std::string& colour() const
  {
    return colour_;
  }
  bool keepsOnRight() const
  {
    return keep_on_right_;
  }

private:
  static ArcTable<Bypass> makeTable(bool keep_on_right);
  static const ArcTable<Bypass>& table(bool keep_on_right);
  bool keep_on_right_;
  std::string colour_;
  double far_;
  double clearance_;
  const SeenObject* x_ = nullptr;  ///< X this tick, for the guards
};

/// Where a robot believes it is from its own actions alone: dead reckoning in its own frame, from
/// the origin heading 90 degrees (y to the left of x). A move that the bump flag says was blocked
/// is taken back. Without slip it is exact; with slip it drifts, as wheel odometry does.
struct Odometry
{
  double x = 0.0;
  double y = 0.0;
  double heading_deg = 90.0;
  /// `last` was the action of the previous tick; `bumped` is this tick's bump flag (it was blocked).
  void update(Action last, bool bumped, double turn_step_deg);
  /// Where an object seen at `bearing_deg` (0 right .. 180 left) and `distance` lies.
  void locate(double bearing_deg, double distance, double& ox, double& oy) const;
};

/// AroundL / AroundR around an expected place (around=expected): a circle turning left / right
/// whose centre is (cx, cy) in the robot's odometry frame. It starts on the circle through the
/// robot (at least kMinRadius), steers along its tangent, and after each full turn round the
/// centre widens it by around_growth cells. States: Forward (on the circle), In (turning towards
/// the centre's side), Out (turning away).
class AroundPlace : public Behaviour
{
public:
  static constexpr double kMinRadius = 2.0;  ///< a smaller circle is turning on the spot
  AroundPlace(bool left, double cx, double cy, const Odometry& odometry, const FollowParams& params);
  Action step(const Observation& obs) override;
  double radius() const
  {
    return radius_;
  }
  double laps() const
  {
    return laps_ + swept_ / 360.0;
  }

private:
  static ArcTable<AroundPlace> makeTable(bool left);
  static const ArcTable<AroundPlace>& table(bool left);
  /// The heading change that would put the robot on its circle's tangent, in (-180, 180].
  double headingError() const;
  void track();
  bool left_;
  double cx_;
  double cy_;
  const Odometry& odo_;
  FollowParams p_;
  double radius_ = -1.0;  ///< set on the first tick
  double angle_ = 0.0;    ///< the robot's angle round the centre, degrees, last tick
  double swept_ = 0.0;    ///< degrees turned round the centre in this lap
  int laps_ = 0;
  double towards_ = 0.0;  ///< this tick's heading error, > 0 when the tangent lies on the centre's side
};

/// AroundL / AroundR: a circle (or, with around_growth, a widening spiral) turning left / right.
class Around : public Behaviour
{
public:
  Around(bool left, const FollowParams& params);
  Action step(const Observation& obs) override;

private:
  static ArcTable<Around> makeTable(bool left);
  static const ArcTable<Around>& table(bool left);
  FollowParams p_;
  int count_ = 0;
  int segment_ = 0;
  int fwd_len_ = 0;
};

/// Wall following on IsLF/IsRF alone: keeps the wall on one side. Blocked: turn away from the wall;
/// free: forward, and every `hug` free ticks one turn back towards the wall so as not to leave it.
/// Never reaches T: its driver decides when to stop.
class WallFollow : public Behaviour
{
public:
  WallFollow(bool wall_on_right, int hug);
  Action step(const Observation& obs) override;
  bool wallOnRight() const
  {
    return wall_on_right_;
  }

private:
  static ArcTable<WallFollow> makeTable(bool wall_on_right);
  static const ArcTable<WallFollow>& table(bool wall_on_right);
  bool wall_on_right_;
  int hug_;
  int free_ = 0;
};

/// What both robots run above their own behaviours (method sections 2, 6): arriving at the goal
/// ends the run whatever else is going on; then Reflex; then EndOfPath while the goal is in view.
class GoalArbiter
{
public:
  /// `arrive_after`: the goal must be seen within `reach` on this many consecutive ticks before the
  /// robot decides it has arrived (1: on the first such reading).
  GoalArbiter(const ReflexParams& reflex, Rng& rng, std::string goal_colour, double reach, int arrive_after = 1);

  /// The behaviour that takes this tick, or nullptr when the robot's own behaviour may act.
  Behaviour* select(const Observation& obs);
  /// After stepping `chosen` on `obs`: true when it was EndOfPath arriving at the goal, and the goal
  /// has been within reach for arrive_after ticks running.
  bool arrived(const Behaviour* chosen, const Observation& obs) const;
  /// Reflex is under way (it keeps control until it reaches T).
  bool reflexActive() const
  {
    return reflex_.automaton().state() != Automaton::kStart && !reflex_.finished();
  }
  /// A behaviour to name before the first tick (EndOfPath in S).
  const Behaviour& idle() const
  {
    return end_of_path_;
  }

private:
  Reflex reflex_;
  SteerTo end_of_path_;
  std::string goal_colour_;
  double reach_;
  int arrive_after_;
  int in_reach_ = 0;  ///< consecutive ticks with the goal seen within reach
};

}  // namespace core
}  // namespace lm_nav

#endif  // LM_NAV_CORE_BEHAVIOURS_H
