#include "lm_nav/core/simulator.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "lm_nav/core/param_text.h"

namespace lm_nav
{
namespace core
{
const char* toString(Sensing s)
{
  return s == Sensing::Truth ? "truth" : "camera";
}

namespace
{
void require(bool ok, const char* key, double value, const char* what)
{
  if (!ok)
    throw std::invalid_argument(paramError(key, value, what));
}
}  // namespace

void CameraParams::validate() const
{
  // An image of at most 4096 x 1024 pixels: the renderer's buffers are sized from these.
  require(width >= 8 && width <= 4096, "image_width", width, "must be in [8, 4096]");
  require(height >= 8 && height <= 1024, "image_height", height, "must be in [8, 1024]");
  require(vfov_deg > 0.0 && vfov_deg < 170.0, "image_vfov", vfov_deg, "must be in (0, 170)");
  require(mount_height > 0.0 && mount_height < landmark_height, "camera_mount", mount_height,
          "must be above the floor and below the landmarks' tops");
  require(landmark_radius > 0.0 && landmark_radius <= 0.5, "landmark_radius", landmark_radius, "must be in (0, 0.5]");
  require(landmark_height > 0.0, "landmark_height", landmark_height, "must be > 0");
  require(object_radius > 0.0 && object_radius <= 0.5, "object_radius", object_radius, "must be in (0, 0.5]");
  require(object_height > 0.0, "object_height", object_height, "must be > 0");
  require(obstacle_height > 0.0, "obstacle_height", obstacle_height, "must be > 0");
  require(pixel_noise >= 0.0 && pixel_noise <= 128.0, "image_noise", pixel_noise, "must be in [0, 128]");
  require(blur >= 0.0 && blur <= 10.0, "image_blur", blur, "must be in [0, 10]");
  require(gain > 0.0 && gain <= 4.0, "image_gain", gain, "must be in (0, 4]");
  require(hue_shift_deg >= -180.0 && hue_shift_deg <= 180.0, "image_hue_shift", hue_shift_deg,
          "must be in [-180, 180]");
}

void SimParams::validate() const
{
  sensors.validate();
  kinematics.validate();
  camera.validate();
  if (!(slip >= 0.0 && slip <= 1.0))
    throw std::invalid_argument(paramError("slip", slip, "must be in [0, 1]"));
}

Simulator::Simulator(const World& world, const SimParams& params, Rng rng) : world_(world), params_(params), rng_(rng)
{
  params_.validate();
  // The camera draws from a stream of its own: truth-sensing runs keep their numbers.
  constexpr uint64_t kCameraStream = 0xca3e7a;
  if (params_.sensing == Sensing::Camera)
  {
    if (!params_.locator)
      throw std::invalid_argument(paramTextError("sensing", "camera", "no camera was given to this simulator"));
    locator_ = (*params_.locator)(world_, rng_.fork(kCameraStream));
  }
}

int Simulator::addRobot(const Pose& pose)
{
  robots_.push_back(Robot{pose, false, ProbeDirections()});
  return static_cast<int>(robots_.size()) - 1;
}

void Simulator::place(int id, const Pose& pose)
{
  Robot& r = robots_.at(static_cast<size_t>(id));
  r.pose = pose;
  r.bump = false;
}

std::pair<uint32_t, uint32_t> Simulator::landmarksNearSquare(Cell c)
{
  const int across = (world_.width() + kNearSide - 1) / kNearSide;
  if (near_.empty())
    near_.assign(static_cast<size_t>(across) * ((world_.height() + kNearSide - 1) / kNearSide), {kUnknown, 0});
  const int sx = c.x / kNearSide, sy = c.y / kNearSide;
  std::pair<uint32_t, uint32_t>& n = near_[static_cast<size_t>(sy) * across + sx];
  if (n.first == kUnknown)
  {
    // Every point of the square is within half its diagonal of its centre.
    const double half = 0.5 * kNearSide;
    const size_t first = near_pool_.size();
    appendLandmarksNear(world_, sx * kNearSide + half, sy * kNearSide + half, half * std::sqrt(2.0),
                        params_.sensors.view_range, near_pool_);
    n = {static_cast<uint32_t>(first), static_cast<uint32_t>(near_pool_.size() - first)};
  }
  return n;
}

Observation Simulator::observe(int id)
{
  Robot& r = robots_.at(static_cast<size_t>(id));
  const Cell c = World::cellOf(r.pose.x, r.pose.y);
  if (!world_.inside(c))  // a pose rounded onto the far edge: every landmark is looked at
  {
    Observation obs = core::observe(world_, r.pose, r.bump, tick_, params_.sensors, rng_);
    if (locator_)
      locator_->locate(world_, r.pose, obs);
    return obs;
  }
  const std::pair<uint32_t, uint32_t> near = landmarksNearSquare(c);
  Observation obs = observeAmong(world_, r.pose, r.bump, tick_, params_.sensors, rng_, r.probes,
                                 near_pool_.data() + near.first, near.second);
  if (locator_)
    locator_->locate(world_, r.pose, obs);
  for (int k = 0; k < 4 && !occupied_.empty(); ++k)
  {
    if (occupied(r.probes.probeCell(r.pose, params_.sensors.probe_distance, k)))
      (k < 2 ? obs.obstacle_left : obs.obstacle_right) = true;
  }
  return obs;
}

bool Simulator::occupied(Cell c) const
{
  const auto w = world_.wrap(c);
  return w && std::find(occupied_.begin(), occupied_.end(), *w) != occupied_.end();
}

void Simulator::apply(int id, Action action)
{
  Robot& r = robots_.at(static_cast<size_t>(id));
  // Motion noise: no draw at all without slip, so noise-free runs keep their streams.
  if (params_.slip > 0.0 && action != Action::Stop && rng_.bernoulli(params_.slip))
  {
    if (action == Action::GoFwd || action == Action::GoBack)
    {
      r.bump = false;  // the move did not happen, and nothing tells the robot
      return;
    }
    if (rng_.bernoulli(0.5))
    {
      r.bump = false;  // a turn of 0 steps
      return;
    }
    applyAction(world_, r.pose, action, params_.kinematics, r.probes);  // a turn of 2 steps
  }
  const Pose before = r.pose;
  r.bump = applyAction(world_, r.pose, action, params_.kinematics, r.probes);
  const Cell from = World::cellOf(before.x, before.y);
  const Cell to = World::cellOf(r.pose.x, r.pose.y);
  if (!r.bump && !occupied_.empty() && !(to == from) && occupied(to))
  {
    r.pose = before;  // another robot is there: the move is blocked as by a wall
    r.bump = true;
  }
}

bool Simulator::reached(int id, Cell object, double reach) const
{
  const Sighting s = sight(world_, pose(id), object, params_.sensors);
  return s.visible && std::round(s.distance) <= reach;
}

}  // namespace core
}  // namespace lm_nav
