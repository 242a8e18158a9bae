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

RouteBehaviour behaviourFor(Direction last_dir, FrontSides sides)
{
  const bool fronts = sides == FrontSides::Bypass;
  switch (last_dir)
  {
    case Direction::R:
      return RouteBehaviour::BypassLeft;
    case Direction::L:
      return RouteBehaviour::BypassRight;
    case Direction::FR:
      return fronts ? RouteBehaviour::BypassLeft : RouteBehaviour::MoveTo;
    case Direction::FL:
      return fronts ? RouteBehaviour::BypassRight : RouteBehaviour::MoveTo;
    case Direction::F:
      return RouteBehaviour::MoveTo;
  }
  return RouteBehaviour::MoveTo;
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

std::vector<PlanStep> PackedRoute::plan(FrontSides sides) const
{
  std::vector<PlanStep> out;
  out.reserve(records_.size());
  for (size_t i = 0; i < records_.size(); ++i)
    out.push_back(PlanStep{i, records_[i].colour, behaviourFor(records_[i].last_dir, sides), records_[i].first_step});
  return out;
}

std::vector<PlanStep> PackedRoute::reversedPlan(FrontSides sides) const
{
  std::vector<PlanStep> out = plan(sides);
  std::reverse(out.begin(), out.end());
  for (PlanStep& s : out)
    s.behaviour = mirrored(s.behaviour);
  return out;
}

namespace
{
void checkStepOrder(bool any, int last_step, int step)
{
  if (any && step < last_step)
    throw std::invalid_argument("step " + std::to_string(step) + " comes after step " + std::to_string(last_step));
}

/// A colour seen at `step` continues its sighting `r` when it was seen this step or the one before;
/// then `r` is extended and true returned.
bool continueSighting(RouteRecord& r, int step, Direction dir)
{
  if (r.last_step != step - 1 && r.last_step != step)
    return false;
  r.last_step = step;
  r.last_dir = dir;
  return true;
}
}  // namespace

void RoutePacker::add(int step, Direction dir, const std::string& colour)
{
  checkStepOrder(any_, last_step_, step);
  any_ = true;
  last_step_ = step;
  ++raw_count_;
  const auto it = latest_.find(colour);
  if (it != latest_.end() && continueSighting(records_[it->second], step, dir))
    return;
  latest_[colour] = records_.size();
  records_.push_back(RouteRecord{step, dir, step, dir, colour});
}

PackedRoute RoutePacker::packed(const std::string& target_colour) const
{
  return PackedRoute(records_, target_colour);
}

StreamingRoutePacker::StreamingRoutePacker(Sink sink) : sink_(std::move(sink))
{
}

void StreamingRoutePacker::emit(std::vector<size_t>& bucket, int step)
{
  // A slot can sit in a bucket twice or have moved on to a later step: each open one that still
  // ends at `step` is emitted once.
  done_.clear();
  for (size_t slot : bucket)
  {
    Open& o = slots_[slot];
    if (o.open && o.record.last_step == step)
    {
      o.open = false;
      done_.push_back(slot);
    }
  }
  bucket.clear();
  std::sort(done_.begin(), done_.end(), [this](size_t a, size_t b) { return slots_[a].seq < slots_[b].seq; });
  for (size_t slot : done_)
    sink_(slots_[slot].record);
  open_count_ -= done_.size();
}

void StreamingRoutePacker::forgetClosedColours()
{
  kept_.clear();
  for (uint32_t entry : table_)
  {
    if (!entry)
      continue;
    const size_t slot = entry - 1;
    if (slots_[slot].open)
      kept_.push_back(slot);
    else
      free_.push_back(slot);
  }
  std::fill(table_.begin(), table_.end(), 0);
  known_ = 0;
  for (size_t slot : kept_)
    remember(slot);
}

namespace
{
/// FNV-1a: colours are short, and this is computed for every raw triple.
size_t colourHash(const std::string& colour)
{
  uint64_t h = 14695981039346656037ull;
  for (char c : colour)
    h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  return static_cast<size_t>(h ^ (h >> 29));
}
}  // namespace

size_t StreamingRoutePacker::find(const std::string& colour) const
{
  if (table_.empty())
    return kNone;
  const size_t mask = table_.size() - 1;
  for (size_t k = colourHash(colour) & mask;; k = (k + 1) & mask)
  {
    const uint32_t entry = table_[k];
    if (!entry)
      return kNone;
    if (slots_[entry - 1].record.colour == colour)
      return entry - 1;
  }
}

void StreamingRoutePacker::remember(size_t slot)
{
  // At most half full, so that probes stay short and always end.
  if (2 * (known_ + 1) > table_.size())
  {
    std::vector<uint32_t> old;
    old.swap(table_);
    table_.assign(std::max<size_t>(64, 2 * old.size()), 0);
    known_ = 0;
    for (uint32_t entry : old)
    {
      if (entry)
        remember(entry - 1);
    }
  }
  const size_t mask = table_.size() - 1;
  size_t k = colourHash(slots_[slot].record.colour) & mask;
  while (table_[k])
    k = (k + 1) & mask;
  table_[k] = static_cast<uint32_t>(slot + 1);
  ++known_;
}

void StreamingRoutePacker::add(int step, Direction dir, const std::string& colour)
{
  checkStepOrder(any_, last_step_, step);
  if (any_ && step > last_step_)
  {
    // Sightings that ended before step - 1 can no longer continue.
    emit(previous_, last_step_ - 1);
    if (step > last_step_ + 1)
      emit(current_, last_step_);
    else
      previous_.swap(current_);
    // Colours stay known after their sighting ends (the next one reuses the slot), but only a
    // bounded number of them, whatever the route's length.
    if (known_ > 2 * open_count_ + kKeptClosed)
      forgetClosedColours();
  }
  any_ = true;
  last_step_ = step;
  ++raw_count_;
  size_t slot = find(colour);
  if (slot == kNone)
  {
    slot = slots_.size();
    if (free_.empty())
    {
      slots_.emplace_back();
    }
    else
    {
      slot = free_.back();
      free_.pop_back();
    }
    // A slot is known by its record's colour, which stays its colour while it is known.
    slots_[slot].record.colour = colour;
    remember(slot);
  }
  Open& o = slots_[slot];
  current_.push_back(slot);
  // An open sighting ended at step - 1 or later, so it always continues.
  if (o.open && continueSighting(o.record, step, dir))
    return;
  o.record.first_step = o.record.last_step = step;
  o.record.first_dir = o.record.last_dir = dir;
  o.seq = record_count_++;
  o.open = true;
  ++open_count_;
}

void StreamingRoutePacker::finish()
{
  if (any_)
  {
    emit(previous_, last_step_ - 1);
    emit(current_, last_step_);
  }
  any_ = false;
  last_step_ = 0;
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
