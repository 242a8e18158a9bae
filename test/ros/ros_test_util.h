// What the rostests share: waiting on a condition while spinning, the start handshake with lm_sim,
// running a shell command, reading a file whole.
#ifndef LM_NAV_TEST_ROS_ROS_TEST_UTIL_H
#define LM_NAV_TEST_ROS_ROS_TEST_UTIL_H

#include <ros/ros.h>
#include <signal.h>
#include <std_srvs/Trigger.h>
#include <sys/wait.h>
#include <unistd.h>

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

/// What a launch that should keep running logged, for runUntilLogged.
struct KeptRunning
{
  std::string log;             ///< its output, stdout and stderr
  bool all_logged = false;     ///< every expected text appeared in it
  bool still_running = false;  ///< it had not ended by itself when they had (or when time was up)
};

/// Starts `cmd`, one simple command (e.g. a roslaunch expected not to end by itself), in the background with its output
/// in `log_file`, and waits until every one of `texts` is in that output or `seconds` have passed, however long the
/// machine takes to start it; then interrupts it (SIGINT, as Ctrl-C) and waits for it to end.
inline KeptRunning runUntilLogged(const std::string& cmd, const std::string& log_file,
                                  const std::vector<std::string>& texts, double seconds)
{
  const std::string pid_file = log_file + ".pid";
  KeptRunning r;
  if (run(cmd + " > '" + log_file + "' 2>&1 & echo $! > '" + pid_file + "'") != 0)
    return r;
  const pid_t pid = static_cast<pid_t>(std::atol(slurp(pid_file).c_str()));
  // Its parent, the shell, is gone: it ends as a zombie of an init that may never reap it.
  auto alive = [pid]
  {
    if (pid <= 0 || ::kill(pid, 0) != 0)
      return false;
    const std::string stat = slurp("/proc/" + std::to_string(pid) + "/stat");
    const size_t paren = stat.rfind(')');
    return paren != std::string::npos && paren + 2 < stat.size() && stat[paren + 2] != 'Z';
  };
  auto logged = [&]
  {
    const std::string text = slurp(log_file);
    for (const std::string& t : texts)
    {
      if (text.find(t) == std::string::npos)
        return false;
    }
    return true;
  };
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
  while (alive() && !logged() && ros::WallTime::now() < end)
    ros::WallDuration(0.1).sleep();
  r.still_running = alive();
  r.all_logged = logged();
  if (pid > 0)
    ::kill(pid, SIGINT);
  const ros::WallTime stop = ros::WallTime::now() + ros::WallDuration(20.0);
  while (alive() && ros::WallTime::now() < stop)
    ros::WallDuration(0.1).sleep();
  if (alive())
    ::kill(pid, SIGKILL);
  r.log = slurp(log_file);
  return r;
}

/// `cmd` run in the background, its output in `log`, until stop() or the end of the scope: a
/// failed assertion does not leave it running on the master.
class Background
{
public:
  Background(const std::string& cmd, const std::string& log)
  {
    run(cmd + " > '" + log + "' 2>&1 & echo $! > '" + log + ".pid'");
    pid_ = static_cast<pid_t>(std::atol(slurp(log + ".pid").c_str()));
  }
  Background(const Background&) = delete;
  Background& operator=(const Background&) = delete;
  ~Background()
  {
    stop();
  }
  void stop()
  {
    if (pid_ <= 0)
      return;
    const pid_t pid = pid_;
    pid_ = 0;
    ::kill(pid, SIGINT);
    // Wall time, no ROS spinning (a test may not have started its node); a zombie has ended.
    for (int k = 0; k < 400 && alive(pid); ++k)
      ::usleep(50000);
  }
  bool running() const
  {
    return pid_ > 0 && alive(pid_);
  }
  static bool alive(pid_t pid)
  {
    if (::kill(pid, 0) != 0)
      return false;
    const std::string stat = slurp("/proc/" + std::to_string(pid) + "/stat");
    const size_t paren = stat.rfind(')');
    return paren != std::string::npos && paren + 2 < stat.size() && stat[paren + 2] != 'Z';
  }

private:
  pid_t pid_ = 0;
};

}  // namespace test
}  // namespace lm_nav

#endif  // LM_NAV_TEST_ROS_ROS_TEST_UTIL_H
