// The camera beside the truth: the same batch run twice on the same seeds, once with each sensing,
// and how the camera's detections matched the truth they replaced (issue: visual guides).
#ifndef LM_NAV_LAB_PERCEPTION_H
#define LM_NAV_LAB_PERCEPTION_H

#include <string>
#include <vector>

#include "lm_nav/lab/experiment.h"
#include "lm_nav/vision/camera.h"

namespace lm_nav
{
namespace lab
{
/// One camera setting against the truth on the same seeds (the route follower only).
struct CameraComparison
{
  std::string label;  ///< the setting, e.g. "image_noise=8", or "default"
  std::vector<TrialRow> truth;
  std::vector<TrialRow> camera;
  vision::PerceptionStats stats;
};

/// Runs `params` with sensing=truth and with sensing=camera (each robot's own camera), followers
/// route only. `progress` as runExperiment's.
CameraComparison compareCamera(const ExperimentParams& params, const std::string& label,
                               const std::function<void(size_t, size_t)>& progress = {});

/// The perception report: per setting, detection recall by distance band for landmarks clear in
/// the image and partly hidden, precision, the colour confusions, the share of detections in
/// another Table 1 band than the truth's, the distance error (median, 95th percentile), and the
/// route's success, steps and packed length through the camera beside the truth, paired by seed.
std::string perceptionReport(const std::vector<CameraComparison>& runs, bool markdown);
/// The same figures, a row per setting.
std::string perceptionCsv(const std::vector<CameraComparison>& runs);

}  // namespace lab
}  // namespace lm_nav

#endif  // LM_NAV_LAB_PERCEPTION_H
