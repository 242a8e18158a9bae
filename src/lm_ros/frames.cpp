#include "lm_nav/ros/frames.h"

#include <tf2/LinearMath/Quaternion.h>

#include <cmath>
#include <stdexcept>

#include "lm_nav/ros/params.h"

namespace lm_nav
{
namespace
{
constexpr double kDegToRad = M_PI / 180.0;

std::string readFrameId(const ros::NodeHandle& pnh, const std::string& key, const std::string& fallback)
{
  const std::string id = readString(pnh, key, fallback);
  // A robot's frames are "<robot>/<id>": a '/' in the id would make them ambiguous.
  if (id.empty() || id.find('/') != std::string::npos)
    throw std::invalid_argument(core::paramTextError(privateName(key), id, "expected a plain frame id (no '/')"));
  return id;
}
}  // namespace

tf2::Transform Frames::toTf(const core::Pose& pose) const
{
  tf2::Quaternion q;
  q.setRPY(0.0, 0.0, pose.heading_deg * kDegToRad);
  return tf2::Transform(q, tf2::Vector3(pose.x * cell_size, pose.y * cell_size, 0.0));
}

Frames readFrames(const ros::NodeHandle& pnh)
{
  Frames f;
  f.map = readFrameId(pnh, "map_frame", f.map);
  f.odom = readFrameId(pnh, "odom_frame", f.odom);
  f.base = readFrameId(pnh, "base_frame", f.base);
  if (f.odom == f.base)
    throw std::invalid_argument("parameters '~odom_frame' and '~base_frame' are both '" + f.odom + "'");
  f.cell_size = readNumber(pnh, "cell_size", f.cell_size);
  if (!(f.cell_size > 0.0 && std::isfinite(f.cell_size)))
    throw std::invalid_argument(core::paramError("~cell_size", f.cell_size, "must be > 0"));
  return f;
}

std::vector<std::string> frameParamKeys()
{
  return {"map_frame", "odom_frame", "base_frame", "cell_size"};
}

void Odometer::count(core::Action action, bool blocked)
{
  dx_ = dyaw_ = 0.0;
  switch (action)
  {
    case core::Action::Stop:
      return;
    case core::Action::GoLeft:
      dyaw_ = kinematics_.turn_step_deg * kDegToRad;
      break;
    case core::Action::GoRight:
      dyaw_ = -kinematics_.turn_step_deg * kDegToRad;
      break;
    case core::Action::GoFwd:
    case core::Action::GoBack:
      if (!blocked)
        dx_ = (action == core::Action::GoFwd ? 1.0 : -1.0) * kinematics_.step_length * cell_size_;
      break;
  }
  const double c = std::cos(yaw_), sn = std::sin(yaw_);
  x_ += dx_ * c;
  y_ += dx_ * sn;
  const double move_var = slip_ * (1.0 - slip_) * dx_ * dx_;
  var_xx_ += move_var * c * c;
  var_xy_ += move_var * c * sn;
  var_yy_ += move_var * sn * sn;
  var_yaw_ += slip_ * dyaw_ * dyaw_;
  // Kept in (-pi, pi]: REP-103 yaw, and no drift of the angle's magnitude over long runs.
  yaw_ = std::remainder(yaw_ + dyaw_, 2.0 * M_PI);
}

std::array<double, 36> Odometer::poseCovariance() const
{
  std::array<double, 36> c{};
  c[0] = var_xx_;
  c[1] = c[6] = var_xy_;
  c[7] = var_yy_;
  c[35] = var_yaw_;
  return c;
}

std::array<double, 36> Odometer::twistCovariance(double tick_period) const
{
  std::array<double, 36> c{};
  const double t2 = tick_period * tick_period;
  c[0] = slip_ * (1.0 - slip_) * dx_ * dx_ / t2;
  c[35] = slip_ * dyaw_ * dyaw_ / t2;
  return c;
}

tf2::Transform Odometer::pose() const
{
  tf2::Quaternion q;
  q.setRPY(0.0, 0.0, yaw_);
  return tf2::Transform(q, tf2::Vector3(x_, y_, 0.0));
}

geometry_msgs::Transform toMsg(const tf2::Transform& t)
{
  geometry_msgs::Transform m;
  m.translation.x = t.getOrigin().x();
  m.translation.y = t.getOrigin().y();
  m.translation.z = t.getOrigin().z();
  const tf2::Quaternion q = t.getRotation();
  m.rotation.x = q.x();
  m.rotation.y = q.y();
  m.rotation.z = q.z();
  m.rotation.w = q.w();
  return m;
}

bool extendPath(nav_msgs::Path& path, const geometry_msgs::PoseStamped& pose)
{
  const size_t n = path.poses.size();
  if (n >= 1)
  {
    const geometry_msgs::Point& b = path.poses[n - 1].pose.position;
    const geometry_msgs::Point& c = pose.pose.position;
    const double bcx = c.x - b.x, bcy = c.y - b.y;
    bool straight = std::abs(bcx) < 1e-9 && std::abs(bcy) < 1e-9;  // a turn in place, or a bump
    if (n >= 2 && !straight)
    {
      const geometry_msgs::Point& a = path.poses[n - 2].pose.position;
      const double abx = b.x - a.x, aby = b.y - a.y;
      const double cross = abx * bcy - aby * bcx, dot = abx * bcx + aby * bcy;
      straight = dot > 0.0 && std::abs(cross) <= 1e-9 * dot;
    }
    if (straight)
    {
      path.poses[n - 1] = pose;
      return false;
    }
  }
  path.poses.push_back(pose);
  return true;
}

geometry_msgs::Pose poseMsg(const tf2::Transform& t)
{
  const geometry_msgs::Transform m = toMsg(t);
  geometry_msgs::Pose p;
  p.position.x = m.translation.x;
  p.position.y = m.translation.y;
  p.position.z = m.translation.z;
  p.orientation = m.rotation;
  return p;
}

}  // namespace lm_nav
