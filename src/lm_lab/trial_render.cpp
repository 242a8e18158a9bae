#include "lm_nav/lab/trial_render.h"

#include <opencv2/core.hpp>

#include "lm_nav/lab/render.h"

namespace lm_nav
{
namespace lab
{
using namespace core;

cv::Mat renderTrial(const World& world, const TrialResult& r, const std::string& title)
{
  cv::Mat img = renderWorld(world);
  drawTrajectory(img, world, r.scout.trajectory, Rgb{240, 140, 20});
  std::string caption = "scout " + std::to_string(r.scout_steps) + " steps (orange)";
  if (!r.followers.empty())
  {
    const FollowerOutcome& f = r.followers.front();
    drawTrajectory(img, world, f.run.trajectory, Rgb{30, 90, 230});
    caption += ", follower (" + std::string(toString(f.kind)) + ") " + std::to_string(f.steps) + " steps (blue)";
  }
  drawMarkers(img, world);
  // The captions get a band of their own above the world, so that they hide no path.
  cv::Mat framed;
  cv::copyMakeBorder(img, framed, 44, 0, 0, 0, cv::BORDER_CONSTANT, cv::Scalar(255, 255, 255));
  drawCaption(framed, title);
  drawCaption(framed, caption, 1);
  return framed;
}

}  // namespace lab
}  // namespace lm_nav
