#include "lm_nav/core/sensors.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "lm_nav/core/param_text.h"

namespace lm_nav
{
namespace core
{
namespace
{
constexpr double kDegToRad = M_PI / 180.0;

/// A squared distance clearly beyond the range, with a margin for rounding: such objects are out
/// of range whatever hypot says, so they need no further test.
double clearlyOutOfRangeSquared(double range)
{
  return range * range * (1.0 + 1e-9) + 1e-9;
}
bool clearlyOutOfRange(double d2, double range)
{
  return d2 > clearlyOutOfRangeSquared(range);
}

/// The cells a segment crosses, one step at a time (cells unwrapped): the one walk that moves,
/// lines of sight and segment cell lists share.
class SegmentWalk
{
public:
  SegmentWalk(double ax, double ay, double bx, double by)
    : cx(World::floorToInt(ax)), cy(World::floorToInt(ay)), ex(World::floorToInt(bx)), ey(World::floorToInt(by))
  {
    const double dx = bx - ax;
    const double dy = by - ay;
    step_x = dx > 0 ? 1 : -1;
    step_y = dy > 0 ? 1 : -1;
    const double inf = std::numeric_limits<double>::infinity();
    delta_x_ = dx != 0.0 ? 1.0 / std::fabs(dx) : inf;
    delta_y_ = dy != 0.0 ? 1.0 / std::fabs(dy) : inf;
    t_x_ = dx != 0.0 ? (step_x > 0 ? (cx + 1 - ax) : (ax - cx)) * delta_x_ : inf;
    t_y_ = dy != 0.0 ? (step_y > 0 ? (cy + 1 - ay) : (ay - cy)) * delta_y_ : inf;
    // Bounded by the Manhattan distance in cells: guards against rounding at the far end.
    remaining_ = std::abs(ex - cx) + std::abs(ey - cy);
  }
  /// Enters the next cell (cx, cy); true when it stepped along x. Only while more().
  bool step()
  {
    --remaining_;
    if (t_x_ < t_y_)
    {
      cx += step_x;
      t_x_ += delta_x_;
      return true;
    }
    cy += step_y;
    t_y_ += delta_y_;
    return false;
  }
  /// False once the end cell is reached, or out of steps.
  bool more() const
  {
    return remaining_ > 0 && !atEnd();
  }
  bool atEnd() const
  {
    return cx == ex && cy == ey;
  }
  /// Steps left.
  int remaining() const
  {
    return remaining_;
  }

  int cx, cy;  ///< the cell it is in
  const int ex, ey;
  int step_x, step_y;

private:
  double delta_x_, delta_y_, t_x_, t_y_;
  int remaining_;
};

/// Calls fn(cell) for every cell the segment enters after its start cell, up to and including the
/// end cell (cells unwrapped); stops early when fn returns false. Returns false if stopped.
template <typename Fn>
bool walkSegment(double ax, double ay, double bx, double by, Fn fn)
{
  SegmentWalk walk(ax, ay, bx, by);
  while (walk.more())
  {
    walk.step();
    if (!fn(Cell{walk.cx, walk.cy}))
      return false;
  }
  return true;
}
}  // namespace

Pose poseAt(Cell c, double heading_deg)
{
  return Pose{c.x + 0.5, c.y + 0.5, heading_deg};
}

void KinematicsParams::validate() const
{
  if (!(turn_step_deg > 0.0 && turn_step_deg <= 180.0))
    throw std::invalid_argument(paramError("turn_step", turn_step_deg, "must be in (0, 180]"));
  if (!(step_length > 0.0 && step_length <= 1.0))
    throw std::invalid_argument(paramError("step_length", step_length, "must be in (0, 1]"));
}

bool applyAction(const World& world, Pose& pose, Action action, const KinematicsParams& params)
{
  ProbeDirections directions;
  return applyAction(world, pose, action, params, directions);
}

bool applyAction(const World& world, Pose& pose, Action action, const KinematicsParams& params,
                 ProbeDirections& directions)
{
  switch (action)
  {
    case Action::Stop:
      return false;
    case Action::GoLeft:
      pose.heading_deg = std::fmod(pose.heading_deg + params.turn_step_deg + 360.0, 360.0);
      return false;
    case Action::GoRight:
      pose.heading_deg = std::fmod(pose.heading_deg - params.turn_step_deg + 360.0, 360.0);
      return false;
    case Action::GoFwd:
    case Action::GoBack:
      break;
  }
  const double sign = action == Action::GoFwd ? 1.0 : -1.0;
  double cos_h, sin_h;
  directions.ahead(pose.heading_deg, cos_h, sin_h);
  const double nx = pose.x + sign * params.step_length * cos_h;
  const double ny = pose.y + sign * params.step_length * sin_h;
  const bool clear = walkSegment(pose.x, pose.y, nx, ny,
                                 [&](Cell c)
                                 {
                                   auto w = world.wrap(c);
                                   return w && !world.blocksMovement(*w);
                                 });
  if (!clear)
    return true;
  pose.x = nx;
  pose.y = ny;
  if (world.topology() == Topology::Torus)
  {
    pose.x -= world.width() * std::floor(pose.x / world.width());
    pose.y -= world.height() * std::floor(pose.y / world.height());
  }
  return false;
}

void SensorParams::validate() const
{
  if (!(view_range > 0.0))
    throw std::invalid_argument(paramError("view_range", view_range, "must be > 0"));
  if (!(probe_near_deg >= 0.0 && probe_near_deg <= 90.0))
    throw std::invalid_argument(paramError("probe_near", probe_near_deg, "must be in [0, 90]"));
  if (!(probe_far_deg >= 0.0 && probe_far_deg <= 90.0))
    throw std::invalid_argument(paramError("probe_far", probe_far_deg, "must be in [0, 90]"));
  if (!(probe_distance > 0.0))
    throw std::invalid_argument(paramError("probe_distance", probe_distance, "must be > 0"));
  if (!(bearing_noise_deg >= 0.0))
    throw std::invalid_argument(paramError("bearing_noise", bearing_noise_deg, "must be >= 0"));
  if (!(distance_noise_pct >= 0.0))
    throw std::invalid_argument(paramError("distance_noise", distance_noise_pct, "must be >= 0"));
  if (!(colour_confusion_prob >= 0.0 && colour_confusion_prob <= 1.0))
    throw std::invalid_argument(paramError("colour_confusion", colour_confusion_prob, "must be in [0, 1]"));
}

bool lineOfSight(const World& world, double ax, double ay, double bx, double by)
{
  double dx, dy;
  world.displacement(ax, ay, bx, by, dx, dy);
  SegmentWalk walk(ax, ay, ax + dx, ay + dy);
  if (!walk.more())
    return true;
  // The walk can only reach the end cell in its last step (it takes at most as many steps as the
  // cells are apart): the cells before it are all looked at, the last one only if it is not the end.
  const int before_last = walk.remaining() - 1;
  const uint8_t* sight = world.sightMask().data();
  const int width = world.width(), height = world.height();
  // The walk's cells are unwrapped; the grid cell follows them step by step, wrapped as it goes on
  // a torus, looked up only inside the grid on a bounded one.
  if (world.topology() == Topology::Torus)
  {
    const std::optional<Cell> start = world.wrap(Cell{walk.cx, walk.cy});
    int x = start->x, y = start->y;
    auto next = [&]
    {
      if (walk.step())
      {
        x += walk.step_x;
        x = x == width ? 0 : (x < 0 ? width - 1 : x);
      }
      else
      {
        y += walk.step_y;
        y = y == height ? 0 : (y < 0 ? height - 1 : y);
      }
      return sight[static_cast<size_t>(y) * width + x] != 0;
    };
    for (int k = 0; k < before_last; ++k)
    {
      if (next())
        return false;
    }
    return !next() || walk.atEnd();
  }
  auto next = [&]
  {
    walk.step();
    return static_cast<unsigned>(walk.cx) < static_cast<unsigned>(width) &&
           static_cast<unsigned>(walk.cy) < static_cast<unsigned>(height) &&
           sight[static_cast<size_t>(walk.cy) * width + walk.cx] != 0;
  };
  for (int k = 0; k < before_last; ++k)
  {
    if (next())
      return false;
  }
  return !next() || walk.atEnd();
}

void appendSegmentCells(double ax, double ay, double bx, double by, std::vector<Cell>& out)
{
  const Cell end = World::cellOf(bx, by);
  walkSegment(ax, ay, bx, by,
              [&](Cell c)
              {
                if (c != end)
                  out.push_back(c);
                return true;
              });
}

std::vector<Cell> segmentCells(double ax, double ay, double bx, double by)
{
  std::vector<Cell> cells;
  appendSegmentCells(ax, ay, bx, by, cells);
  return cells;
}

std::vector<Cell> cellsBetween(const World& world, double ax, double ay, double bx, double by)
{
  double dx, dy;
  world.displacement(ax, ay, bx, by, dx, dy);
  std::vector<Cell> cells;
  for (Cell c : segmentCells(ax, ay, ax + dx, ay + dy))
  {
    if (auto w = world.wrap(c))
      cells.push_back(*w);
  }
  return cells;
}

Sighting sight(const World& world, const Pose& pose, Cell object, const SensorParams& params)
{
  Sighting s;
  const double ox = object.x + 0.5;
  const double oy = object.y + 0.5;
  double dx, dy;
  world.displacement(pose.x, pose.y, ox, oy, dx, dy);
  // Most objects are far off: they are rejected without hypot; the rest get the exact test below.
  const double d2 = dx * dx + dy * dy;
  if (clearlyOutOfRange(d2, params.view_range))
  {
    s.distance = std::sqrt(d2);
    return s;
  }
  s.distance = std::hypot(dx, dy);
  if (s.distance > params.view_range)
    return s;
  if (s.distance < 1e-9)
  {
    // Standing on the object (the nest): it is simply here.
    s.bearing_deg = 90.0;
    s.visible = true;
    return s;
  }
  s.bearing_deg = bearingTo(dx, dy, pose.heading_deg);
  if (!inFieldOfView(s.bearing_deg))
    return s;
  if (params.occlusion && !lineOfSight(world, pose.x, pose.y, ox, oy))
    return s;
  s.visible = true;
  return s;
}

int ProbeDirections::find(double heading)
{
  if (entries_[current_].heading_deg == heading)
    return current_;
  for (int i = 0; i < kEntries; ++i)
  {
    if (entries_[i].heading_deg == heading)
      return current_ = i;
  }
  current_ = next_;
  next_ = (next_ + 1) % kEntries;
  Entry& e = entries_[current_];
  e.heading_deg = heading;
  e.probes = false;
  const double a = heading * kDegToRad;
  e.cos[kAhead] = std::cos(a);
  e.sin[kAhead] = std::sin(a);
  return current_;
}

void ProbeDirections::aim(double heading, const SensorParams& params)
{
  Entry& e = entries_[find(heading)];
  if (e.probes)
    return;
  e.probes = true;
  const double offsets[4] = {params.probe_near_deg, params.probe_far_deg, -params.probe_near_deg,
                             -params.probe_far_deg};
  for (int k = 0; k < 4; ++k)
  {
    const double a = (heading + offsets[k]) * kDegToRad;
    e.cos[k] = std::cos(a);
    e.sin[k] = std::sin(a);
  }
}

std::pair<bool, bool> obstacleProbes(const World& world, const Pose& pose, const SensorParams& params,
                                     ProbeDirections& directions)
{
  directions.aim(pose.heading_deg, params);
  auto blocked = [&](int k)
  {
    auto w = world.wrap(directions.probeCell(pose, params.probe_distance, k));
    return !w || world.blocksMovement(*w);
  };
  const bool left = blocked(0) || blocked(1);
  const bool right = blocked(2) || blocked(3);
  return {left, right};
}

std::pair<bool, bool> obstacleProbes(const World& world, const Pose& pose, const SensorParams& params)
{
  ProbeDirections directions;
  return obstacleProbes(world, pose, params, directions);
}

void appendLandmarksNear(const World& world, double x, double y, double radius, double range,
                         std::vector<uint32_t>& out)
{
  const double reach = range + radius + 0.05;  // the rest is a margin for rounding
  const std::vector<Landmark>& lms = world.landmarks();
  for (size_t i = 0; i < lms.size(); ++i)
  {
    double dx, dy;
    world.displacement(x, y, lms[i].cell.x + 0.5, lms[i].cell.y + 0.5, dx, dy);
    if (dx * dx + dy * dy <= reach * reach)
      out.push_back(static_cast<uint32_t>(i));
  }
}

std::vector<uint32_t> landmarksNear(const World& world, double x, double y, double radius, double range)
{
  std::vector<uint32_t> near;
  appendLandmarksNear(world, x, y, radius, range, near);
  return near;
}

namespace
{
/// The tests sight() makes, in its order, with its answers; what needs no exact test is decided
/// first without hypot or atan2. Made once per observation.
class Looker
{
public:
  Looker(const World& world, const Pose& pose, const SensorParams& params, ProbeDirections& directions)
    : world_(world), pose_(pose), params_(params)
  {
    directions.ahead(pose.heading_deg, ahead_x_, ahead_y_);
    const double r = params.view_range;
    clearly_out_ = clearlyOutOfRangeSquared(r);
    // Ranges so small that their square loses precision always get the exact test.
    clearly_in_ = r > 1e-100 ? r * r * (1.0 - 1e-9) : 0.0;
    // Headings far beyond a lap round bearingTo() too coarsely for the test of what lies behind.
    behind_test_ = std::fabs(pose.heading_deg) <= 1e6;
  }

  /// sight() of the object centred at (ox, oy); `distance` is set only when it is visible.
  Sighting look(double ox, double oy) const
  {
    Sighting s;
    double dx, dy;
    world_.displacement(pose_.x, pose_.y, ox, oy, dx, dy);
    const double d2 = dx * dx + dy * dy;
    if (d2 > clearly_out_)  // clearlyOutOfRange()
      return s;
    double distance = std::numeric_limits<double>::quiet_NaN();
    // Within (1 - 1e-9) of the range squared, hypot is within the range however it rounds.
    if (!(d2 < clearly_in_))
    {
      distance = std::hypot(dx, dy);
      if (distance > params_.view_range)
        return s;
    }
    if (d2 < 1e-16)  // hypot of anything further off is well above 1e-9
    {
      distance = std::hypot(dx, dy);
      if (distance < 1e-9)
      {
        s.bearing_deg = 90.0;
        s.distance = distance;
        s.visible = true;
        return s;
      }
    }
    // Clearly behind the robot (more than about 1e-5 degrees beyond the field of view's edges):
    // bearingTo() is outside 0..180 by far more than it can round.
    if (behind_test_ && dx * ahead_x_ + dy * ahead_y_ < -1e-7 * (std::fabs(dx) + std::fabs(dy)))
      return s;
    s.bearing_deg = bearingTo(dx, dy, pose_.heading_deg);
    if (!inFieldOfView(s.bearing_deg))
      return s;
    if (params_.occlusion && !lineOfSight(world_, pose_.x, pose_.y, ox, oy))
      return s;
    s.distance = std::isnan(distance) ? std::hypot(dx, dy) : distance;
    s.visible = true;
    return s;
  }

private:
  const World& world_;
  const Pose& pose_;
  const SensorParams& params_;
  double ahead_x_, ahead_y_;
  double clearly_out_;
  double clearly_in_;
  bool behind_test_;
};

/// What the locator reports of a visible object: the noisy bearing and distance, the band.
class Reporter
{
public:
  Reporter(const SensorParams& params, Rng& rng) : params_(params), rng_(rng)
  {
  }
  void report(const std::string& colour, const Sighting& s, std::vector<SeenObject>& out) const
  {
    out.emplace_back();
    SeenObject& o = out.back();
    o.colour = colour;
    o.bearing_deg = s.bearing_deg;
    double dist = s.distance;
    if (params_.bearing_noise_deg > 0.0)
      o.bearing_deg = std::clamp(s.bearing_deg + rng_.normal(0.0, params_.bearing_noise_deg), 0.0, kFieldOfViewDeg);
    if (params_.distance_noise_pct > 0.0)
      dist = std::max(0.0, dist * (1.0 + rng_.normal(0.0, params_.distance_noise_pct / 100.0)));
    o.direction = directionFromBearing(o.bearing_deg);
    o.distance = std::round(dist);  // the locator only gives a rough distance
  }

private:
  const SensorParams& params_;
  Rng& rng_;
};

/// The landmarks in view, gathered before they are reported: the observation's list is then
/// allocated once, at its size. Sighting draws nothing from the stream, so the reports draw in
/// the order they always did.
class SeenLandmarks
{
public:
  SeenLandmarks(const World& world, const SensorParams& params, Rng& rng, std::vector<SeenObject>& out)
    : lms_(world.landmarks()), params_(params), rng_(rng), reporter_(params, rng), out_(out)
  {
  }
  void add(size_t index, const Sighting& s)
  {
    if (count_ == kBuffer)
      flush();
    buffer_[count_++] = Entry{index, s.bearing_deg, s.distance};
  }
  /// Reports what was gathered, in order.
  void flush()
  {
    out_.reserve(out_.size() + count_);
    for (size_t n = 0; n < count_; ++n)
    {
      const size_t i = buffer_[n].index;
      Sighting s;
      s.visible = true;
      s.bearing_deg = buffer_[n].bearing_deg;
      s.distance = buffer_[n].distance;
      reporter_.report(lms_[i].colour, s, out_);
      if (params_.colour_confusion_prob > 0.0 && lms_.size() > 1 && rng_.bernoulli(params_.colour_confusion_prob))
      {
        // Mistaken for another landmark, never for itself.
        const int k = rng_.uniformInt(0, static_cast<int>(lms_.size()) - 2);
        out_.back().colour = lms_[static_cast<size_t>(k) >= i ? k + 1 : k].colour;
      }
    }
    count_ = 0;
  }

private:
  static constexpr size_t kBuffer = 16;
  const std::vector<Landmark>& lms_;
  const SensorParams& params_;
  Rng& rng_;
  Reporter reporter_;
  std::vector<SeenObject>& out_;
  struct Entry  // no initialisers: the buffer is filled as it is used
  {
    size_t index;
    double bearing_deg;
    double distance;
  };
  Entry buffer_[kBuffer];
  size_t count_ = 0;
};

/// The food sources in view, nearest first as the robot senses them (its distance, noise and
/// all): sources often share a colour, and a robot makes for the first object of the colour it
/// looks for.
template <typename Looker>
void reportSources(const World& world, const Looker& looker, const Reporter& reporter, std::vector<SeenObject>& out)
{
  std::vector<SeenObject> seen;
  for (const FoodSource& f : world.sources())
  {
    if (f.amount < 1)
      continue;
    const Sighting s = looker.look(f.cell.x + 0.5, f.cell.y + 0.5);
    if (s.visible)
      reporter.report(f.colour, s, seen);
  }
  std::stable_sort(seen.begin(), seen.end(),
                   [](const SeenObject& a, const SeenObject& b) { return a.distance < b.distance; });
  out.insert(out.end(), seen.begin(), seen.end());
}

/// observe() over `count` landmarks, the n-th being landmark index_of(n).
template <typename IndexOf>
Observation observeWith(const World& world, const Pose& pose, bool bump, int tick, const SensorParams& params, Rng& rng,
                        ProbeDirections& directions, size_t count, IndexOf index_of)
{
  Observation obs;
  obs.tick = tick;
  const Looker looker(world, pose, params, directions);
  const std::vector<Landmark>& lms = world.landmarks();
  SeenLandmarks seen(world, params, rng, obs.landmarks);
  for (size_t n = 0; n < count; ++n)
  {
    const size_t i = index_of(n);
    const Sighting s = looker.look(lms[i].cell.x + 0.5, lms[i].cell.y + 0.5);
    if (s.visible)
      seen.add(i, s);
  }
  seen.flush();
  const Reporter reporter(params, rng);
  if (world.target())
  {
    const Cell c = world.target()->cell;
    const Sighting s = looker.look(c.x + 0.5, c.y + 0.5);
    if (s.visible)
      reporter.report(world.target()->colour, s, obs.objects);
  }
  if (!world.sources().empty())
    reportSources(world, looker, reporter, obs.objects);
  const Cell home = world.home().cell;
  const Sighting nest = looker.look(home.x + 0.5, home.y + 0.5);
  if (nest.visible)
    reporter.report(world.home().nest_colour, nest, obs.objects);

  const auto probes = obstacleProbes(world, pose, params, directions);
  obs.obstacle_left = probes.first || bump;
  obs.obstacle_right = probes.second || bump;
  obs.bump = bump;
  return obs;
}
}  // namespace

Observation observe(const World& world, const Pose& pose, bool bump, int tick, const SensorParams& params, Rng& rng)
{
  ProbeDirections directions;
  return observeWith(world, pose, bump, tick, params, rng, directions, world.landmarks().size(),
                     [](size_t n) { return n; });
}

Observation observeAmong(const World& world, const Pose& pose, bool bump, int tick, const SensorParams& params,
                         Rng& rng, ProbeDirections& directions, const uint32_t* near, size_t count)
{
  return observeWith(world, pose, bump, tick, params, rng, directions, count,
                     [near](size_t n) { return size_t{near[n]}; });
}

}  // namespace core
}  // namespace lm_nav
