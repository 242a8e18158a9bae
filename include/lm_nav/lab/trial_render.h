// A trial's picture, like the paper's figure 5.
#ifndef LM_NAV_LAB_TRIAL_RENDER_H
#define LM_NAV_LAB_TRIAL_RENDER_H

#include <string>

#include <opencv2/core.hpp>

#include "lm_nav/lab/trial.h"

namespace lm_nav
{
namespace lab
{
/// The world, the scout's trajectory in orange, the first follower's in blue, and above the world a
/// band of 44 pixels with `title` and the step counts.
cv::Mat renderTrial(const core::World& world, const TrialResult& result, const std::string& title);

}  // namespace lab
}  // namespace lm_nav

#endif  // LM_NAV_LAB_TRIAL_RENDER_H
