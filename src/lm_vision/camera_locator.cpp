#include <algorithm>
#include <cmath>

#include "lm_nav/core/direction.h"
#include "lm_nav/vision/camera.h"

namespace lm_nav
{
namespace vision
{
namespace
{
constexpr int kErrorBins = 200;        ///< 0.5 % each, the last one open
constexpr double kMatchBearing = 5.0;  ///< a detection within this of a truth bearing is that object
constexpr double kBandWidth = 5.0;     ///< cells a distance band spans

int bandOf(double distance)
{
  return std::clamp(static_cast<int>(distance / kBandWidth), 0, PerceptionStats::kBands - 1);
}

/// The camera as a locator: one renderer, one detector, one frame buffer, kept across ticks.
class CameraLocator : public core::Locator
{
public:
  CameraLocator(const core::World& world, core::Rng rng, const core::CameraParams& camera,
                const core::SensorParams& sensors, std::shared_ptr<PerceptionStats> stats,
                std::shared_ptr<std::mutex> lock, FrameSink sink)
    : palette_(Palette::forWorld(world)),
      renderer_(camera, sensors),
      sensors_(sensors),
      detector_(camera),
      rng_(rng),
      shared_(std::move(stats)),
      lock_(std::move(lock)),
      sink_(std::move(sink))
  {
    local_.distance_error.assign(kErrorBins, 0);
  }
  ~CameraLocator() override
  {
    if (!shared_)
      return;
    std::lock_guard<std::mutex> guard(*lock_);
    shared_->add(local_);
  }

  void locate(const core::World& world, const core::Pose& pose, core::Observation& obs) override
  {
    renderer_.render(world, palette_, pose, frame_, rng_);
    if (sink_)
      sink_(frame_);
    detector_.detect(frame_, palette_, detections_);
    std::vector<core::SeenObject> landmarks, objects;
    reportDetections(detections_, palette_, landmarks, objects);
    if (shared_)
      judge(world, pose, obs, landmarks, objects);
    obs.landmarks = std::move(landmarks);
    obs.objects = std::move(objects);
  }

private:
  /// Adds how `landmarks` and `objects` (detected) match the truth in `obs`.
  void judge(const core::World& world, const core::Pose& pose, const core::Observation& obs,
             const std::vector<core::SeenObject>& landmarks, const std::vector<core::SeenObject>& objects)
  {
    ++local_.frames;
    for (const core::SeenObject& t : obs.landmarks)
    {
      bool hidden = false;
      for (const LandmarkCoverage& c : renderer_.coverage())
      {
        if (world.landmarks()[static_cast<size_t>(c.landmark)].colour == t.colour)
          hidden = c.in_front < c.columns;
      }
      const bool found =
          std::any_of(landmarks.begin(), landmarks.end(),
                      [&](const core::SeenObject& d)
                      { return d.colour == t.colour && std::fabs(d.bearing_deg - t.bearing_deg) <= kMatchBearing; });
      const int band = bandOf(t.distance);
      (hidden ? local_.truth_hidden : local_.truth_clear)[static_cast<size_t>(band)] += 1;
      (hidden ? local_.found_hidden : local_.found_clear)[static_cast<size_t>(band)] += found;
    }
    for (const core::SeenObject& d : landmarks)
    {
      ++local_.detections;
      const core::SeenObject* same = nullptr;
      const core::SeenObject* other = nullptr;
      for (const core::SeenObject& t : obs.landmarks)
      {
        if (std::fabs(d.bearing_deg - t.bearing_deg) > kMatchBearing)
          continue;
        (t.colour == d.colour ? same : other) = &t;
      }
      if (same)
      {
        ++local_.true_positive;
        local_.band_agree += same->direction == d.direction;
        const double err = std::fabs(d.distance - same->distance) / std::max(same->distance, 1e-9);
        local_.distance_error[static_cast<size_t>(std::min(kErrorBins - 1, static_cast<int>(err * 200.0)))] += 1;
      }
      else if (inSightPastTruth(world, pose, d))
      {
        ++local_.seen_past_truth;
      }
      else if (other)
      {
        ++local_.confused;
        addConfusion(other->colour, d.colour);
      }
    }
    local_.objects_truth += static_cast<long>(obs.objects.size());
    for (const core::SeenObject& t : obs.objects)
      local_.objects_found +=
          std::any_of(objects.begin(), objects.end(),
                      [&](const core::SeenObject& d)
                      { return d.colour == t.colour && std::fabs(d.bearing_deg - t.bearing_deg) <= kMatchBearing; });
  }

  /// The landmark of `d`'s colour lies at its bearing when sight is judged by distance alone.
  bool inSightPastTruth(const core::World& world, const core::Pose& pose, const core::SeenObject& d) const
  {
    core::SensorParams geometric = sensors_;
    geometric.occlusion = false;
    for (const core::Landmark& lm : world.landmarks())
    {
      if (lm.colour != d.colour)
        continue;
      const core::Sighting s = core::sight(world, pose, lm.cell, geometric);
      return s.visible && std::fabs(s.bearing_deg - d.bearing_deg) <= kMatchBearing;
    }
    return false;
  }

  void addConfusion(const std::string& truth, const std::string& seen)
  {
    for (auto& [pair, n] : local_.confusions)
    {
      if (pair.first == truth && pair.second == seen)
      {
        ++n;
        return;
      }
    }
    local_.confusions.push_back({{truth, seen}, 1});
  }

  Palette palette_;
  Renderer renderer_;
  core::SensorParams sensors_;
  Detector detector_;
  core::Rng rng_;
  cv::Mat frame_;
  std::vector<Detection> detections_;
  PerceptionStats local_;
  std::shared_ptr<PerceptionStats> shared_;
  std::shared_ptr<std::mutex> lock_;
  FrameSink sink_;
};
}  // namespace

void reportDetections(const std::vector<Detection>& detections, const Palette& palette,
                      std::vector<core::SeenObject>& landmarks, std::vector<core::SeenObject>& objects)
{
  landmarks.clear();
  objects.clear();
  for (const Detection& d : detections)
  {
    const std::string& name = palette.name(d.entry);
    auto& list = palette.isLandmark(d.entry) ? landmarks : objects;
    if (std::any_of(list.begin(), list.end(), [&](const core::SeenObject& o) { return o.colour == name; }))
      continue;
    list.push_back(core::SeenObject{name, d.bearing_deg, core::directionFromBearing(d.bearing_deg), d.distance});
  }
}

void PerceptionStats::add(const PerceptionStats& o)
{
  for (int b = 0; b < kBands; ++b)
  {
    truth_clear[static_cast<size_t>(b)] += o.truth_clear[static_cast<size_t>(b)];
    found_clear[static_cast<size_t>(b)] += o.found_clear[static_cast<size_t>(b)];
    truth_hidden[static_cast<size_t>(b)] += o.truth_hidden[static_cast<size_t>(b)];
    found_hidden[static_cast<size_t>(b)] += o.found_hidden[static_cast<size_t>(b)];
  }
  detections += o.detections;
  true_positive += o.true_positive;
  confused += o.confused;
  seen_past_truth += o.seen_past_truth;
  band_agree += o.band_agree;
  if (distance_error.size() < o.distance_error.size())
    distance_error.resize(o.distance_error.size(), 0);
  for (size_t k = 0; k < o.distance_error.size(); ++k)
    distance_error[k] += o.distance_error[k];
  objects_truth += o.objects_truth;
  objects_found += o.objects_found;
  frames += o.frames;
  for (const auto& [pair, n] : o.confusions)
  {
    auto it = std::find_if(confusions.begin(), confusions.end(), [&](const auto& e) { return e.first == pair; });
    if (it == confusions.end())
      confusions.push_back({pair, n});
    else
      it->second += n;
  }
}

double PerceptionStats::distanceErrorQuantile(double q) const
{
  long total = 0;
  for (long n : distance_error)
    total += n;
  if (total == 0)
    return -1.0;
  long seen = 0;
  for (size_t k = 0; k < distance_error.size(); ++k)
  {
    seen += distance_error[k];
    if (seen >= q * static_cast<double>(total))
      return (static_cast<double>(k) + 1.0) / 200.0;  // the bin's upper edge
  }
  return 1.0;
}

std::shared_ptr<const core::LocatorFactory> cameraLocator(const core::CameraParams& camera,
                                                          const core::SensorParams& sensors,
                                                          std::shared_ptr<PerceptionStats> stats,
                                                          std::shared_ptr<std::mutex> stats_lock, FrameSink sink)
{
  camera.validate();
  if (stats && !stats_lock)
    stats_lock = std::make_shared<std::mutex>();
  return std::make_shared<const core::LocatorFactory>(
      [camera, sensors, stats, stats_lock, sink](const core::World& world,
                                                 core::Rng rng) -> std::unique_ptr<core::Locator>
      { return std::make_unique<CameraLocator>(world, rng, camera, sensors, stats, stats_lock, sink); });
}

}  // namespace vision
}  // namespace lm_nav
