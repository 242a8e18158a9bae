// A throttle in wall time for the messages of a node that waits: ROS_*_THROTTLE counts ROS time,
// which in a lockstep run is simulated time and stands still while the node waits, so a waiting
// node's throttled warning came once (or, before the first tick at time 0, never).
#ifndef LM_NAV_ROS_WALL_THROTTLE_H
#define LM_NAV_ROS_WALL_THROTTLE_H

#include <ros/time.h>

namespace lm_nav
{
class WallThrottle
{
public:
  explicit WallThrottle(double seconds) : period_(seconds)
  {
  }
  /// True the first time, then at most once a period.
  bool due()
  {
    const ros::WallTime now = ros::WallTime::now();
    if (!last_.isZero() && now - last_ < period_)
      return false;
    last_ = now;
    return true;
  }

private:
  ros::WallDuration period_;
  ros::WallTime last_;
};
}  // namespace lm_nav

#endif  // LM_NAV_ROS_WALL_THROTTLE_H
