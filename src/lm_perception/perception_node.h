// lm_perception: a camera's images into landmark observations. Subscribes `camera/image_raw`
// (any sensor_msgs/Image topic by remapping, through image_transport) and publishes
// `camera/landmarks` (lm_nav/Observation: the landmarks and objects it sees, stamped as the
// image). Its palette is a palette file (~palette) or a world's (~world_file: the colours the
// simulator draws that world in); its camera the trial parameters' (~image_width, ~image_height,
// ...). A frame it cannot read is refused with an error naming what is wrong, and the node reads
// the next one.
#ifndef LM_NAV_PERCEPTION_PERCEPTION_NODE_H
#define LM_NAV_PERCEPTION_PERCEPTION_NODE_H

#include <image_transport/image_transport.h>
#include <ros/ros.h>

#include <boost/make_shared.hpp>
#include <memory>
#include <stdexcept>
#include <string>

#include "lm_nav/Observation.h"
#include "lm_nav/lab/palette_io.h"
#include "lm_nav/lab/world_io.h"
#include "lm_nav/ros/conversions.h"
#include "lm_nav/ros/names.h"
#include "lm_nav/ros/params.h"
#include "lm_nav/ros/perception.h"

namespace lm_nav
{
class PerceptionNode
{
public:
  PerceptionNode(ros::NodeHandle nh, ros::NodeHandle pnh) : name_(pnh.getNamespace())
  {
    warnUnknownParams(pnh, {"palette", "world_file", "queue"});
    const core::TrialParams trial = readTrialParams(pnh);
    const int queue = readInt(pnh, "queue", names::kLockstepQueue);
    if (queue < 1)
      throw std::invalid_argument(core::paramError("~queue", queue, "must be >= 1"));
    perception_ = std::make_unique<ImagePerception>(readPalette(pnh), trial.sim.camera);
    // Latched: a robot that connects after the first frame was read still gets it (the simulator
    // waits for this node's subscription to the images, not for the robot's to this).
    pub_ = nh.advertise<Observation>(names::kCameraLandmarks, names::kLockstepQueue, true);
    image_transport::ImageTransport it(nh);
    sub_ = it.subscribe(names::kCameraImage, static_cast<uint32_t>(queue), &PerceptionNode::onImage, this);
    ROS_INFO("%s: %d colours (%d landmarks), %d x %d images on %s", name_.c_str(), perception_->palette().size(),
             perception_->palette().landmarks(), trial.sim.camera.width, trial.sim.camera.height,
             sub_.getTopic().c_str());
  }

private:
  static vision::Palette readPalette(const ros::NodeHandle& pnh)
  {
    const std::string palette = readString(pnh, "palette", "");
    const std::string world = readString(pnh, "world_file", "");
    if (palette.empty() == world.empty())
      throw std::invalid_argument(
          "set one of '~palette' (a palette file) and '~world_file' (a world, whose palette the simulator draws)");
    try
    {
      return palette.empty() ? vision::Palette::forWorld(lab::loadWorld(world)) : lab::loadPalette(palette);
    }
    catch (const std::exception& e)
    {
      throw std::invalid_argument(core::paramError(privateName(palette.empty() ? "world_file" : "palette"), e.what()));
    }
  }

  void onImage(const sensor_msgs::ImageConstPtr& image)
  {
    try
    {
      // A shared pointer: a robot in the same process (a nodelet) gets it without a copy.
      pub_.publish(boost::make_shared<Observation>(perception_->perceive(*image)));
    }
    catch (const MessageError& e)
    {
      ROS_ERROR("%s: frame %u on %s refused: %s", name_.c_str(), image->header.seq, sub_.getTopic().c_str(), e.what());
    }
  }

  std::string name_;
  std::unique_ptr<ImagePerception> perception_;
  ros::Publisher pub_;
  image_transport::Subscriber sub_;
};

}  // namespace lm_nav

#endif  // LM_NAV_PERCEPTION_PERCEPTION_NODE_H
