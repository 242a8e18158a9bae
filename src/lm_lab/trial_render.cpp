#include "lm_nav/lab/trial_render.h"

#include "lm_nav/lab/render.h"

namespace lm_nav
{
namespace core
{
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
  drawCaption(img, title);
  drawCaption(img, caption, 1);
  return img;
}

}  // namespace core
}  // namespace lm_nav
