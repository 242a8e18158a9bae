// What the rostests share: waiting on a condition while spinning, running a shell command, reading a
// file whole.
#ifndef LM_NAV_TEST_ROS_ROS_TEST_UTIL_H
#define LM_NAV_TEST_ROS_ROS_TEST_UTIL_H

#include <ros/ros.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace lm_nav
{
namespace test
{
/// Spins until `done()` or `seconds` of wall time have passed; returns `done()`.
template <typename Pred>
bool waitFor(Pred done, double seconds)
{
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
  while (ros::ok() && !done() && ros::WallTime::now() < end)
  {
    ros::spinOnce();
    ros::WallDuration(0.005).sleep();
  }
  return done();
}

/// The exit status of `cmd` run by the shell, or -1 if it did not exit.
inline int run(const std::string& cmd)
{
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

inline std::string slurp(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace test
}  // namespace lm_nav

#endif  // LM_NAV_TEST_ROS_ROS_TEST_UTIL_H
