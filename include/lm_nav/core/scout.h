// The scout: Reflex over Walk until the target is in view, then EndOfPath; records and packs the
// route online as it goes (method sections 4, 6).
#ifndef LM_NAV_CORE_SCOUT_H
#define LM_NAV_CORE_SCOUT_H

#include <string>
#include <vector>

#include "lm_nav/core/behaviours.h"
#include "lm_nav/core/controller.h"
#include "lm_nav/core/route.h"

namespace lm_nav
{
namespace core
{
struct ScoutParams
{
  WalkParams walk;
  ReflexParams reflex;
  double reach = 2.0;    ///< the target is found when visible and this close
  int arrive_after = 1;  ///< ... on this many consecutive ticks (see GoalArbiter)
  std::string target_colour = "food";
  void validate() const;
};

/// The scout's controller. It is given observations only.
class Scout : public Controller
{
public:
  Scout(const ScoutParams& params, Rng rng);
  Scout(const Scout&) = delete;
  Scout& operator=(const Scout&) = delete;

  /// Records the sightings of this tick and chooses the action.
  Action step(const Observation& obs) override;
  bool done() const override
  {
    return found_;
  }
  const std::string& activeAutomaton() const override
  {
    return active_->name();
  }
  const std::string& activeState() const override
  {
    return active_->stateName();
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

}  // namespace core
}  // namespace lm_nav

#endif  // LM_NAV_CORE_SCOUT_H
