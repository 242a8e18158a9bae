// PNG pictures of a world and of trajectories in it (OpenCV).
#ifndef LM_NAV_LAB_RENDER_H
#define LM_NAV_LAB_RENDER_H

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "lm_nav/core/sensors.h"
#include "lm_nav/core/world.h"

namespace lm_nav
{
namespace lab
{
struct RenderOptions
{
  int cell_px = 6;  ///< pixels per cell
  bool grid_lines = true;
};

/// The world, north up: grid, obstacles (dark grey), landmarks (their display colour, labelled),
/// home (blue ring), target (red diamond).
cv::Mat renderWorld(const core::World& world, const RenderOptions& options = RenderOptions());

/// Home and the target again, so that they stay visible on top of trajectories.
void drawMarkers(cv::Mat& image, const core::World& world, const RenderOptions& options = RenderOptions());

/// Draws a trajectory as a polyline; a jump across a torus seam is not drawn as a line.
void drawTrajectory(cv::Mat& image, const core::World& world, const std::vector<core::Pose>& trajectory,
                    core::Rgb colour, const RenderOptions& options = RenderOptions(), int thickness = 2);

/// A one-line caption at the top left.
void drawCaption(cv::Mat& image, const std::string& text, int line = 0);

/// Writes a PNG; throws std::runtime_error naming the path when it cannot.
void writePng(const std::string& path, const cv::Mat& image);

}  // namespace lab
}  // namespace lm_nav

#endif  // LM_NAV_LAB_RENDER_H
