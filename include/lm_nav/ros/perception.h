// The camera path's ROS side: a sensor_msgs/Image read into lm_nav/Observation (landmarks and
// objects), and the simulator's frames written as images and camera_info. One place for both, so
// that what the simulator publishes is what the perception reads.
#ifndef LM_NAV_ROS_PERCEPTION_H
#define LM_NAV_ROS_PERCEPTION_H

#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include <string>
#include <vector>

#include "lm_nav/Observation.h"
#include "lm_nav/core/locator.h"
#include "lm_nav/vision/camera.h"

namespace lm_nav
{
/// Reads camera images into observations: checks each frame (encoding, size, layout, stamp order),
/// detects its landmarks against the palette, and reports them as the camera locator does
/// (vision::reportDetections). A frame it cannot read is refused with a MessageError naming what
/// is wrong; the next frame is read as usual.
class ImagePerception
{
public:
  ImagePerception(vision::Palette palette, const core::CameraParams& camera);
  /// The landmarks and objects of `image`, stamped as it; tick 0 (an image knows no simulator
  /// tick: a robot matches it to its observation by stamp). Encodings rgb8, bgr8, rgba8, bgra8.
  /// Throws MessageError: another encoding, a size other than the camera's, data shorter than its
  /// rows, a stamp before the last frame read (late) or equal to it (twice).
  Observation perceive(const sensor_msgs::Image& image);
  const vision::Palette& palette() const
  {
    return palette_;
  }

private:
  vision::Palette palette_;
  core::CameraParams camera_;
  vision::Detector detector_;
  std::vector<vision::Detection> detections_;
  cv::Mat rgb_;  ///< a converted frame (an encoding other than rgb8)
  ros::Time last_;
  bool any_ = false;
};

/// The frame as the simulator publishes it (rgb8), with `header`.
sensor_msgs::Image imageMsg(const cv::Mat& frame, const std_msgs::Header& header);
/// The camera's calibration as camera_info: a cylindrical projection (distortion_model
/// "cylindrical"), K's fx the columns per radian of bearing, fy the rows per unit of
/// tan(elevation), the principal point at the image's centre.
sensor_msgs::CameraInfo cameraInfoMsg(const core::CameraParams& camera, const std_msgs::Header& header);

}  // namespace lm_nav

#endif  // LM_NAV_ROS_PERCEPTION_H
