// Route description: raw triples, online packing into sighting records (method section 4), and the
// follower's plans (Table 2, section 8).
#ifndef LM_NAV_CORE_ROUTE_H
#define LM_NAV_CORE_ROUTE_H

#include <cstdint>
#include <functional>
#include <ostream>
#include <string>
#include <unordered_map>
#include <vector>

#include "lm_nav/core/direction.h"

namespace lm_nav
{
namespace core
{
/// One landmark seen at one step: p_n(C, Dir, Dist).
struct RawTriple
{
  int step = 0;
  Direction dir = Direction::F;
  std::string colour;
  double distance = 0.0;  ///< kept in the raw route, dropped by packing on purpose
};

/// One sighting: the landmark entered the view at first_step and was last seen at last_step.
struct RouteRecord
{
  int first_step = 0;
  Direction first_dir = Direction::F;
  int last_step = 0;
  Direction last_dir = Direction::F;
  std::string colour;

  bool operator==(const RouteRecord& o) const
  {
    return first_step == o.first_step && first_dir == o.first_dir && last_step == o.last_step &&
           last_dir == o.last_dir && colour == o.colour;
  }
};

/// "[first_step, first_dir, last_step, last_dir, colour]", as the method writes records.
std::ostream& operator<<(std::ostream& os, const RouteRecord& r);

/// What the follower does with a record (Table 2).
enum class RouteBehaviour
{
  BypassLeft,   ///< last seen R (or FR, FrontSides::Bypass): pass X keeping it on the right
  BypassRight,  ///< last seen L (or FL, FrontSides::Bypass): pass X keeping it on the left
  MoveTo        ///< last seen F (and FL or FR, FrontSides::MoveTo)
};
const char* toString(RouteBehaviour b);
/// What becomes of a record whose landmark was last seen front-left or front-right. With the
/// 45-degree turn such a landmark leaves the field of view over that side, as the robot turns away
/// from it: it was on that side when it left, as an R or L one is.
enum class FrontSides
{
  MoveTo,  ///< MoveTo, as F: the paper's Table 2
  Bypass   ///< bypassed as R and L are, keeping it on the side over which it left the view
};
RouteBehaviour behaviourFor(Direction last_dir, FrontSides sides);
/// BypassLeft <-> BypassRight; MoveTo stays (homing runs the route backwards).
RouteBehaviour mirrored(RouteBehaviour b);

/// One step of a plan: which record (index into the route's records) and what to do about it.
struct PlanStep
{
  size_t record = 0;
  std::string colour;
  RouteBehaviour behaviour = RouteBehaviour::MoveTo;
  int first_step = 0;  ///< the scout's step at which the sighting began
};

/// The packed route P': records sorted by last_step (ties in recording order), plus the colour of
/// the target the route leads to.
class PackedRoute
{
public:
  PackedRoute() = default;
  /// Takes records in recording order and sorts them (stable) by last_step.
  explicit PackedRoute(std::vector<RouteRecord> records, std::string target_colour = "");

  const std::vector<RouteRecord>& records() const
  {
    return records_;
  }
  size_t size() const
  {
    return records_.size();
  }
  bool empty() const
  {
    return records_.empty();
  }
  const std::string& targetColour() const
  {
    return target_colour_;
  }
  bool operator==(const PackedRoute& o) const
  {
    return records_ == o.records_ && target_colour_ == o.target_colour_;
  }

  /// The follower's plan, in route order.
  std::vector<PlanStep> plan(FrontSides sides) const;
  /// The homing plan: reverse order, bypass sides swapped.
  std::vector<PlanStep> reversedPlan(FrontSides sides) const;

private:
  std::vector<RouteRecord> records_;
  std::string target_colour_;
};

/// Packs a raw route online, one triple at a time.
class RoutePacker
{
public:
  /// Steps must not decrease (std::invalid_argument otherwise). The same colour twice in one step
  /// (possible with colour confusion) continues the same sighting.
  void add(int step, Direction dir, const std::string& colour);
  void add(const RawTriple& t)
  {
    add(t.step, t.dir, t.colour);
  }

  /// Records in recording (creation) order.
  const std::vector<RouteRecord>& records() const
  {
    return records_;
  }
  size_t rawCount() const
  {
    return raw_count_;
  }
  PackedRoute packed(const std::string& target_colour = "") const;

private:
  std::vector<RouteRecord> records_;
  std::unordered_map<std::string, size_t> latest_;  ///< colour -> its most recent record
  size_t raw_count_ = 0;
  int last_step_ = 0;
  bool any_ = false;
};

/// Packs a raw route online like RoutePacker, but hands each record to `sink` as soon as it is
/// finished, already in route order (last_step, ties in recording order: PackedRoute's order).
/// A sighting is finished once a step passes without it, so only the sightings of the last two
/// steps are held: memory follows the colours in view at once, not the route's length.
class StreamingRoutePacker
{
public:
  using Sink = std::function<void(const RouteRecord&)>;
  explicit StreamingRoutePacker(Sink sink);

  /// As RoutePacker::add(); may emit finished records.
  void add(int step, Direction dir, const std::string& colour);
  void add(const RawTriple& t)
  {
    add(t.step, t.dir, t.colour);
  }
  /// Emits the sightings still open; the route ends here (further adds start afresh).
  void finish();

  size_t rawCount() const
  {
    return raw_count_;
  }
  /// Records created so far, emitted or open.
  size_t recordCount() const
  {
    return record_count_;
  }
  /// Sightings not yet emitted.
  size_t openCount() const
  {
    return open_count_;
  }

private:
  struct Open
  {
    RouteRecord record;
    size_t seq = 0;     ///< creation order, for ties
    bool open = false;  ///< false once emitted: the slot waits for its colour's next sighting
  };
  static constexpr size_t kKeptClosed = 1024;  ///< colours remembered beyond the open ones
  /// Emits the records of `bucket` that still end at `step`, in creation order.
  void emit(std::vector<size_t>& bucket, int step);
  void forgetClosedColours();
  static constexpr size_t kNone = static_cast<size_t>(-1);
  /// The slot known by `colour`, or kNone.
  size_t find(const std::string& colour) const;
  /// Makes `slot` known by its record's colour.
  void remember(size_t slot);

  Sink sink_;
  std::vector<Open> slots_;
  std::vector<size_t> free_;
  /// Known colours, open addressing: slot + 1 (0 = empty) at the colour's hash, probing on.
  std::vector<uint32_t> table_;
  size_t known_ = 0;
  std::vector<size_t> kept_;      ///< forgetClosedColours()'s scratch
  std::vector<size_t> previous_;  ///< slots last touched at last_step_ - 1 (stale entries skipped)
  std::vector<size_t> current_;   ///< slots last touched at last_step_
  std::vector<size_t> done_;      ///< scratch for emit()
  size_t raw_count_ = 0;
  size_t record_count_ = 0;
  size_t open_count_ = 0;
  int last_step_ = 0;
  bool any_ = false;
};

/// Packs a whole raw route at once.
PackedRoute pack(const std::vector<RawTriple>& raw, const std::string& target_colour = "");

}  // namespace core
}  // namespace lm_nav

#endif  // LM_NAV_CORE_ROUTE_H
