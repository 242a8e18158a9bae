#include "lm_nav/lab/render.h"

#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace lm_nav
{
namespace lab
{
using namespace core;

namespace
{
cv::Scalar bgr(Rgb c)
{
  return cv::Scalar(c.b, c.g, c.r);
}

/// Pixel centre of a continuous world point; y is flipped so north is up.
cv::Point toPixel(const World& w, double x, double y, int px)
{
  return cv::Point(static_cast<int>(std::lround(x * px)), static_cast<int>(std::lround((w.height() - y) * px)));
}

cv::Rect cellRect(const World& w, Cell c, int px)
{
  return cv::Rect(c.x * px, (w.height() - 1 - c.y) * px, px, px);
}
}  // namespace

cv::Mat renderWorld(const World& w, const RenderOptions& o)
{
  const int px = o.cell_px;
  cv::Mat img(w.height() * px, w.width() * px, CV_8UC3, cv::Scalar(250, 250, 250));
  if (o.grid_lines && px >= 4)
  {
    const cv::Scalar line(232, 232, 232);
    for (int x = 0; x <= w.width(); ++x)
      cv::line(img, cv::Point(x * px, 0), cv::Point(x * px, img.rows), line, 1);
    for (int y = 0; y <= w.height(); ++y)
      cv::line(img, cv::Point(0, y * px), cv::Point(img.cols, y * px), line, 1);
  }
  for (int y = 0; y < w.height(); ++y)
  {
    for (int x = 0; x < w.width(); ++x)
    {
      if (w.isObstacle(Cell{x, y}))
        cv::rectangle(img, cellRect(w, Cell{x, y}, px), cv::Scalar(90, 90, 90), cv::FILLED);
    }
  }
  for (const Landmark& lm : w.landmarks())
  {
    const cv::Point c = toPixel(w, lm.cell.x + 0.5, lm.cell.y + 0.5, px);
    cv::circle(img, c, std::max(3, px), bgr(lm.display), cv::FILLED, cv::LINE_AA);
    cv::circle(img, c, std::max(3, px), cv::Scalar(40, 40, 40), 1, cv::LINE_AA);
  }
  drawMarkers(img, w, o);
  return img;
}

void drawMarkers(cv::Mat& img, const World& w, const RenderOptions& o)
{
  const int px = o.cell_px;
  const Home& h = w.home();
  const cv::Point hc = toPixel(w, h.cell.x + 0.5, h.cell.y + 0.5, px);
  cv::circle(img, hc, std::max(4, px + 2), cv::Scalar(200, 90, 20), 2, cv::LINE_AA);
  if (w.target())
  {
    const cv::Point tc = toPixel(w, w.target()->cell.x + 0.5, w.target()->cell.y + 0.5, px);
    const int r = std::max(4, px + 2);
    std::vector<cv::Point> diamond{{tc.x, tc.y - r}, {tc.x + r, tc.y}, {tc.x, tc.y + r}, {tc.x - r, tc.y}};
    cv::fillConvexPoly(img, diamond, cv::Scalar(30, 30, 220), cv::LINE_AA);
  }
  // Food sources with food left, as the target but in orange.
  for (const FoodSource& f : w.sources())
  {
    if (f.amount < 1)
      continue;
    const cv::Point fc = toPixel(w, f.cell.x + 0.5, f.cell.y + 0.5, px);
    const int r = std::max(4, px + 2);
    std::vector<cv::Point> diamond{{fc.x, fc.y - r}, {fc.x + r, fc.y}, {fc.x, fc.y + r}, {fc.x - r, fc.y}};
    cv::fillConvexPoly(img, diamond, cv::Scalar(0, 140, 255), cv::LINE_AA);
  }
}

void drawTrajectory(cv::Mat& img, const World& w, const std::vector<Pose>& traj, Rgb colour, const RenderOptions& o,
                    int thickness)
{
  for (size_t i = 1; i < traj.size(); ++i)
  {
    const Pose& a = traj[i - 1];
    const Pose& b = traj[i];
    if (std::fabs(a.x - b.x) > w.width() / 2.0 || std::fabs(a.y - b.y) > w.height() / 2.0)
      continue;  // wrapped across a torus seam
    cv::line(img, toPixel(w, a.x, a.y, o.cell_px), toPixel(w, b.x, b.y, o.cell_px), bgr(colour), thickness,
             cv::LINE_AA);
  }
}

void drawCaption(cv::Mat& img, const std::string& text, int line)
{
  const cv::Point at(6, 18 + 18 * line);
  cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(255, 255, 255), 3, cv::LINE_AA);
  cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(20, 20, 20), 1, cv::LINE_AA);
}

void writePng(const std::string& path, const cv::Mat& image)
{
  bool ok = false;
  try
  {
    ok = cv::imwrite(path, image);
  }
  catch (const cv::Exception& e)
  {
    throw std::runtime_error(path + ": cannot write PNG: " + e.what());
  }
  if (!ok)
    throw std::runtime_error(path + ": cannot write PNG");
}

}  // namespace lab
}  // namespace lm_nav
