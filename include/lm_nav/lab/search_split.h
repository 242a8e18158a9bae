// Where the follower searched: for each of its search ticks, what ground truth says about the rest
// of its route then. A judge's measurement, like success: the follower never sees it.
#ifndef LM_NAV_LAB_SEARCH_SPLIT_H
#define LM_NAV_LAB_SEARCH_SPLIT_H

#include <vector>

#include "lm_nav/core/controller.h"
#include "lm_nav/core/route.h"
#include "lm_nav/core/sensors.h"
#include "lm_nav/core/world.h"

namespace lm_nav
{
namespace lab
{
/// The search ticks of one leg by what lay ahead on the route then: the landmarks of the records
/// after CurrPoint. Each tick counts once, in the first class that holds for one of them, in this
/// order.
struct SearchSplit
{
  int in_view = 0;       ///< one was in view (a spent record, or beyond max_skip): the rules passed it by
  int behind = 0;        ///< one was within view range, outside the field of view: a turn shows it
  int hidden = 0;        ///< one was within range and in the field of view, its line of sight blocked
  int out_of_range = 0;  ///< none was within view range: only moving can bring one into view

  int total() const
  {
    return in_view + behind + hidden + out_of_range;
  }
  SearchSplit& operator+=(const SearchSplit& o);
};

/// The split of `trace`'s search ticks; `trajectory[i]` is the pose at which `trace[i]` was
/// observed (as runMission records them). Throws std::invalid_argument when the trajectory is
/// shorter than the trace or a record's colour is no landmark of `world`.
SearchSplit splitSearch(const core::World& world, const core::SensorParams& sensors,
                        const std::vector<core::PlanStep>& plan, const std::vector<core::TraceEntry>& trace,
                        const std::vector<core::Pose>& trajectory);

}  // namespace lab
}  // namespace lm_nav

#endif  // LM_NAV_LAB_SEARCH_SPLIT_H
