// lm_batch: the paper's experiment (lm_experiment's trials) run through the ROS nodes. For each
// trial it loads the trial's world into the simulator (~load_world), starts it with the trial's seed
// (~reset), waits for the figures on /result, and at the end writes trials.csv and table3.csv
// exactly as lm_experiment writes them, then the same trials headless for comparison, with trials/s
// and world ticks/s of both.
#include <ros/ros.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <string>

#include "lm_nav/LoadWorld.h"
#include "lm_nav/Reset.h"
#include "lm_nav/TrialResult.h"
#include "lm_nav/lab/experiment.h"
#include "lm_nav/lab/limits.h"
#include "lm_nav/lab/output_files.h"
#include "lm_nav/lab/world_io.h"
#include "lm_nav/ros/conversions.h"
#include "lm_nav/ros/node_main.h"
#include "lm_nav/ros/trial_result.h"

namespace lm_nav
{
namespace
{
/// Robot ticks: every step each robot took, outbound and home (the lockstep's work per robot).
double robotTicks(const std::vector<lab::TrialRow>& rows)
{
  double n = 0;
  for (const lab::TrialRow& r : rows)
  {
    n += r.result.scout_steps + r.result.scout_home_steps;
    for (const lab::FollowerOutcome& f : r.result.followers)
      n += f.steps + f.home_steps;
  }
  return n;
}

int positiveInt(const ros::NodeHandle& pnh, const std::string& key, int fallback)
{
  const int n = readInt(pnh, key, fallback);
  if (n < 1 || n > lab::kMaxTrials)
    throw std::invalid_argument(
        core::paramError(privateName(key), n, "must be in 1.." + std::to_string(lab::kMaxTrials)));
  return n;
}

/// Calls the service until the simulator takes the request (it refuses while a trial runs or the
/// robots are not connected yet); throws after `seconds` naming the last reason. The client is
/// persistent, one connection for the whole batch (a plain call looks the service up and connects
/// each time, a few milliseconds a trial), and made again when its connection is lost.
template <typename Srv>
void callUntilTaken(ros::ServiceClient& client, Srv& srv, double seconds)
{
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
  std::string why = "the service is not there";
  while (ros::ok() && ros::WallTime::now() < end)
  {
    if (!client.isValid())
      client = ros::NodeHandle().serviceClient<Srv>(client.getService(), true);
    if (client.call(srv))
    {
      if (srv.response.success)
        return;
      why = srv.response.message;
    }
    ros::WallDuration(0.001).sleep();
    ros::spinOnce();
  }
  throw std::runtime_error(client.getService() + ": " + why);
}

class BatchNode
{
public:
  BatchNode(ros::NodeHandle nh, ros::NodeHandle pnh)
  {
    warnUnknownParams(pnh, {"trials", "seed", "out", "paper", "trial_timeout", "headless"});
    params_.trial = readTrialParams(pnh);
    params_.trials_per_kind = positiveInt(pnh, "trials", 10);
    params_.first_seed = readSeed(pnh);
    params_.jobs = 1;
    params_.validate();
    out_ = readString(pnh, "out", "");
    paper_ = readString(pnh, "paper", "");
    trial_timeout_ = readNumber(pnh, "trial_timeout", 120.0);
    headless_ = readBool(pnh, "headless", true);
    if (out_.empty() || paper_.empty())
      throw std::invalid_argument("parameters '~out' and '~paper' must be set");
    checkOutputPath("out", out_, true);
    paper_rows_ = lab::loadPaperTable(paper_);
    result_sub_ =
        nh.subscribe<TrialResult>("result", 10, [this](const TrialResult::ConstPtr& m) { results_[m->trial] = m; });
  }

  /// Every trial through ROS, then the CSVs and the figures; throws naming what failed.
  void run()
  {
    char tmpl[] = "/tmp/lm_batch_XXXXXX";
    if (!mkdtemp(tmpl))
      throw std::runtime_error("cannot make a temporary folder for the worlds");
    const std::string world_file = std::string(tmpl) + "/world.yaml";
    const size_t total = params_.kinds.size() * static_cast<size_t>(params_.trials_per_kind);
    std::vector<lab::TrialRow> rows;
    uint64_t ticks = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (size_t i = 0; i < total && ros::ok(); ++i)
    {
      const RosTrial t = rosTrial(i, world_file);
      rows.push_back(t.row);
      ticks += t.world_ticks;
    }
    std::remove(world_file.c_str());
    rmdir(tmpl);
    if (!ros::ok())
      throw std::runtime_error("interrupted");
    const double ros_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    lab::OutputFiles files;
    files.makeFolder(out_);
    files.add(out_ + "/trials.csv", lab::trialsCsv(rows));
    files.add(out_ + "/table3.csv", lab::table3Csv(rows, paper_rows_, params_.followers));
    files.commit();
    const double robot_ticks = robotTicks(rows);
    ROS_INFO(
        "lm_batch: %zu trials through ROS in %.2f s: %.2f trials/s, %.0f world ticks/s, %.0f robot ticks/s; "
        "written: %s/{trials,table3}.csv",
        rows.size(), ros_s, rows.size() / ros_s, ticks / ros_s, robot_ticks / ros_s, out_.c_str());
    if (headless_)
      compareHeadless(rows, ros_s, ticks);
  }

private:
  /// Trial i of the batch through the graph: its world loaded into lm_sim, a reset with its seed,
  /// and the result that trial's number brings.
  struct RosTrial
  {
    lab::TrialRow row;
    uint64_t world_ticks;
  };

  RosTrial rosTrial(size_t i, const std::string& world_file)
  {
    const lab::ExperimentTrial t = lab::experimentTrial(params_, i);
    lab::saveWorld(*t.world, world_file);
    LoadWorld load;
    load.request.world_file = world_file;
    callUntilTaken(load_world_, load, trial_timeout_);
    Reset reset;
    reset.request.seed = t.seed;
    callUntilTaken(reset_, reset, trial_timeout_);
    const TrialResult::ConstPtr result = waitForResult(reset.response.number);
    lab::TrialRow row;
    row.kind = t.kind;
    row.topology = t.topology;
    row.result = fromMsg(*result);
    return RosTrial{row, result->ticks};
  }

  /// The same trials headless on one thread: its speed beside the graph's, and whether they agree.
  void compareHeadless(const std::vector<lab::TrialRow>& rows, double ros_s, uint64_t ticks) const
  {
    const double robot_ticks = robotTicks(rows);
    const auto h0 = std::chrono::steady_clock::now();
    const std::vector<lab::TrialRow> headless = lab::runExperiment(params_);
    const double h_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - h0).count();
    ROS_INFO(
        "lm_batch: the same %zu trials headless (1 thread) in %.3f s: %.1f trials/s, %.0f world ticks/s, %.0f "
        "robot ticks/s; ROS is %.0f x slower; CSVs %s",
        headless.size(), h_s, headless.size() / h_s, ticks / h_s, robot_ticks / h_s, ros_s / h_s,
        lab::trialsCsv(headless) == lab::trialsCsv(rows) ? "identical" : "DIFFERENT");
  }

  TrialResult::ConstPtr waitForResult(uint32_t trial)
  {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(trial_timeout_);
    while (ros::ok() && ros::WallTime::now() < end)
    {
      ros::spinOnce();
      const auto it = results_.find(trial);
      if (it != results_.end())
      {
        TrialResult::ConstPtr r = it->second;
        results_.erase(it);
        return r;
      }
      ros::WallDuration(0.0005).sleep();
    }
    throw std::runtime_error("no result for trial " + std::to_string(trial) + " within " +
                             std::to_string(trial_timeout_) + " s");
  }

  lab::ExperimentParams params_;
  std::string out_;
  std::string paper_;
  double trial_timeout_ = 120.0;
  bool headless_ = true;
  std::vector<lab::PaperRow> paper_rows_;
  ros::Subscriber result_sub_;
  ros::ServiceClient load_world_ = ros::NodeHandle().serviceClient<LoadWorld>("/lm_sim/load_world", true);
  ros::ServiceClient reset_ = ros::NodeHandle().serviceClient<Reset>("/lm_sim/reset", true);
  std::map<uint32_t, TrialResult::ConstPtr> results_;
};
}  // namespace
}  // namespace lm_nav

int main(int argc, char** argv)
{
  ros::init(argc, argv, "lm_batch");
  ros::NodeHandle nh, pnh("~");
  try
  {
    lm_nav::BatchNode node(nh, pnh);
    node.run();
  }
  catch (const std::exception& e)
  {
    ROS_FATAL("lm_batch: %s", e.what());
    return 1;
  }
  return 0;
}
