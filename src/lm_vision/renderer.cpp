#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "lm_nav/vision/camera.h"

namespace lm_nav
{
namespace vision
{
namespace
{
constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
}  // namespace

Renderer::Renderer(const core::CameraParams& camera, const core::SensorParams& sensors)
  : p_(camera), sensors_(sensors), focal_(0.5 * camera.height / std::tan(0.5 * camera.vfov_deg * kDegToRad))
{
  p_.validate();
  background_.create(p_.height, p_.width, CV_8UC3);
  for (int row = 0; row < p_.height; ++row)
  {
    const core::Rgb c = row < p_.height / 2 ? Palette::sky() : Palette::floor();
    uint8_t* px = background_.ptr<uint8_t>(row);
    for (int k = 0; k < p_.width; ++k, px += 3)
      px[0] = c.r, px[1] = c.g, px[2] = c.b;
  }
  for (int col = 0; col < p_.width; ++col)
  {
    const double a = bearingOf(col) * kDegToRad;  // heading 90: the bearing is the angle from +x
    ray_x_.push_back(std::cos(a));
    ray_y_.push_back(std::sin(a));
  }
}

double Renderer::bearingOf(double column) const
{
  return 180.0 * (1.0 - (column + 0.5) / p_.width);
}

void Renderer::collect(const core::World& world, const Palette& palette, const core::Pose& pose)
{
  items_.clear();
  coverage_.clear();
  const double range = sensors_.view_range;
  // The palette is looked up only for what is in range: a frame sees a few of a world's landmarks.
  auto consider = [&](core::Cell cell, double radius, double height, const std::string& colour, int landmark)
  {
    double dx = 0, dy = 0;
    world.displacement(pose.x, pose.y, cell.x + 0.5, cell.y + 0.5, dx, dy);
    // As the locator: an object is in view when its centre is within the view range.
    if (dx * dx + dy * dy > range * range)
      return;
    const int entry = palette.entryOf(colour);
    if (entry <= 0)
      return;
    int slot = -1;
    if (landmark >= 0)
    {
      slot = static_cast<int>(coverage_.size());
      coverage_.push_back(LandmarkCoverage{landmark, 0, 0});
    }
    items_.push_back(Item{dx, dy, radius, height, palette.rgb(entry), landmark, slot});
  };
  const auto& landmarks = world.landmarks();
  for (size_t i = 0; i < landmarks.size(); ++i)
    consider(landmarks[i].cell, p_.landmark_radius, p_.landmark_height, landmarks[i].colour, static_cast<int>(i));
  if (world.target())
    consider(world.target()->cell, p_.object_radius, p_.object_height, world.target()->colour, -1);
  consider(world.home().cell, p_.object_radius, p_.object_height, world.home().nest_colour, -1);
}

void Renderer::gather(const core::World& world, const core::Pose& pose)
{
  reach_ = static_cast<int>(std::ceil(sensors_.view_range)) + 2;
  const int side = 2 * reach_ + 1;
  window_x0_ = core::World::floorToInt(pose.x) - reach_;
  window_y0_ = core::World::floorToInt(pose.y) - reach_;
  window_.assign(static_cast<size_t>(side) * static_cast<size_t>(side), 0);
  any_obstacle_ = false;
  if (world.topology() == core::Topology::Torus && world.obstacleCellCount() == 0)
    return;
  const bool inside = world.inside(core::Cell{window_x0_, window_y0_}) &&
                      world.inside(core::Cell{window_x0_ + side - 1, window_y0_ + side - 1});
  for (int j = 0; j < side; ++j)
    for (int i = 0; i < side; ++i)
    {
      const core::Cell cell{window_x0_ + i, window_y0_ + j};
      // Away from the edges (most frames) no cell needs wrapping.
      const auto c = inside ? std::optional<core::Cell>(cell) : world.wrap(cell);
      const uint8_t v = !c ? 2 : world.isObstacle(*c) ? 1 : 0;
      window_[static_cast<size_t>(j) * static_cast<size_t>(side) + static_cast<size_t>(i)] = v;
      any_obstacle_ = any_obstacle_ || v != 0;
    }
}

double Renderer::obstacleDepth(const core::Pose& pose, double ux, double uy) const
{
  // Grid traversal (Amanatides-Woo) from the robot's cell along the ray, to the view range.
  int cx = core::World::floorToInt(pose.x), cy = core::World::floorToInt(pose.y);
  const int sx = ux > 0 ? 1 : -1, sy = uy > 0 ? 1 : -1;
  const double inf = 1e30;
  const double dtx = ux != 0.0 ? std::fabs(1.0 / ux) : inf;
  const double dty = uy != 0.0 ? std::fabs(1.0 / uy) : inf;
  double tx = ux != 0.0 ? ((sx > 0 ? cx + 1 - pose.x : pose.x - cx) * dtx) : inf;
  double ty = uy != 0.0 ? ((sy > 0 ? cy + 1 - pose.y : pose.y - cy) * dty) : inf;
  const double limit = sensors_.view_range + 1.0;
  const int side = 2 * reach_ + 1;
  for (;;)
  {
    double t;
    if (tx < ty)
      t = tx, tx += dtx, cx += sx;
    else
      t = ty, ty += dty, cy += sy;
    // Within the limit the ray is within the window (its reach is the view range and two cells).
    if (t > limit)
      return inf;
    const int i = cx - window_x0_, j = cy - window_y0_;
    const uint8_t v = window_[static_cast<size_t>(j) * static_cast<size_t>(side) + static_cast<size_t>(i)];
    if (v == 2)
      return inf;  // off a bounded grid: nothing more to see
    if (v == 1)
      return t;
  }
}

void Renderer::drawSpan(cv::Mat& image, int column, double depth, double height, core::Rgb rgb) const
{
  const double horizon = 0.5 * p_.height;
  const double top = horizon - focal_ * (height - p_.mount_height) / depth;
  const double bottom = horizon + focal_ * p_.mount_height / depth;
  // Rows whose centres lie within [top, bottom).
  const int r0 = std::max(0, static_cast<int>(std::ceil(top - 0.5)));
  const int r1 = std::min(p_.height, static_cast<int>(std::ceil(bottom - 0.5)));
  for (int r = r0; r < r1; ++r)
  {
    uint8_t* px = image.ptr<uint8_t>(r) + 3 * column;
    px[0] = rgb.r;
    px[1] = rgb.g;
    px[2] = rgb.b;
  }
}

void Renderer::render(const core::World& world, const Palette& palette, const core::Pose& pose, cv::Mat& image,
                      core::Rng& rng)
{
  background_.copyTo(image);
  collect(world, palette, pose);
  gather(world, pose);
  // Each column's ray: the heading-90 directions turned by the heading less 90.
  const double turn = (pose.heading_deg - 90.0) * kDegToRad;
  const double ct = std::cos(turn), st = std::sin(turn);
  for (int col = 0; col < p_.width; ++col)
  {
    const double rx = ray_x_[static_cast<size_t>(col)], ry = ray_y_[static_cast<size_t>(col)];
    const double ux = ct * rx - st * ry, uy = st * rx + ct * ry;
    const double wall = any_obstacle_ ? obstacleDepth(pose, ux, uy) : 1e30;
    hits_.clear();
    for (size_t i = 0; i < items_.size(); ++i)
    {
      const Item& it = items_[i];
      const double along = it.dx * ux + it.dy * uy;
      const double across2 = it.dx * it.dx + it.dy * it.dy - along * along;
      if (along <= 0.0 || across2 > it.radius * it.radius)
        continue;
      hits_.push_back(Hit{along - std::sqrt(it.radius * it.radius - across2), static_cast<int>(i)});
    }
    // Far to near, so that the nearest is drawn last. With occlusion, walls hide what is behind.
    std::sort(hits_.begin(), hits_.end(), [](const Hit& a, const Hit& b) { return a.depth > b.depth; });
    if (wall < 1e29)
      drawSpan(image, col, std::max(wall, 0.05), p_.obstacle_height, Palette::obstacle());
    double front = sensors_.occlusion ? wall : 1e30;  // the nearest depth that covers the horizon
    for (const Hit& h : hits_)
    {
      const Item& it = items_[static_cast<size_t>(h.item)];
      if (sensors_.occlusion && h.depth > wall)
        continue;
      drawSpan(image, col, std::max(h.depth, 0.05), it.height, it.rgb);
    }
    // Coverage: a landmark is in front in this column when nothing nearer crosses the horizon.
    for (const Hit& h : hits_)
      front = std::min(front, h.depth);
    for (const Hit& h : hits_)
    {
      const Item& it = items_[static_cast<size_t>(h.item)];
      if (it.slot < 0)
        continue;
      LandmarkCoverage& c = coverage_[static_cast<size_t>(it.slot)];
      ++c.columns;
      c.in_front += h.depth <= front;
    }
  }
  if (p_.pixel_noise > 0.0 || p_.blur > 0.0 || p_.gain != 1.0 || p_.hue_shift_deg != 0.0)
    addNoise(image, rng);
}

void Renderer::addNoise(cv::Mat& image, core::Rng& rng) const
{
  if (p_.hue_shift_deg != 0.0)
  {
    cv::Mat hsv;
    cv::cvtColor(image, hsv, cv::COLOR_RGB2HSV_FULL);
    const int shift = static_cast<int>(std::lround(p_.hue_shift_deg * 256.0 / 360.0));
    for (int r = 0; r < hsv.rows; ++r)
    {
      uint8_t* px = hsv.ptr<uint8_t>(r);
      for (int c = 0; c < hsv.cols; ++c, px += 3)
        px[0] = static_cast<uint8_t>((px[0] + shift + 256) & 0xff);
    }
    cv::cvtColor(hsv, image, cv::COLOR_HSV2RGB_FULL);
  }
  if (p_.gain != 1.0)
    image.convertTo(image, -1, p_.gain, 0.0);
  if (p_.blur > 0.0)
    cv::GaussianBlur(image, image, cv::Size(0, 0), p_.blur);
  if (p_.pixel_noise > 0.0)
  {
    cv::Mat noise(image.size(), CV_16SC3);
    cv::RNG cv_rng(rng.next());  // seeded from the camera's own stream: the same seed, the same noise
    cv_rng.fill(noise, cv::RNG::NORMAL, 0.0, p_.pixel_noise);
    cv::Mat wide;
    image.convertTo(wide, CV_16SC3);
    wide += noise;
    wide.convertTo(image, CV_8UC3);
  }
}

}  // namespace vision
}  // namespace lm_nav
