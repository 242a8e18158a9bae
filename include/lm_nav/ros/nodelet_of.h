// Any lm_nav node as a nodelet: the same class, so a manager can hold the simulator and the robots
// in one process and pass their messages as pointers, without copies or sockets.
#ifndef LM_NAV_ROS_NODELET_OF_H
#define LM_NAV_ROS_NODELET_OF_H

#include <nodelet/nodelet.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <exception>
#include <memory>

namespace lm_nav
{
/// The node's callbacks go to a queue of its own, spun by one thread of its own once the node is
/// built: as under ros::spin(), they run one at a time and never during the constructor (a manager's
/// queues would call a latched message's callback while the node is still being built).
template <typename Node>
class NodeletOf : public nodelet::Nodelet
{
public:
  ~NodeletOf() override
  {
    if (spinner_)
      spinner_->stop();
    node_.reset();
  }

private:
  void onInit() override
  {
    ros::NodeHandle nh = getNodeHandle();
    ros::NodeHandle pnh = getPrivateNodeHandle();
    nh.setCallbackQueue(&queue_);
    pnh.setCallbackQueue(&queue_);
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
    spinner_ = std::make_unique<ros::AsyncSpinner>(1, &queue_);
    spinner_->start();
  }

  ros::CallbackQueue queue_;
  std::unique_ptr<Node> node_;
  std::unique_ptr<ros::AsyncSpinner> spinner_;
};

}  // namespace lm_nav

#endif  // LM_NAV_ROS_NODELET_OF_H
