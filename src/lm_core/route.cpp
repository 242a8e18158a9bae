#include "lm_nav/core/route.h"

#include <algorithm>
#include <stdexcept>

namespace lm_nav
{
namespace core
{
std::ostream& operator<<(std::ostream& os, const RouteRecord& r)
{
  return os << '[' << r.first_step << ", " << toString(r.first_dir) << ", " << r.last_step << ", "
            << toString(r.last_dir) << ", " << r.colour << ']';
}

const char* toString(RouteBehaviour b)
{
  switch (b)
  {
    case RouteBehaviour::BypassLeft:
      return "BypassLeft";
    case RouteBehaviour::BypassRight:
      return "BypassRight";
    case RouteBehaviour::MoveTo:
      return "MoveTo";
  }
  return "?";
}

RouteBehaviour behaviourFor(Direction last_dir)
{
  switch (last_dir)
  {
    case Direction::R:
      return RouteBehaviour::BypassLeft;
    case Direction::L:
      return RouteBehaviour::BypassRight;
    default:
      return RouteBehaviour::MoveTo;
  }
}

RouteBehaviour mirrored(RouteBehaviour b)
{
  if (b == RouteBehaviour::BypassLeft)
    return RouteBehaviour::BypassRight;
  if (b == RouteBehaviour::BypassRight)
    return RouteBehaviour::BypassLeft;
  return b;
}

PackedRoute::PackedRoute(std::vector<RouteRecord> records, std::string target_colour)
  : records_(std::move(records)), target_colour_(std::move(target_colour))
{
  std::stable_sort(records_.begin(), records_.end(),
                   [](const RouteRecord& a, const RouteRecord& b) { return a.last_step < b.last_step; });
}

std::vector<PlanStep> PackedRoute::plan() const
{
  std::vector<PlanStep> out;
  out.reserve(records_.size());
  for (size_t i = 0; i < records_.size(); ++i)
    out.push_back(PlanStep{i, records_[i].colour, behaviourFor(records_[i].last_dir), records_[i].first_step});
  return out;
}

std::vector<PlanStep> PackedRoute::reversedPlan() const
{
  std::vector<PlanStep> out = plan();
  std::reverse(out.begin(), out.end());
  for (PlanStep& s : out)
    s.behaviour = mirrored(s.behaviour);
  return out;
}

void RoutePacker::add(int step, Direction dir, const std::string& colour)
{
  if (any_ && step < last_step_)
    throw std::invalid_argument("step " + std::to_string(step) + " comes after step " + std::to_string(last_step_));
  any_ = true;
  last_step_ = step;
  ++raw_count_;
  const auto it = latest_.find(colour);
  if (it != latest_.end())
  {
    RouteRecord& r = records_[it->second];
    if (r.last_step == step - 1 || r.last_step == step)
    {
      r.last_step = step;
      r.last_dir = dir;
      return;
    }
  }
  latest_[colour] = records_.size();
  records_.push_back(RouteRecord{step, dir, step, dir, colour});
}

PackedRoute RoutePacker::packed(const std::string& target_colour) const
{
  return PackedRoute(records_, target_colour);
}

PackedRoute pack(const std::vector<RawTriple>& raw, const std::string& target_colour)
{
  RoutePacker p;
  for (const RawTriple& t : raw)
    p.add(t);
  return p.packed(target_colour);
}

}  // namespace core
}  // namespace lm_nav
