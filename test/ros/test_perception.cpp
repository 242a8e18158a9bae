// lm_perception's reading of an image message, without a master: the frames the simulator
// publishes read back into the camera locator's own observations, in every accepted encoding and
// row layout, and each frame it cannot read refused with its exact message.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <string>
#include <vector>

#include "lm_nav/core/simulator.h"
#include "lm_nav/lab/trial.h"
#include "lm_nav/lab/world_io.h"
#include "lm_nav/ros/conversions.h"
#include "lm_nav/ros/perception.h"
#include "lm_nav_test/error_of.h"

namespace
{
using lm_nav::ImagePerception;
using lm_nav::MessageError;

const std::string kWorld = std::string(LM_NAV_CONFIG_DIR) + "/worlds/default.yaml";

/// The frames a camera simulator renders along a short walk, with the observations it reads in them.
struct Walk
{
  std::vector<cv::Mat> frames;
  std::vector<lm_nav::core::Observation> seen;
};

Walk walk(const lm_nav::core::World& world, int ticks)
{
  lm_nav::core::TrialParams p;
  p.sim.sensing = lm_nav::core::Sensing::Camera;
  p.sim.camera.pixel_noise = 6.0;  // noise too: the image carries it
  Walk w;
  p.sim.locator = lm_nav::vision::cameraLocator(p.sim.camera, p.sim.sensors, nullptr, nullptr,
                                                [&w](const cv::Mat& f) { w.frames.push_back(f.clone()); });
  lm_nav::core::Simulator sim(world, p.sim, lm_nav::core::Rng(7));
  const int id = sim.addRobot(lm_nav::core::poseAt(world.home().cell, world.home().heading_deg));
  const lm_nav::core::Action actions[] = {lm_nav::core::Action::GoFwd, lm_nav::core::Action::GoLeft,
                                          lm_nav::core::Action::GoFwd, lm_nav::core::Action::GoRight};
  for (int t = 0; t < ticks; ++t)
  {
    w.seen.push_back(sim.observe(id));
    sim.apply(id, actions[t % 4]);
    sim.advance();
  }
  return w;
}

std_msgs::Header stamped(int k)
{
  std_msgs::Header h;
  h.stamp = ros::Time(100 + k, 0);
  h.frame_id = "scout/base_link";
  return h;
}

void expectSame(const lm_nav::Observation& got, const lm_nav::core::Observation& want, int k)
{
  const lm_nav::Observation expected = lm_nav::toMsg(want);
  ASSERT_EQ(got.landmarks.size(), expected.landmarks.size()) << "frame " << k;
  for (size_t i = 0; i < expected.landmarks.size(); ++i)
  {
    EXPECT_EQ(got.landmarks[i].colour, expected.landmarks[i].colour) << k;
    EXPECT_EQ(got.landmarks[i].bearing, expected.landmarks[i].bearing) << k;  // bit for bit
    EXPECT_EQ(got.landmarks[i].distance, expected.landmarks[i].distance) << k;
    EXPECT_EQ(got.landmarks[i].direction, expected.landmarks[i].direction) << k;
  }
  ASSERT_EQ(got.objects.size(), expected.objects.size()) << k;
  for (size_t i = 0; i < expected.objects.size(); ++i)
    EXPECT_EQ(got.objects[i].colour, expected.objects[i].colour) << k;
}

TEST(ImagePerception, TheSimulatorsFramesReadBackIntoTheCameraLocatorsObservations)
{
  const lm_nav::core::World world = lm_nav::lab::loadWorld(kWorld);
  const Walk w = walk(world, 40);
  ImagePerception perception(lm_nav::vision::Palette::forWorld(world), lm_nav::core::CameraParams());
  size_t landmarks = 0;
  for (size_t k = 0; k < w.frames.size(); ++k)
  {
    const lm_nav::Observation got = perception.perceive(lm_nav::imageMsg(w.frames[k], stamped(static_cast<int>(k))));
    EXPECT_EQ(got.header.stamp, stamped(static_cast<int>(k)).stamp) << "stamped as its image";
    EXPECT_EQ(got.tick, 0u);
    expectSame(got, w.seen[k], static_cast<int>(k));
    landmarks += got.landmarks.size();
  }
  EXPECT_GE(landmarks, 10u) << "the walk sees landmarks";
}

TEST(ImagePerception, BgrRgbaAndPaddedRowsReadAsRgb)
{
  const lm_nav::core::World world = lm_nav::lab::loadWorld(kWorld);
  const Walk w = walk(world, 4);
  int k = 0;
  // rgb8 with padded rows too: it is read in place, row by row (-1: no conversion).
  for (const auto& [encoding, code, channels] : {std::tuple<std::string, int, int>{"rgb8", -1, 3},
                                                 {"bgr8", cv::COLOR_RGB2BGR, 3},
                                                 {"rgba8", cv::COLOR_RGB2RGBA, 4},
                                                 {"bgra8", cv::COLOR_RGB2BGRA, 4}})
  {
    ImagePerception perception(lm_nav::vision::Palette::forWorld(world), lm_nav::core::CameraParams());
    for (size_t f = 0; f < w.frames.size(); ++f, ++k)
    {
      cv::Mat converted = w.frames[f];
      if (code >= 0)
        cv::cvtColor(w.frames[f], converted, code);
      sensor_msgs::Image m;
      m.header = stamped(k);
      m.encoding = encoding;
      m.width = static_cast<uint32_t>(converted.cols);
      m.height = static_cast<uint32_t>(converted.rows);
      m.step = static_cast<uint32_t>(converted.cols * channels + 8);  // padded rows
      m.data.assign(static_cast<size_t>(m.step) * m.height, 0);
      for (int r = 0; r < converted.rows; ++r)
        std::memcpy(m.data.data() + static_cast<size_t>(r) * m.step, converted.ptr(r),
                    static_cast<size_t>(converted.cols * channels));
      expectSame(perception.perceive(m), w.seen[f], k);
    }
  }
}

TEST(ImagePerception, EachFrameItCannotReadIsRefusedByNameAndTheNextIsRead)
{
  const lm_nav::core::World world = lm_nav::lab::loadWorld(kWorld);
  const Walk w = walk(world, 1);
  ImagePerception perception(lm_nav::vision::Palette::forWorld(world), lm_nav::core::CameraParams());
  const sensor_msgs::Image good = lm_nav::imageMsg(w.frames[0], stamped(5));
  auto refused = [&](sensor_msgs::Image m)
  { return lm_nav::test::errorOf<MessageError>([&] { perception.perceive(m); }); };
  sensor_msgs::Image m = good;
  m.encoding = "mono8";
  EXPECT_EQ(refused(m), "encoding 'mono8': expected rgb8, bgr8, rgba8 or bgra8");
  m = good;
  m.width = 0, m.height = 0, m.step = 0, m.data.clear();
  EXPECT_EQ(refused(m), "size 0 x 0: the camera's is 360 x 64 (~image_width, ~image_height)");
  m = good;
  m.width = 361;
  EXPECT_EQ(refused(m), "size 361 x 64: the camera's is 360 x 64 (~image_width, ~image_height)");
  m = good;
  m.step = 1079;
  EXPECT_EQ(refused(m), "step 1079: a row of rgb8 at width 360 takes 1080 bytes");
  m = good;
  m.data.pop_back();
  EXPECT_EQ(refused(m), "data has 69119 bytes: step x height is 69120");
  // The first good frame, then the same stamp again, then an earlier one.
  expectSame(perception.perceive(good), w.seen[0], 0);
  EXPECT_EQ(refused(good), "stamp 105.000000000 is the last frame's: a frame given twice");
  m = good;
  m.header.stamp = ros::Time(104, 500000000);
  EXPECT_EQ(refused(m), "stamp 104.500000000 is before the last frame's (105.000000000): a late frame");
  m.header.stamp = ros::Time(106, 0);
  expectSame(perception.perceive(m), w.seen[0], 1);
}

TEST(ImagePerception, CameraInfoDescribesTheCylindricalProjection)
{
  lm_nav::core::CameraParams camera;
  const sensor_msgs::CameraInfo info = lm_nav::cameraInfoMsg(camera, stamped(0));
  EXPECT_EQ(info.width, 360u);
  EXPECT_EQ(info.height, 64u);
  EXPECT_EQ(info.distortion_model, "cylindrical");
  EXPECT_NEAR(info.K[0] * M_PI, 360.0, 1e-9) << "columns per radian of bearing";
  EXPECT_NEAR(info.K[4], 32.0 / std::tan(15.0 * M_PI / 180.0), 1e-9);
  EXPECT_EQ(info.K[2], 180.0);
  EXPECT_EQ(info.K[5], 32.0);
}

}  // namespace
