// The simulated camera and the landmark detector: the palette's colours, the image's geometry,
// each awkward case of detection (a landmark straight ahead, at a band edge, cut by the image's
// side, partly hidden, two blobs of one colour side by side, seen through a wall without
// occlusion), and the camera in a simulator against the truth it replaces.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "lm_nav/core/mission_run.h"
#include "lm_nav/core/simulator.h"
#include "lm_nav/lab/generator.h"
#include "lm_nav/lab/palette_io.h"
#include "lm_nav/lab/trial.h"
#include "lm_nav/vision/camera.h"
#include "lm_nav_test/error_of.h"
#include "lm_nav_test/fixture_files.h"

namespace
{
using lm_nav::core::CameraParams;
using lm_nav::core::Cell;
using lm_nav::core::Pose;
using lm_nav::core::SensorParams;
using lm_nav::core::World;
using lm_nav::vision::Detection;
using lm_nav::vision::Palette;

constexpr double kPi = 3.14159265358979323846;

/// An empty bounded world with a home and a target far out of the way.
World emptyWorld()
{
  World w(60, 60, lm_nav::core::Topology::Bounded);
  w.setHome(lm_nav::core::Home{{2, 2}, 90.0, "nest"});
  w.setTarget({"food", {58, 58}});
  return w;
}

/// Renders `w` from `pose` and returns the detections.
std::vector<Detection> look(const World& w, const Pose& pose, const CameraParams& camera = CameraParams(),
                            const SensorParams& sensors = SensorParams(), cv::Mat* frame = nullptr)
{
  const Palette palette = Palette::forWorld(w);
  lm_nav::vision::Renderer renderer(camera, sensors);
  lm_nav::vision::Detector detector(camera);
  cv::Mat image;
  lm_nav::core::Rng rng(1);
  renderer.render(w, palette, pose, image, rng);
  std::vector<Detection> found;
  detector.detect(image, palette, found);
  if (frame)
    *frame = image;
  return found;
}

/// The detections of colour `name`.
std::vector<Detection> ofColour(const World& w, const std::vector<Detection>& found, const std::string& name)
{
  const Palette palette = Palette::forWorld(w);
  std::vector<Detection> out;
  for (const Detection& d : found)
  {
    if (palette.name(d.entry) == name)
      out.push_back(d);
  }
  return out;
}

TEST(Palette, ColoursAreFarApartAndEachClassifiesAsItself)
{
  ASSERT_GE(Palette::capacity(), 150);
  // A world's palette classifies through the whole table: every table colour is itself.
  const Palette palette_table = Palette::forWorld(emptyWorld());
  for (int a = 1; a <= Palette::capacity(); ++a)
  {
    const lm_nav::core::Rgb ca = Palette::tableColour(a);
    EXPECT_EQ(palette_table.classify(ca.r, ca.g, ca.b), a) << a;
    for (int b = a + 1; b <= Palette::capacity(); ++b)
    {
      const lm_nav::core::Rgb cb = Palette::tableColour(b);
      const int d2 = (ca.r - cb.r) * (ca.r - cb.r) + (ca.g - cb.g) * (ca.g - cb.g) + (ca.b - cb.b) * (ca.b - cb.b);
      EXPECT_GE(d2, 51 * 51) << a << " " << b;
    }
  }
  EXPECT_EQ(palette_table.classify(Palette::sky().r, Palette::sky().g, Palette::sky().b), lm_nav::vision::kSky);
  EXPECT_EQ(palette_table.classify(Palette::floor().r, Palette::floor().g, Palette::floor().b), lm_nav::vision::kFloor);
  EXPECT_EQ(palette_table.classify(128, 128, 128), lm_nav::vision::kObstacle);
  // The first colours, which small worlds get, are the most distinct: pure red, then far from it.
  EXPECT_EQ(Palette::tableColour(1).r, 255);
  EXPECT_EQ(Palette::tableColour(1).g, 0);
}

TEST(Palette, AWorldsColoursInNameOrderThenTheTargetAndTheNest)
{
  World w = emptyWorld();
  w.addLandmark({{10, 10}, "lm_b", {}});
  w.addLandmark({{20, 20}, "lm_a", {}});
  const Palette p = Palette::forWorld(w);
  ASSERT_EQ(p.size(), 4);
  EXPECT_EQ(p.name(1), "lm_a");
  EXPECT_EQ(p.name(2), "lm_b");
  EXPECT_EQ(p.name(3), "food");
  EXPECT_EQ(p.name(4), "nest");
  EXPECT_TRUE(p.isLandmark(2));
  EXPECT_FALSE(p.isLandmark(3));
  EXPECT_EQ(p.entryOf("lm_b"), 2);
  EXPECT_EQ(p.entryOf("nowhere"), 0);
  World big(100, 100, lm_nav::core::Topology::Bounded);
  for (int i = 0; i < Palette::capacity(); ++i)
    big.addLandmark({{i % 100, 10 + i / 100}, "lm_" + std::to_string(i), {}});
  EXPECT_EQ(lm_nav::test::errorOf<std::invalid_argument>([&] { Palette::forWorld(big); }),
            "the camera's palette holds " + std::to_string(Palette::capacity()) + " colours; the world has " +
                std::to_string(Palette::capacity() + 1) + " (landmarks, the target and the nest)");
}

TEST(Palette, GivenColoursClassifyAsTheirEntriesAndFarPixelsAsNone)
{
  const Palette p = Palette::fromColours({{"red", {255, 0, 0}}, {"teal", {0, 128, 128}}}, {{"food", {0, 0, 255}}});
  ASSERT_EQ(p.size(), 3);
  EXPECT_EQ(p.landmarks(), 2);
  EXPECT_TRUE(p.isLandmark(2));
  EXPECT_FALSE(p.isLandmark(3));
  EXPECT_EQ(p.classify(255, 0, 0), 1);
  EXPECT_EQ(p.classify(230, 20, 25), 1) << "a darker red is still red";
  EXPECT_EQ(p.classify(0, 128, 128), 2);
  EXPECT_EQ(p.classify(0, 0, 255), 3);
  EXPECT_EQ(p.classify(255, 255, 0), lm_nav::vision::kUnknown) << "yellow is far from every entry";
  EXPECT_EQ(p.classify(Palette::sky().r, Palette::sky().g, Palette::sky().b), lm_nav::vision::kSky);
  // Unlike a world's palette, a given one knows no table colour beyond its own.
  const lm_nav::core::Rgb stranger = Palette::tableColour(50);
  const int cls = p.classify(stranger.r, stranger.g, stranger.b);
  EXPECT_TRUE(cls <= p.size() || cls >= lm_nav::vision::kSky) << "never an entry it lacks: " << cls;
  // The limits: an empty palette is allowed; one colour more than the table holds is not.
  EXPECT_EQ(Palette::fromColours({}, {}).size(), 0);
  std::vector<lm_nav::vision::PaletteColour> many;
  for (int k = 1; k <= Palette::capacity(); ++k)
    many.push_back({"c" + std::to_string(k), Palette::tableColour(k)});
  EXPECT_EQ(Palette::fromColours(many, {}).size(), Palette::capacity()) << "the whole table is one palette";
  EXPECT_EQ(lm_nav::test::errorOf<std::invalid_argument>(
                [&] {
                  Palette::fromColours(many, {{"one_more", {1, 2, 3}}});
                }),
            "landmarks: a palette holds at most " + std::to_string(Palette::capacity()) + " colours; this has " +
                std::to_string(Palette::capacity() + 1));
}

TEST(Palette, AWorldsPaletteFileReadsBackAndDetectsAsTheWorldsOwn)
{
  World w = emptyWorld();
  w.addLandmark({{10, 20}, "lm_b", {}});
  w.addLandmark({{14, 20}, "lm_a", {}});
  const Palette world = Palette::forWorld(w);
  const Palette file = lm_nav::lab::parsePalette(lm_nav::vision::paletteToYaml(world), "w.yaml");
  ASSERT_EQ(file.size(), world.size());
  EXPECT_EQ(file.landmarks(), world.landmarks());
  for (int e = 1; e <= world.size(); ++e)
  {
    EXPECT_EQ(file.name(e), world.name(e));
    EXPECT_EQ(file.rgb(e).r, world.rgb(e).r);
    EXPECT_EQ(file.rgb(e).g, world.rgb(e).g);
    EXPECT_EQ(file.rgb(e).b, world.rgb(e).b);
  }
  EXPECT_EQ(lm_nav::vision::paletteToYaml(file), lm_nav::vision::paletteToYaml(world));
  cv::Mat frame;
  const auto truth = look(w, Pose{12.5, 12.5, 90.0}, CameraParams(), SensorParams(), &frame);
  ASSERT_EQ(truth.size(), 2u);
  lm_nav::vision::Detector detector{CameraParams()};
  std::vector<Detection> through_file;
  detector.detect(frame, file, through_file);
  ASSERT_EQ(through_file.size(), truth.size());
  for (size_t k = 0; k < truth.size(); ++k)
  {
    EXPECT_EQ(through_file[k].entry, truth[k].entry);
    EXPECT_EQ(through_file[k].bearing_deg, truth[k].bearing_deg);
    EXPECT_EQ(through_file[k].distance, truth[k].distance);
  }
}

TEST(PaletteFile, EveryInvalidFixtureFailsWithItsExactMessage)
{
  const auto files = lm_nav::test::listYaml(std::string(LM_NAV_TEST_FIXTURES) + "/palettes/invalid");
  ASSERT_GE(files.size(), 25u);
  for (const std::string& f : files)
  {
    const std::string expected = lm_nav::test::expectedMessage(f);
    ASSERT_FALSE(expected.empty()) << f << " has no '# expect:' first line";
    EXPECT_EQ(lm_nav::test::errorOf<lm_nav::lab::PaletteFileError>([&] { lm_nav::lab::loadPalette(f); }),
              f + ": " + expected);
  }
}

TEST(PaletteFile, TheShippedPalettesLoadAndAFileOverTheLimitIsRefusedUnread)
{
  for (const std::string& f : lm_nav::test::listYaml(std::string(LM_NAV_CONFIG_DIR) + "/palettes"))
    EXPECT_NO_THROW(lm_nav::lab::loadPalette(f)) << f;
  EXPECT_EQ(lm_nav::test::errorOf<lm_nav::lab::PaletteFileError>([] { lm_nav::lab::loadPalette("/nonexistent.yaml"); }),
            "/nonexistent.yaml: cannot open the file");
  EXPECT_EQ(lm_nav::test::errorOf<lm_nav::lab::PaletteFileError>([] { lm_nav::lab::loadPalette("/tmp"); }),
            "/tmp: is not a regular file");
  char dir[] = "/tmp/lm_nav_palette_XXXXXX";
  ASSERT_NE(mkdtemp(dir), nullptr);
  const std::string big = std::string(dir) + "/big.yaml";
  {
    std::ofstream out(big);
    out << "landmarks: []\nobjects: []\n";
  }
  ASSERT_EQ(truncate(big.c_str(), lm_nav::lab::kMaxPaletteFileBytes + 1), 0);  // sparse: nothing is written
  EXPECT_EQ(lm_nav::test::errorOf<lm_nav::lab::PaletteFileError>([&] { lm_nav::lab::loadPalette(big); }),
            big + ": has " + std::to_string(lm_nav::lab::kMaxPaletteFileBytes + 1) + " bytes (the limit is " +
                std::to_string(lm_nav::lab::kMaxPaletteFileBytes) + ")");
  unlink(big.c_str());
  rmdir(dir);
}

TEST(Camera, ALandmarkStraightAheadIsCentredWithTheHeightItsDistanceGives)
{
  const CameraParams camera;
  for (const int d : {3, 6, 10, 15, 19})
  {
    World w = emptyWorld();
    w.addLandmark({{30, 10 + d}, "lm_a", {}});
    cv::Mat frame;
    const auto found = look(w, lm_nav::core::poseAt({30, 10}, 90.0), camera, SensorParams(), &frame);
    const auto a = ofColour(w, found, "lm_a");
    ASSERT_EQ(a.size(), 1u) << d;
    EXPECT_NEAR(a[0].bearing_deg, 90.0, 0.5) << d;
    EXPECT_NEAR(a[0].distance, d, 0.05 * d) << d;
    // Its columns: the disc of radius 0.35 subtends 2 asin(0.35 / d), centred on the middle.
    const double half_cols = std::asin(camera.landmark_radius / d) * 180.0 / kPi * camera.width / 180.0;
    EXPECT_NEAR(0.5 * (a[0].col0 + a[0].col1 + 1), camera.width / 2.0, 1.0) << d;
    EXPECT_NEAR(a[0].col1 - a[0].col0 + 1, 2.0 * half_cols, 1.5) << d;
    // Its rows: horizon -/+ focal * height / depth of the front surface.
    const double focal = 0.5 * camera.height / std::tan(0.5 * camera.vfov_deg * kPi / 180.0);
    const double depth = d - camera.landmark_radius;
    EXPECT_NEAR(a[0].bottom + 1, std::min(64.0, 32.0 + focal * camera.mount_height / depth), 1.0) << d;
    EXPECT_NEAR(a[0].top, std::max(0.0, 32.0 - focal * (camera.landmark_height - camera.mount_height) / depth), 1.0)
        << d;
  }
}

TEST(Camera, BearingsAndBandsAgreeWithTheTruthAroundTheField)
{
  // A landmark 8 cells away at bearings over the whole field, the band edges among them.
  const SensorParams sensors;
  int agree = 0, total = 0;
  for (double b = 1.0; b <= 179.0; b += 0.5)
  {
    World w = emptyWorld();
    const Pose pose{30.5, 30.5, 90.0};
    const double a = (b - 90.0 + 90.0) * kPi / 180.0;
    const Cell cell = World::cellOf(pose.x + 8.0 * std::cos(a), pose.y + 8.0 * std::sin(a));
    w.addLandmark({cell, "lm_a", {}});
    const lm_nav::core::Sighting truth = lm_nav::core::sight(w, pose, cell, sensors);
    if (!truth.visible)
      continue;
    const auto found = ofColour(w, look(w, pose), "lm_a");
    ASSERT_EQ(found.size(), 1u) << b;
    EXPECT_NEAR(found[0].bearing_deg, truth.bearing_deg, 0.6) << b;
    agree += lm_nav::core::directionFromBearing(found[0].bearing_deg) ==
             lm_nav::core::directionFromBearing(truth.bearing_deg);
    ++total;
  }
  ASSERT_GT(total, 300);
  // Only a landmark within a quarter of a degree of a band edge may fall on the other side.
  EXPECT_GE(agree, total - 12) << agree << " of " << total;
}

TEST(Camera, ALandmarkCutByTheImagesSideIsCompletedOrDroppedAsItsCentreLies)
{
  // To the robot's left, 3 cells away: its disc spans about 13 degrees, some of it beyond the
  // field's edge. Its centre 1 degree inside the field is in view (the locator's judgement), 2
  // degrees behind the edge is not.
  for (const double heading : {91.0, 88.0})
  {
    World w = emptyWorld();
    w.addLandmark({{27, 30}, "lm_a", {}});
    const Pose pose{30.5, 30.5, heading};
    const lm_nav::core::Sighting truth = lm_nav::core::sight(w, pose, {27, 30}, SensorParams());
    const auto found = ofColour(w, look(w, pose), "lm_a");
    EXPECT_EQ(truth.visible, heading > 90.0);
    EXPECT_EQ(found.size(), truth.visible ? 1u : 0u) << heading;
    if (truth.visible && !found.empty())
    {
      EXPECT_NEAR(found[0].bearing_deg, truth.bearing_deg, 1.0);
      EXPECT_NEAR(found[0].distance, truth.distance, 0.1 * truth.distance);
    }
  }
}

TEST(Camera, APartlyHiddenLandmarkIsFoundAtTheBearingOfWhatShows)
{
  // A wall covers the right half of a landmark 12 cells ahead.
  World w = emptyWorld();
  w.addLandmark({{30, 42}, "lm_a", {}});
  w.setObstacleBlocks({{31, 36, 3, 1}});
  const Pose pose{30.2, 30.5, 90.0};
  const auto found = ofColour(w, look(w, pose), "lm_a");
  ASSERT_EQ(found.size(), 1u);
  const lm_nav::core::Sighting truth = lm_nav::core::sight(w, pose, {30, 42}, SensorParams());
  EXPECT_NEAR(found[0].bearing_deg, truth.bearing_deg, 1.5);
  EXPECT_NEAR(found[0].distance, truth.distance, 0.1 * truth.distance);
}

TEST(Camera, WithoutOcclusionLandmarksShowThroughWalls)
{
  World w = emptyWorld();
  w.addLandmark({{30, 42}, "lm_a", {}});
  w.setObstacleBlocks({{27, 36, 7, 1}});  // hides it whole from (30.5, 30.5)
  const Pose pose = lm_nav::core::poseAt({30, 30}, 90.0);
  SensorParams sensors;
  EXPECT_TRUE(ofColour(w, look(w, pose, CameraParams(), sensors), "lm_a").empty());
  sensors.occlusion = false;  // the paper's reading: sight by distance alone
  const auto seen = ofColour(w, look(w, pose, CameraParams(), sensors), "lm_a");
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_NEAR(seen[0].distance, 12.0, 0.6);
}

TEST(Detector, TwoBlobsOfOneColourSideBySideAtTwoDistancesStayApart)
{
  const CameraParams camera;
  World w = emptyWorld();
  w.addLandmark({{30, 40}, "lm_a", {}});
  const Palette palette = Palette::forWorld(w);
  cv::Mat image(camera.height, camera.width, CV_8UC3,
                cv::Scalar(Palette::floor().r, Palette::floor().g, Palette::floor().b));
  const lm_nav::core::Rgb c = Palette::tableColour(1);
  // Columns 100-109 rows 20-43 (near), 110-115 rows 28-35 (far), touching.
  cv::rectangle(image, cv::Rect(100, 20, 10, 24), cv::Scalar(c.r, c.g, c.b), cv::FILLED);
  cv::rectangle(image, cv::Rect(110, 28, 6, 8), cv::Scalar(c.r, c.g, c.b), cv::FILLED);
  lm_nav::vision::Detector detector(camera);
  std::vector<Detection> found;
  detector.detect(image, palette, found);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_LT(found[0].distance, found[1].distance) << "nearest first";
  EXPECT_EQ(found[0].col0, 100);
  EXPECT_EQ(found[1].col0, 110);
  // A speck of the colour is noise; a colour of no object of the world is not reported.
  cv::Mat specks = image.clone();
  specks.setTo(cv::Scalar(Palette::floor().r, Palette::floor().g, Palette::floor().b));
  specks.at<cv::Vec3b>(10, 10) = cv::Vec3b(c.r, c.g, c.b);
  const lm_nav::core::Rgb stranger = Palette::tableColour(50);
  cv::rectangle(specks, cv::Rect(200, 20, 10, 24), cv::Scalar(stranger.r, stranger.g, stranger.b), cv::FILLED);
  // A strip one column wide is the blended edge of an object in a blurred image, not a landmark.
  cv::rectangle(specks, cv::Rect(300, 10, 1, 40), cv::Scalar(c.r, c.g, c.b), cv::FILLED);
  detector.detect(specks, palette, found);
  EXPECT_TRUE(found.empty());
  cv::rectangle(specks, cv::Rect(300, 10, 2, 40), cv::Scalar(c.r, c.g, c.b), cv::FILLED);
  detector.detect(specks, palette, found);
  EXPECT_EQ(found.size(), 1u) << "two columns are";
  // A frame of the wrong size gives nothing rather than reading out of bounds.
  detector.detect(cv::Mat(10, 10, CV_8UC3), palette, found);
  EXPECT_TRUE(found.empty());
}

TEST(Camera, ParametersOutOfRangeAreRefusedByName)
{
  auto error = [](void (*set)(CameraParams&))
  {
    CameraParams c;
    set(c);
    return lm_nav::test::errorOf<std::invalid_argument>([&] { c.validate(); });
  };
  EXPECT_EQ(error([](CameraParams& c) { c.width = 4; }), "parameter 'image_width' = 4: must be in [8, 4096]");
  EXPECT_EQ(error([](CameraParams& c) { c.height = 5000; }), "parameter 'image_height' = 5000: must be in [8, 1024]");
  EXPECT_EQ(error([](CameraParams& c) { c.pixel_noise = -1; }), "parameter 'image_noise' = -1: must be in [0, 128]");
  EXPECT_EQ(error([](CameraParams& c) { c.gain = 0; }), "parameter 'image_gain' = 0: must be in (0, 4]");
  EXPECT_EQ(error([](CameraParams& c) { c.hue_shift_deg = 200; }),
            "parameter 'image_hue_shift' = 200: must be in [-180, 180]");
  lm_nav::core::TrialParams p;
  p.sim.sensing = lm_nav::core::Sensing::Camera;
  const World w = emptyWorld();
  EXPECT_EQ(lm_nav::test::errorOf<std::invalid_argument>(
                [&] { lm_nav::core::Simulator sim(w, p.sim, lm_nav::core::Rng(1)); }),
            "parameter 'sensing' = 'camera': no camera was given to this simulator");
}

TEST(Camera, InASimulatorItMatchesTheTruthItReplaces)
{
  // A scout's walk on generated worlds of each kind, sensed through the camera: the detections
  // against the truth of every frame.
  auto stats = std::make_shared<lm_nav::vision::PerceptionStats>();
  for (const bool obstacles : {false, true})
  {
    for (const auto layout : {lm_nav::lab::LandmarkLayout::Regular, lm_nav::lab::LandmarkLayout::Irregular})
    {
      lm_nav::lab::GeneratorParams gp;
      gp.obstacles = obstacles;
      gp.layout = layout;
      lm_nav::core::Rng rng(11);
      const World w = lm_nav::lab::generateWorld(gp, rng);
      lm_nav::core::TrialParams p;
      p.sim.sensing = lm_nav::core::Sensing::Camera;
      p.sim.locator = lm_nav::vision::cameraLocator(p.sim.camera, p.sim.sensors, stats);
      p.homing = false;
      lm_nav::core::runScout(w, p, 11);
    }
  }
  long truth = 0, found = 0;
  for (int b = 0; b < lm_nav::vision::PerceptionStats::kBands; ++b)
  {
    truth += stats->truth_clear[static_cast<size_t>(b)];
    found += stats->found_clear[static_cast<size_t>(b)];
  }
  ASSERT_GT(stats->frames, 500);
  ASSERT_GT(truth, 2000);
  EXPECT_GE(static_cast<double>(found), 0.99 * truth) << found << " of " << truth << " clear landmarks found";
  // Precision: a detection is right when its landmark is there; where the truth's line of sight to
  // the centre is blocked and the image shows part of it, the camera is right too.
  EXPECT_GE(static_cast<double>(stats->true_positive + stats->seen_past_truth), 0.995 * stats->detections)
      << stats->true_positive << " + " << stats->seen_past_truth << " of " << stats->detections << ", "
      << stats->confused << " confused";
  EXPECT_GE(static_cast<double>(stats->band_agree), 0.99 * stats->true_positive) << "Table 1 bands";
  EXPECT_LE(stats->distanceErrorQuantile(0.5), 0.05) << "median distance error";
  EXPECT_GE(static_cast<double>(stats->objects_found), 0.95 * stats->objects_truth);
}

TEST(Camera, ATrialThroughTheCameraIsReproducibleAndNoiseIsSeeded)
{
  lm_nav::lab::GeneratorParams gp;
  gp.obstacles = true;
  lm_nav::core::Rng rng(5);
  const World w = lm_nav::lab::generateWorld(gp, rng);
  lm_nav::core::TrialParams p;
  lm_nav::core::applyTrialSpec(p, "sensing=camera,image_noise=6");
  const auto a = lm_nav::lab::runTrial(w, p, 5, {lm_nav::lab::FollowerKind::Route});
  const auto b = lm_nav::lab::runTrial(w, p, 5, {lm_nav::lab::FollowerKind::Route});
  ASSERT_TRUE(a.scout_found);
  EXPECT_EQ(a.scout_steps, b.scout_steps);
  EXPECT_EQ(a.raw_points, b.raw_points);
  ASSERT_EQ(a.followers.size(), 1u);
  EXPECT_EQ(a.followers[0].steps, b.followers[0].steps);
  lm_nav::core::applyTrialSpec(p, "image_noise=0");
  const auto clean = lm_nav::lab::runTrial(w, p, 5, {lm_nav::lab::FollowerKind::Route});
  lm_nav::core::applyTrialSpec(p, "sensing=truth");
  const auto truth = lm_nav::lab::runTrial(w, p, 5, {lm_nav::lab::FollowerKind::Route});
  ASSERT_TRUE(clean.scout_found && truth.scout_found);
  // The walk does not read landmarks; the target's sighting and reach decide where it ends.
  EXPECT_NEAR(clean.scout_steps, truth.scout_steps, 3);
}
}  // namespace
