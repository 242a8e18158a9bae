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
  drawTrajectory(img, world, r.follower.trajectory, Rgb{30, 90, 230});
  drawMarkers(img, world);
  drawCaption(img, title);
  drawCaption(img,
              "scout " + std::to_string(r.scout_steps) + " steps (orange), follower " +
                  std::to_string(r.follower_steps) + " steps (blue)",
              1);
  return img;
}

}  // namespace core
}  // namespace lm_nav
