// Any lm_nav node as a nodelet: the same class, so a manager can hold the simulator and the robots
// in one process and pass their messages as pointers, without copies or sockets.
#ifndef LM_NAV_ROS_NODELET_OF_H
#define LM_NAV_ROS_NODELET_OF_H

#include <nodelet/nodelet.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <atomic>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>

namespace lm_nav
{
/// Where a nodelet's callbacks run.
enum class Thread
{
  /// A thread of its own: for a node that serves calls the others make from their callbacks (the
  /// route store), which one shared thread would deadlock.
  Own,
  /// The one thread every such nodelet of the process shares: the lockstep's messages (an
  /// observation, then its command) go from one node's callback to the next on the same thread,
  /// with no hand-off between threads, which is most of a tick's cost when each node has its own.
  Lockstep,
};

/// One callback queue and the thread that spins it, shared by the nodelets that hold it; the last
/// one to let go stops the thread.
class CallbackThread
{
public:
  CallbackThread() : thread_([this] { spin(); })
  {
  }
  ~CallbackThread()
  {
    stop_ = true;
    thread_.join();
  }
  CallbackThread(const CallbackThread&) = delete;
  CallbackThread& operator=(const CallbackThread&) = delete;

  /// The process's lockstep thread, made when the first nodelet asks for it.
  static std::shared_ptr<CallbackThread> lockstep()
  {
    static std::mutex mutex;
    static std::weak_ptr<CallbackThread> shared;
    std::lock_guard<std::mutex> lock(mutex);
    std::shared_ptr<CallbackThread> t = shared.lock();
    if (!t)
      shared = t = std::make_shared<CallbackThread>();
    return t;
  }
  ros::CallbackQueue* queue()
  {
    return &queue_;
  }
  /// While held, none of the queue's callbacks runs: a node being built gets none (a latched
  /// message's callback would otherwise run during its constructor).
  std::unique_lock<std::mutex> hold()
  {
    return std::unique_lock<std::mutex>(running_);
  }

private:
  void spin()
  {
    while (!stop_ && ros::ok())
    {
      std::lock_guard<std::mutex> lock(running_);
      queue_.callAvailable(ros::WallDuration(0.01));
    }
  }

  ros::CallbackQueue queue_;
  std::mutex running_;
  std::atomic<bool> stop_{false};
  std::thread thread_;  ///< last: it starts once the rest is built
};

/// The node's callbacks go to a queue spun by one thread, its own or the lockstep's, once the node
/// is built: as under ros::spin(), a node's callbacks run one at a time and never during its
/// constructor (a manager's queues would call a latched message's callback while the node is still
/// being built).
template <typename Node, Thread kThread = Thread::Own>
class NodeletOf : public nodelet::Nodelet
{
public:
  ~NodeletOf() override
  {
    if (thread_)
    {
      // The node goes while its thread is held: none of its callbacks is running or will run.
      std::unique_lock<std::mutex> held = thread_->hold();
      node_.reset();
    }
    thread_.reset();
  }

private:
  void onInit() override
  {
    thread_ = kThread == Thread::Lockstep ? CallbackThread::lockstep() : std::make_shared<CallbackThread>();
    ros::NodeHandle nh = getNodeHandle();
    ros::NodeHandle pnh = getPrivateNodeHandle();
    nh.setCallbackQueue(thread_->queue());
    pnh.setCallbackQueue(thread_->queue());
    std::unique_lock<std::mutex> held = thread_->hold();
    try
    {
      node_ = std::make_unique<Node>(nh, pnh);
    }
    catch (const std::exception& e)
    {
      // A bad parameter: the manager refuses the load, so a required loader ends the launch.
      NODELET_FATAL("%s: %s", getName().c_str(), e.what());
      throw;
    }
  }

  std::shared_ptr<CallbackThread> thread_;
  std::unique_ptr<Node> node_;
};

}  // namespace lm_nav

#endif  // LM_NAV_ROS_NODELET_OF_H
