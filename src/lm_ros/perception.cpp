#include "lm_nav/ros/perception.h"

#include <sensor_msgs/image_encodings.h>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstring>

#include "lm_nav/ros/conversions.h"

namespace lm_nav
{
namespace
{
constexpr double kPi = 3.14159265358979323846;

std::string stampText(const ros::Time& t)
{
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%u.%09u", t.sec, t.nsec);
  return buf;
}
}  // namespace

ImagePerception::ImagePerception(vision::Palette palette, const core::CameraParams& camera)
  : palette_(std::move(palette)), camera_(camera), detector_(camera)
{
}

Observation ImagePerception::perceive(const sensor_msgs::Image& image)
{
  namespace enc = sensor_msgs::image_encodings;
  const std::string& e = image.encoding;
  int code = -1;  // the conversion to rgb8, -1 for none
  size_t channels = 3;
  if (e == enc::BGR8)
    code = cv::COLOR_BGR2RGB;
  else if (e == enc::RGBA8)
    code = cv::COLOR_RGBA2RGB, channels = 4;
  else if (e == enc::BGRA8)
    code = cv::COLOR_BGRA2RGB, channels = 4;
  else if (e != enc::RGB8)
    throw MessageError("encoding '" + e.substr(0, 32) + "': expected rgb8, bgr8, rgba8 or bgra8");
  if (image.width != static_cast<uint32_t>(camera_.width) || image.height != static_cast<uint32_t>(camera_.height))
    throw MessageError("size " + std::to_string(image.width) + " x " + std::to_string(image.height) +
                       ": the camera's is " + std::to_string(camera_.width) + " x " + std::to_string(camera_.height) +
                       " (~image_width, ~image_height)");
  const size_t row = static_cast<size_t>(image.width) * channels;
  if (image.step < row)
    throw MessageError("step " + std::to_string(image.step) + ": a row of " + e + " at width " +
                       std::to_string(image.width) + " takes " + std::to_string(row) + " bytes");
  const size_t need = static_cast<size_t>(image.step) * image.height;
  if (image.data.size() != need)
    throw MessageError("data has " + std::to_string(image.data.size()) + " bytes: step x height is " +
                       std::to_string(need));
  if (any_ && image.header.stamp < last_)
    throw MessageError("stamp " + stampText(image.header.stamp) + " is before the last frame's (" + stampText(last_) +
                       "): a late frame");
  if (any_ && image.header.stamp == last_)
    throw MessageError("stamp " + stampText(image.header.stamp) + " is the last frame's: a frame given twice");
  any_ = true;
  last_ = image.header.stamp;
  // A header over the message's bytes, padded rows and all (the detector reads row by row): no
  // copy for rgb8.
  const cv::Mat view(static_cast<int>(image.height), static_cast<int>(image.width), channels == 4 ? CV_8UC4 : CV_8UC3,
                     const_cast<uint8_t*>(image.data.data()), image.step);
  if (code >= 0)
    cv::cvtColor(view, rgb_, code);
  detector_.detect(code >= 0 ? rgb_ : view, palette_, detections_);
  core::Observation obs;
  vision::reportDetections(detections_, palette_, obs.landmarks, obs.objects);
  Observation msg = toMsg(obs);
  msg.header = image.header;
  msg.tick = 0;
  return msg;
}

sensor_msgs::Image imageMsg(const cv::Mat& frame, const std_msgs::Header& header)
{
  sensor_msgs::Image m;
  m.header = header;
  m.height = static_cast<uint32_t>(frame.rows);
  m.width = static_cast<uint32_t>(frame.cols);
  m.encoding = sensor_msgs::image_encodings::RGB8;
  m.is_bigendian = 0;
  m.step = static_cast<uint32_t>(frame.cols * 3);
  m.data.resize(static_cast<size_t>(m.step) * m.height);
  for (int r = 0; r < frame.rows; ++r)
    std::memcpy(m.data.data() + static_cast<size_t>(r) * m.step, frame.ptr<uint8_t>(r), m.step);
  return m;
}

sensor_msgs::CameraInfo cameraInfoMsg(const core::CameraParams& camera, const std_msgs::Header& header)
{
  sensor_msgs::CameraInfo info;
  info.header = header;
  info.width = static_cast<uint32_t>(camera.width);
  info.height = static_cast<uint32_t>(camera.height);
  info.distortion_model = "cylindrical";
  const double fx = camera.width / kPi;
  const double fy = 0.5 * camera.height / std::tan(0.5 * camera.vfov_deg * kPi / 180.0);
  const double cx = 0.5 * camera.width, cy = 0.5 * camera.height;
  info.K = {fx, 0, cx, 0, fy, cy, 0, 0, 1};
  info.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  info.P = {fx, 0, cx, 0, 0, fy, cy, 0, 0, 0, 1, 0};
  return info;
}

}  // namespace lm_nav
