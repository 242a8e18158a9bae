// What the rostests share: waiting on a condition while spinning, the start handshake with lm_sim,
// running a shell command, reading a file whole.
#ifndef LM_NAV_TEST_ROS_ROS_TEST_UTIL_H
#define LM_NAV_TEST_ROS_ROS_TEST_UTIL_H

#include <ros/ros.h>
#include <std_srvs/Trigger.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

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

/// The rostests' handshake with lm_sim (started with ~wait_for_start): once every one of `subs`
/// hears its publisher, lm_sim's `~start` is called. The empty string when the trial started,
/// else what went wrong.
inline std::string startWhenConnected(const std::vector<const ros::Subscriber*>& subs)
{
  const bool connected = waitFor(
      [&]
      {
        for (const ros::Subscriber* sub : subs)
        {
          if (sub->getNumPublishers() == 0)
            return false;
        }
        return true;
      },
      60);
  if (!connected)
    return "the graph never connected";
  if (!ros::service::waitForService("/lm_sim/start", 10000))
    return "no /lm_sim/start service";
  std_srvs::Trigger start;
  if (!ros::service::call("/lm_sim/start", start))
    return "the call of /lm_sim/start failed";
  return start.response.success ? "" : "/lm_sim/start refused: " + start.response.message;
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
