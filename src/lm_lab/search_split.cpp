#include "lm_nav/lab/search_split.h"

#include <stdexcept>
#include <string>
#include <unordered_map>

namespace lm_nav
{
namespace lab
{
using namespace core;

namespace
{
enum Class
{
  kInView,
  kBehind,
  kHidden,
  kOutOfRange
};

Class classify(const World& world, const SensorParams& sensors, const std::vector<Cell>& cells, size_t from,
               const Pose& pose)
{
  Class best = kOutOfRange;
  for (size_t j = from; j < cells.size(); ++j)
  {
    const Sighting s = sight(world, pose, cells[j], sensors);
    if (s.visible)
      return kInView;
    if (s.distance > sensors.view_range)
      continue;
    if (!inFieldOfView(s.bearing_deg))
      best = kBehind;
    else if (best == kOutOfRange)
      best = kHidden;
  }
  return best;
}
}  // namespace

SearchSplit& SearchSplit::operator+=(const SearchSplit& o)
{
  in_view += o.in_view;
  behind += o.behind;
  hidden += o.hidden;
  out_of_range += o.out_of_range;
  return *this;
}

SearchSplit splitSearch(const World& world, const SensorParams& sensors, const std::vector<PlanStep>& plan,
                        const std::vector<TraceEntry>& trace, const std::vector<Pose>& trajectory)
{
  if (trajectory.size() < trace.size())
    throw std::invalid_argument("splitSearch: " + std::to_string(trajectory.size()) + " poses for " +
                                std::to_string(trace.size()) + " trace entries");
  std::unordered_map<std::string, Cell> at;
  for (const Landmark& l : world.landmarks())
    at.emplace(l.colour, l.cell);
  std::vector<Cell> cells;
  cells.reserve(plan.size());
  for (const PlanStep& s : plan)
  {
    const auto it = at.find(s.colour);
    if (it == at.end())
      throw std::invalid_argument("splitSearch: record colour '" + s.colour + "' is no landmark of the world");
    cells.push_back(it->second);
  }
  SearchSplit split;
  for (size_t i = 0; i < trace.size(); ++i)
  {
    if (!trace[i].searching)
      continue;
    const size_t from = trace[i].current_point < 0 ? 0 : static_cast<size_t>(trace[i].current_point) + 1;
    switch (classify(world, sensors, cells, from, trajectory[i]))
    {
      case kInView:
        ++split.in_view;
        break;
      case kBehind:
        ++split.behind;
        break;
      case kHidden:
        ++split.hidden;
        break;
      case kOutOfRange:
        ++split.out_of_range;
        break;
    }
  }
  return split;
}

}  // namespace lab
}  // namespace lm_nav
