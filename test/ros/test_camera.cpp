// Runs inside camera.test: whole launches as a user starts them, against the test's master.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <signal.h>
#include <sys/stat.h>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "lm_nav/Command.h"
#include "lm_nav/Observation.h"
#include "ros_test_util.h"

namespace
{
using lm_nav::test::Background;
using lm_nav::test::run;
using lm_nav::test::slurp;
using lm_nav::test::waitFor;

const std::string kBin = LM_NAV_BIN_DIR;
const std::string kWorld = std::string(LM_NAV_CONFIG_DIR) + "/worlds/default.yaml";
// A replay loses nothing on a busy machine: the player starts once every topic has its subscriber
// connected (a fixed delay after advertising is not always enough), its outgoing queue holds the
// whole run (the default 100 messages drop frames when a reader falls behind), and it stays up
// until the test has heard the end (a player that exits at once can drop its last messages).
const std::string kPlay = "rosbag play -q --wait-for-subscribers --queue=100000 --keep-alive ";

std::string tempDir(const std::string& name)
{
  const std::string dir = ::testing::TempDir() + "lm_nav_" + name + "_" + std::to_string(getpid());
  run("rm -rf '" + dir + "'");
  mkdir(dir.c_str(), 0755);
  return dir;
}

/// The messages of `topic` in a bag, in order.
template <typename M>
std::vector<typename M::ConstPtr> read(const std::string& bag_file, const std::string& topic)
{
  rosbag::Bag bag(bag_file, rosbag::bagmode::Read);
  std::vector<typename M::ConstPtr> out;
  for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery(topic)))
  {
    if (const auto msg = m.instantiate<M>())
      out.push_back(msg);
  }
  return out;
}

/// The bytes of an observation as it goes on the wire, its header's sequence number aside.
std::vector<uint8_t> wire(lm_nav::Observation m)
{
  m.header.seq = 0;
  std::vector<uint8_t> bytes(ros::serialization::serializationLength(m));
  ros::serialization::OStream out(bytes.data(), static_cast<uint32_t>(bytes.size()));
  ros::serialization::serialize(out, m);
  return bytes;
}

class Camera : public ::testing::Test
{
protected:
  static void SetUpTestSuite()
  {
    dir_ = tempDir("camera");
    // The recorder names its topics, so it subscribes before the first tick (the simulator waits
    // for it on /clock): every frame of the run is in the bag.
    const std::string topics =
        "/clock /scout/camera/image_raw /scout/camera/camera_info /scout/camera/landmarks "
        "/scout/observation /follower/camera/image_raw /follower/camera/landmarks "
        "/follower/observation /follower/command /scout/route";
    Background recorder("rosbag record -O " + dir_ + "/camera.bag " + topics + " __name:=camera_record",
                        dir_ + "/record.log");
    // Paced (step_delay): a recorder's subscriber queue (100 messages) overflows at full speed.
    rc_ =
        run("timeout 150 roslaunch lm_nav experiment.launch camera:=true seed:=2 'wait_for:=[camera_record]' "
            "step_delay:=0.01 out:=" +
            dir_ + "/ros.csv store_directory:=" + dir_ + "/routes > " + dir_ + "/launch.log 2>&1");
    recorder.stop();
  }

  static std::string dir_;
  static int rc_;
};
std::string Camera::dir_;
int Camera::rc_ = -1;

TEST_F(Camera, AnExperimentThroughTheCameraWritesTheHeadlessCameraTrial)
{
  ASSERT_EQ(rc_, 0) << "124 is the timeout\n" << slurp(dir_ + "/launch.log");
  ASSERT_LE(run("'" + kBin + "/lm_trial' --world '" + kWorld + "' --seed 2 --params sensing=camera --csv " + dir_ +
                "/headless.csv > /dev/null"),
            1);
  ASSERT_LE(run("'" + kBin + "/lm_trial' --world '" + kWorld + "' --seed 2 --csv " + dir_ + "/truth.csv > /dev/null"),
            1);
  const std::string ros_csv = slurp(dir_ + "/ros.csv");
  EXPECT_NE(ros_csv.find("\ntrial,2,route,"), std::string::npos) << ros_csv;
  EXPECT_EQ(ros_csv, slurp(dir_ + "/headless.csv"));
  EXPECT_NE(ros_csv, slurp(dir_ + "/truth.csv")) << "the camera's run is not the truth's";
}

TEST_F(Camera, EveryObservationHasItsFrameAndItsLandmarks)
{
  ASSERT_EQ(rc_, 0);
  const std::string bag = dir_ + "/camera.bag";
  for (const std::string robot : {"/scout", "/follower"})
  {
    const auto observations = read<lm_nav::Observation>(bag, robot + "/observation");
    const auto images = read<sensor_msgs::Image>(bag, robot + "/camera/image_raw");
    const auto landmarks = read<lm_nav::Observation>(bag, robot + "/camera/landmarks");
    ASSERT_GT(observations.size(), 50u) << robot;
    ASSERT_EQ(images.size(), observations.size()) << robot << ": a frame per observation, none dropped";
    ASSERT_EQ(landmarks.size(), images.size()) << robot << ": every frame read";
    size_t seen = 0;
    for (size_t k = 0; k < images.size(); ++k)
    {
      EXPECT_EQ(images[k]->header.stamp, observations[k]->header.stamp) << robot << " " << k;
      EXPECT_EQ(landmarks[k]->header.stamp, images[k]->header.stamp) << robot << " " << k;
      EXPECT_TRUE(observations[k]->landmarks.empty()) << "the robots' landmarks come from the camera only";
      seen += landmarks[k]->landmarks.size();
    }
    EXPECT_GT(seen, observations.size() / 2) << robot << ": the camera sees landmarks";
  }
  EXPECT_EQ(read<sensor_msgs::CameraInfo>(bag, "/scout/camera/camera_info").size(),
            read<sensor_msgs::Image>(bag, "/scout/camera/image_raw").size());
}

TEST_F(Camera, ABagOfImagesReplaysThroughCameraLaunchIntoTheSameObservations)
{
  ASSERT_EQ(rc_, 0);
  const std::string bag = dir_ + "/camera.bag";
  std::map<ros::Time, lm_nav::Observation::ConstPtr> recorded;
  for (const auto& m : read<lm_nav::Observation>(bag, "/scout/camera/landmarks"))
    recorded[m->header.stamp] = m;
  const size_t images = read<sensor_msgs::Image>(bag, "/scout/camera/image_raw").size();
  ASSERT_GT(images, 50u);
  // The palette as a file, as a real camera's would be given.
  ASSERT_EQ(run("'" + kBin + "/lm_world' show '" + kWorld + "' --palette " + dir_ + "/palette.yaml > /dev/null"), 0);
  ros::NodeHandle nh;
  std::vector<lm_nav::Observation::ConstPtr> replayed;
  ros::Subscriber sub = nh.subscribe<lm_nav::Observation>(
      "/replay/landmarks", 10000, [&](const lm_nav::Observation::ConstPtr& m) { replayed.push_back(m); });
  Background perception("roslaunch lm_nav camera.launch image:=/replay/image_raw palette:=" + dir_ +
                            "/palette.yaml landmarks:=/replay/landmarks name:=replay_perception",
                        dir_ + "/replay.log");
  ASSERT_TRUE(waitFor([&] { return sub.getNumPublishers() > 0; }, 60)) << slurp(dir_ + "/replay.log");
  Background player(kPlay + bag + " --topics /scout/camera/image_raw /scout/camera/image_raw:=/replay/image_raw",
                    dir_ + "/play.log");
  waitFor([&] { return replayed.size() >= images; }, 60);
  player.stop();
  perception.stop();
  ASSERT_EQ(replayed.size(), images) << "every image read\n" << slurp(dir_ + "/replay.log");
  for (size_t k = 0; k < replayed.size(); ++k)
  {
    const auto live = recorded.find(replayed[k]->header.stamp);
    ASSERT_NE(live, recorded.end()) << "replayed observation " << k << " has a stamp the run never had";
    ASSERT_EQ(wire(*replayed[k]), wire(*live->second)) << "observation " << k << " differs";
  }
}

/// A command's decision: what the simulator acts on.
std::string decision(const lm_nav::Command& c)
{
  return std::to_string(c.tick) + ":" + std::to_string(c.action) + ":" + std::to_string(c.event) + ":" +
         std::to_string(c.over);
}

TEST_F(Camera, TheFollowerRunsFromTheBagAsItRanLive)
{
  ASSERT_EQ(rc_, 0);
  const std::string bag = dir_ + "/camera.bag";
  std::vector<std::string> live;
  for (const auto& c : read<lm_nav::Command>(bag, "/follower/command"))
  {
    if (c->tick > 0)
      live.push_back(decision(*c));
  }
  ASSERT_GT(live.size(), 20u);
  ros::NodeHandle nh;
  std::vector<std::string> replayed;
  bool hello = false;
  ros::Subscriber sub = nh.subscribe<lm_nav::Command>("/follower/command", 10000,
                                                      [&](const lm_nav::Command::ConstPtr& c)
                                                      {
                                                        if (c->tick == 0)
                                                          hello = true;
                                                        else
                                                          replayed.push_back(decision(*c));
                                                      });
  Background nodes("roslaunch '" + std::string(LM_NAV_TEST_DIR) + "/config/follower_from_bag.launch' seed:=2",
                   dir_ + "/follower_replay.log");
  // The route first: the follower says hello once it has one, and then takes observations.
  ASSERT_TRUE(waitFor([&] { return sub.getNumPublishers() > 0; }, 60)) << slurp(dir_ + "/follower_replay.log");
  Background route(kPlay + bag + " --topics /scout/route", dir_ + "/play_route.log");
  ASSERT_TRUE(waitFor([&] { return hello; }, 60)) << slurp(dir_ + "/follower_replay.log");
  Background player(kPlay + bag + " --topics /follower/observation /follower/camera/image_raw", dir_ + "/play.log");
  waitFor([&] { return replayed.size() >= live.size(); }, 60);
  player.stop();
  route.stop();
  nodes.stop();
  for (size_t k = 0; k < std::min(live.size(), replayed.size()); ++k)
    ASSERT_EQ(replayed[k], live[k]) << "command " << k;
  ASSERT_EQ(replayed.size(), live.size()) << slurp(dir_ + "/follower_replay.log");
}

TEST_F(Camera, FramesItCannotReadAreRefusedAndTheNextIsRead)
{
  ros::NodeHandle nh;
  std::vector<lm_nav::Observation::ConstPtr> out;
  ros::Subscriber sub = nh.subscribe<lm_nav::Observation>(
      "/bad/landmarks", 100, [&](const lm_nav::Observation::ConstPtr& m) { out.push_back(m); });
  ros::Publisher pub = nh.advertise<sensor_msgs::Image>("/bad/image_raw", 100);
  const std::string log = dir_ + "/bad.log";
  Background perception(
      "roslaunch lm_nav camera.launch image:=/bad/image_raw landmarks:=/bad/landmarks "
      "name:=bad_perception",
      log);
  ASSERT_TRUE(waitFor([&] { return sub.getNumPublishers() > 0 && pub.getNumSubscribers() > 0; }, 60)) << slurp(log);
  sensor_msgs::Image good;
  good.encoding = "rgb8";
  good.width = 360, good.height = 64, good.step = 1080;
  good.data.assign(1080 * 64, 96);
  auto frame = [&](double t, const std::string& encoding, uint32_t width)
  {
    sensor_msgs::Image m = good;
    m.header.stamp = ros::Time(t);
    m.encoding = encoding;
    m.width = width;
    pub.publish(m);
    ros::WallDuration(0.05).sleep();
  };
  frame(1.0, "mono8", 360);  // refused: encoding
  frame(2.0, "rgb8", 361);   // refused: size
  frame(3.0, "rgb8", 360);   // read
  frame(3.0, "rgb8", 360);   // refused: twice
  frame(2.5, "rgb8", 360);   // refused: late
  frame(4.0, "rgb8", 360);   // read
  waitFor([&] { return out.size() >= 2 && slurp(log).find("a late frame") != std::string::npos; }, 20);
  perception.stop();
  ASSERT_EQ(out.size(), 2u) << slurp(log);
  EXPECT_EQ(out[0]->header.stamp, ros::Time(3.0));
  EXPECT_EQ(out[1]->header.stamp, ros::Time(4.0));
  const std::string text = slurp(log);
  for (const char* why : {"encoding 'mono8': expected rgb8, bgr8, rgba8 or bgra8",
                          "size 361 x 64: the camera's is 360 x 64", "a frame given twice", "a late frame"})
    EXPECT_NE(text.find(why), std::string::npos) << why << "\n" << text;
}

}  // namespace

int main(int argc, char** argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "lm_nav_camera_test");
  ros::NodeHandle nh;  // the node lives while the tests run; waitFor spins its queue
  return RUN_ALL_TESTS();
}
