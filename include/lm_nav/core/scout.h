// The scout: Reflex over Walk until the target is in view, then EndOfPath; records and packs the
// route online as it goes (method sections 4, 6).
#ifndef LM_NAV_CORE_SCOUT_H
#define LM_NAV_CORE_SCOUT_H

#include <string>
#include <vector>

#include "lm_nav/core/behaviours.h"
#include "lm_nav/core/episode.h"
#include "lm_nav/core/route.h"

namespace lm_nav
{
namespace core
{
struct ScoutParams
{
  WalkParams walk;
  ReflexParams reflex;
  double reach = 2.0;  ///< the target is found when visible and this close
  std::string target_colour = "food";
  void validate() const;
};

/// The scout's controller. It is given observations only.
class Scout
{
public:
  Scout(const ScoutParams& params, Rng rng);
  Scout(const Scout&) = delete;
  Scout& operator=(const Scout&) = delete;

  /// Records the sightings of this tick and chooses the action.
  Action step(const Observation& obs);
  bool done() const
  {
    return found_;
  }
  const std::string& activeAutomaton() const
  {
    return active_->name();
  }
  const std::string& activeState() const
  {
    return active_->stateName();
  }
  int currentPoint() const
  {
    return -1;
  }

  const std::vector<RawTriple>& rawRoute() const
  {
    return raw_;
  }
  const RoutePacker& packer() const
  {
    return packer_;
  }
  PackedRoute packedRoute() const
  {
    return packer_.packed(p_.target_colour);
  }

private:
  ScoutParams p_;
  Rng rng_;  // declared before the behaviours that hold a reference to it
  Walk walk_;
  GoalArbiter arbiter_;
  const Behaviour* active_;
  RoutePacker packer_;
  std::vector<RawTriple> raw_;
  bool found_ = false;
};

/// Everything a scout run gives.
struct ScoutRun
{
  bool found = false;
  int steps = 0;
  std::vector<RawTriple> raw;
  PackedRoute packed;
  std::vector<Pose> trajectory;
  std::vector<TraceEntry> trace;
};

/// Headless scout run from home: `seed` drives the scout's choices and the sensor noise (separate
/// streams). At most `max_ticks` actions.
ScoutRun runScout(const World& world, const SimParams& sim, const ScoutParams& params, int max_ticks, uint64_t seed);

}  // namespace core
}  // namespace lm_nav

#endif  // LM_NAV_CORE_SCOUT_H
