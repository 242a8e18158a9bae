// A simulated forward camera and the landmark detector that reads its images (method section 2:
// landmarks told apart by colour, their direction and rough distance): the renderer is the
// simulator's side (it reads the world), the detector the robot's (it reads only pixels and the
// palette). ROS-free; OpenCV for the images.
#ifndef LM_NAV_VISION_CAMERA_H
#define LM_NAV_VISION_CAMERA_H

#include <opencv2/core.hpp>

#include <array>
#include <functional>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "lm_nav/core/field_error.h"
#include "lm_nav/core/locator.h"
#include "lm_nav/core/sensors.h"
#include "lm_nav/core/world.h"

namespace lm_nav
{
namespace vision
{
/// Colour classes a pixel falls in besides a palette entry.
enum PixelClass : uint8_t
{
  kUnknown = 0,
  kSky = 253,
  kFloor = 254,
  kObstacle = 255
};

/// One named colour of a palette.
struct PaletteColour
{
  std::string name;
  core::Rgb rgb;
};

/// A palette that cannot be built: `field` names the entry (e.g. "landmarks[2].rgb").
class PaletteError : public core::FieldError<std::invalid_argument>
{
public:
  PaletteError(const std::string& field, const std::string& problem)
    : FieldError(field + ": " + problem, field, problem)
  {
  }
};

/// The colours a camera tells apart: landmark colours (entries 1..landmarks), then objects' (the
/// target, the nest). A simulated world's palette gives each of its colours an RGB from one fixed
/// table of colours chosen far apart from each other and from the sky, the floor and the obstacles;
/// a palette file (a real camera's) gives its own. A pixel is classified once, through a
/// 32 x 32 x 32 lookup table, as its nearest colour within kMaxDistance.
class Palette
{
public:
  /// Entries the fixed table holds, and the most a palette may have.
  static int capacity();
  /// Two colours of a palette, or one and the sky, floor or obstacle colour, at least this far
  /// apart (Euclidean, RGB): nearer, the lookup table's 8-level bins cannot tell them apart.
  static constexpr int kMinSeparation = 40;
  /// A pixel farther than this from every colour of the palette and the background is of no class.
  static constexpr int kMaxDistance = 90;
  /// What is wrong with a palette of `colours` entries: "" within capacity(), else the limit and
  /// the count (checked by a reader before it reads the entries, and by fromColours).
  static std::string countProblem(size_t colours);
  /// Throws std::invalid_argument naming the count when the world has more colours than capacity().
  static Palette forWorld(const core::World& world);
  /// A palette of given colours. Throws PaletteError naming the entry: a name the route format
  /// cannot carry, a name given twice, colours nearer than kMinSeparation, more than capacity().
  static Palette fromColours(const std::vector<PaletteColour>& landmarks, const std::vector<PaletteColour>& objects);
  /// Entries 1..size() (0 is no entry).
  int size() const
  {
    return static_cast<int>(names_.size());
  }
  const std::string& name(int entry) const
  {
    return names_.at(static_cast<size_t>(entry - 1));
  }
  bool isLandmark(int entry) const
  {
    return entry >= 1 && entry <= landmarks_;
  }
  int landmarks() const
  {
    return landmarks_;
  }
  /// The entry of a colour name, or 0.
  int entryOf(const std::string& name) const;
  core::Rgb rgb(int entry) const
  {
    return rgbs_.at(static_cast<size_t>(entry - 1));
  }
  /// Colour `k` (1..capacity()) of the fixed table.
  static core::Rgb tableColour(int k);
  static core::Rgb sky();
  static core::Rgb floor();
  static core::Rgb obstacle();
  /// A pixel's class: an entry (1..size(); a world's palette may also give a table colour of no
  /// entry, > size()), kSky, kFloor, kObstacle, or kUnknown when no colour is near.
  uint8_t classify(uint8_t r, uint8_t g, uint8_t b) const
  {
    return (*lut_)[static_cast<size_t>((r >> 3) << 10 | (g >> 3) << 5 | (b >> 3))];
  }
  /// The table classify() reads: index (r >> 3) << 10 | (g >> 3) << 5 | (b >> 3).
  const uint8_t* lookupTable() const
  {
    return lut_->data();
  }

private:
  std::vector<std::string> names_;
  std::vector<core::Rgb> rgbs_;
  int landmarks_ = 0;
  std::shared_ptr<const std::vector<uint8_t>> lut_;
};

/// A palette file's text (YAML: `landmarks` and `objects`, each a list of {name, rgb: [r, g, b]}).
std::string paletteToYaml(const Palette& palette);

/// What the renderer drew of one landmark in a frame, for judging the detector: how many columns
/// its disc spans and in how many of them it is in front at the horizon (not hidden).
struct LandmarkCoverage
{
  int landmark = -1;  ///< index into World::landmarks()
  int columns = 0;
  int in_front = 0;
};

/// Renders the camera's image (RGB, height x width) from a pose: sky and floor, obstacle blocks as
/// grey walls, landmarks, the target and the nest as upright cylinders of their palette colours,
/// each column one ray with a depth order. Only objects within the view range are drawn; with
/// occlusion off (the paper's reading) landmarks show through obstacles.
class Renderer
{
public:
  Renderer(const core::CameraParams& camera, const core::SensorParams& sensors);
  /// Draws into `image` (reallocated to height x width CV_8UC3 when needed). `rng` drives the
  /// optional image noise (not drawn from when all noise is off).
  void render(const core::World& world, const Palette& palette, const core::Pose& pose, cv::Mat& image, core::Rng& rng);
  /// The landmarks the last frame drew, with their coverage.
  const std::vector<LandmarkCoverage>& coverage() const
  {
    return coverage_;
  }
  /// Bearing (degrees, 0 right .. 180 left) of the centre of column `c` (a fraction for edges).
  double bearingOf(double column) const;
  /// Pixels per unit of tan(elevation): rows = horizon -/+ focal() * height / distance.
  double focal() const
  {
    return focal_;
  }

private:
  struct Item
  {
    double dx;  ///< centre offset from the robot, cells
    double dy;
    double radius;
    double height;
    core::Rgb rgb;
    int landmark;  ///< index into the world's landmarks, -1 for an object
    int slot;      ///< its entry in coverage_, -1 for an object
  };
  struct Hit
  {
    double depth;
    int item;
  };
  void collect(const core::World& world, const Palette& palette, const core::Pose& pose);
  /// The obstacle cells within reach of the pose, into window_ (wrapped once per frame, not per ray).
  void gather(const core::World& world, const core::Pose& pose);
  double obstacleDepth(const core::Pose& pose, double ux, double uy) const;
  void drawSpan(cv::Mat& image, int column, double depth, double height, core::Rgb rgb) const;
  void addNoise(cv::Mat& image, core::Rng& rng) const;

  core::CameraParams p_;
  core::SensorParams sensors_;
  double focal_;
  cv::Mat background_;                 ///< sky and floor, copied into every frame
  std::vector<double> ray_x_, ray_y_;  ///< each column's direction for a robot heading 90
  std::vector<Item> items_;
  std::vector<Hit> hits_;
  /// The cells around the robot's, side 2 * reach_ + 1: 0 free, 1 obstacle, 2 off a bounded grid.
  std::vector<uint8_t> window_;
  int reach_ = 0;
  int window_x0_ = 0;  ///< the window's first cell (not wrapped)
  int window_y0_ = 0;
  bool any_obstacle_ = false;
  std::vector<LandmarkCoverage> coverage_;
};

/// One coloured blob the detector found.
struct Detection
{
  int entry = 0;  ///< palette entry
  double bearing_deg = 90.0;
  double distance = 0.0;    ///< to the object's centre, cells
  double confidence = 0.0;  ///< the share of its expected width seen, 0..1
  int col0 = 0;             ///< columns and rows it covers (inclusive)
  int col1 = 0;
  int top = 0;
  int bottom = 0;
};

/// Reads landmarks from a camera image: one pass classifies every pixel through the palette's
/// lookup table; runs of one class down each column join across columns into blobs while their
/// heights agree (two landmarks of one colour side by side at different distances stay apart);
/// blobs too small are dropped; bearing from the blob's columns (a blob cut by the image's side is
/// completed from the width its distance implies, and dropped when its centre lies outside the
/// field), distance from its height, or from the edge of it that is neither cut nor hidden.
class Detector
{
public:
  explicit Detector(const core::CameraParams& camera);
  /// The detections in `image` (CV_8UC3, the camera's size), nearest first.
  void detect(const cv::Mat& image, const Palette& palette, std::vector<Detection>& out);
  /// Blobs smaller than this many pixels, or fewer rows than kMinRows, are noise.
  static constexpr int kMinArea = 4;
  static constexpr int kMinRows = 2;
  /// A blob one column wide is the blended edge of another object (a blurred image), not a
  /// landmark: one at the view range spans 4 columns at the default width.
  static constexpr int kMinColumns = 2;
  /// Pixels of another class within a column run that do not end it (image noise).
  static constexpr int kMaxGap = 2;

private:
  struct Blob
  {
    int entry;
    int col0, col1, top, bottom;
    int last_top, last_bottom;  ///< the run in its last column
    int area;
    bool bottom_hidden;
  };
  struct Run
  {
    int entry, top, bottom;
  };
  void runs(int column);
  Detection measure(const Blob& b, const Palette& palette) const;

  core::CameraParams p_;
  double focal_;
  std::vector<uint8_t> classes_;  ///< column-major, height per column
  std::vector<Blob> blobs_;
  std::vector<int> open_;       ///< blobs that reached the last column
  std::vector<int> next_open_;  ///< blobs that reach this one
  std::vector<Run> column_runs_;
};

/// How well a camera's detections matched the truth, summed over frames.
struct PerceptionStats
{
  static constexpr int kBands = 4;         ///< distance bands 0-5, 5-10, 10-15, 15-20+ cells
  std::array<long, kBands> truth_clear{};  ///< truth-visible landmarks not hidden in the image
  std::array<long, kBands> found_clear{};
  std::array<long, kBands> truth_hidden{};  ///< partly hidden (some of their columns covered)
  std::array<long, kBands> found_hidden{};
  long detections = 0;     ///< landmark detections
  long true_positive = 0;  ///< of them, a truth landmark of the same colour at the same bearing
  long confused = 0;       ///< at the bearing of a truth landmark of another colour
  /// A landmark of that colour is there (in range, in the field) but the truth's line of sight to
  /// its centre is blocked: the image shows the part of it that is in sight. Not an error.
  long seen_past_truth = 0;
  long band_agree = 0;               ///< of the true positives, the Table 1 band is the truth's
  std::vector<long> distance_error;  ///< true positives by |error| / distance, in 0.5 % bins (200)
  long objects_truth = 0;            ///< the target and the nest
  long objects_found = 0;
  long frames = 0;
  /// (truth colour, detected colour) -> count, for the confusion table.
  std::vector<std::pair<std::pair<std::string, std::string>, long>> confusions;
  void add(const PerceptionStats& o);
  /// The error (a share) below which `q` of the true positives lie, or -1 without any.
  double distanceErrorQuantile(double q) const;
};

/// The detections as a locator reports them: the nearest blob of each colour stands for it
/// (detections come nearest first), landmarks and objects apart.
void reportDetections(const std::vector<Detection>& detections, const Palette& palette,
                      std::vector<core::SeenObject>& landmarks, std::vector<core::SeenObject>& objects);

/// Given each frame a camera locator renders, before it is detected (a simulator publishing its
/// camera's images). The frame is the locator's buffer: copy what must outlive the call.
using FrameSink = std::function<void(const cv::Mat& frame)>;

/// The camera as a robot's locator: renders the frame, detects, replaces the truth with the
/// detections (reportDetections), and adds to `stats` (when given) how they matched the truth it
/// replaced.
std::shared_ptr<const core::LocatorFactory> cameraLocator(const core::CameraParams& camera,
                                                          const core::SensorParams& sensors,
                                                          std::shared_ptr<PerceptionStats> stats = nullptr,
                                                          std::shared_ptr<std::mutex> stats_lock = nullptr,
                                                          FrameSink sink = nullptr);

}  // namespace vision
}  // namespace lm_nav

#endif  // LM_NAV_VISION_CAMERA_H
