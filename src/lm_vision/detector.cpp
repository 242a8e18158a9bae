#include <algorithm>
#include <cmath>
#include <cstring>

#include "lm_nav/vision/camera.h"

namespace lm_nav
{
namespace vision
{
namespace
{
constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the classification reads pixels as little-endian words");
}  // namespace

Detector::Detector(const core::CameraParams& camera)
  : p_(camera), focal_(0.5 * camera.height / std::tan(0.5 * camera.vfov_deg * kDegToRad))
{
  p_.validate();
}

void Detector::runs(int column)
{
  const int h = p_.height;
  const uint8_t* cls = classes_.data() + static_cast<size_t>(column) * static_cast<size_t>(h);
  // The column's runs of one object colour. A run of up to kMaxGap pixels of any class is noise:
  // it is skipped, and the runs of one colour on either side of it are one (a noisy pixel does not
  // cut an object in two).
  column_runs_.clear();
  int r = 0;
  while (r < h)
  {
    const uint8_t c = cls[r];
    int end = r + 1;
    while (end < h && cls[end] == c)
      ++end;
    const bool noise = end - r <= kMaxGap && !(r == 0 || end == h);
    if (!noise && c != kUnknown && c < kSky)
    {
      Run* last = column_runs_.empty() ? nullptr : &column_runs_.back();
      if (last && last->entry == c && r - last->bottom - 1 <= kMaxGap)
        last->bottom = end - 1;
      else
        column_runs_.push_back(Run{c, r, end - 1});
    }
    r = end;
  }
  for (const Run& run : column_runs_)
  {
    const int top = run.top, bottom = run.bottom, rows = bottom - top + 1;
    if (rows < kMinRows)
      continue;
    // What lies just below: anything but the floor hides the bottom of the object (two pixels of it,
    // so that one noisy pixel does not).
    const bool hidden = bottom + 1 < h && cls[bottom + 1] != kFloor && (bottom + 2 >= h || cls[bottom + 2] != kFloor);
    const int c = run.entry;
    Blob* joined = nullptr;
    for (const int k : open_)
    {
      Blob& b = blobs_[static_cast<size_t>(k)];
      if (b.entry != c || b.col1 != column - 1)
        continue;
      const int last_rows = b.last_bottom - b.last_top + 1;
      const bool overlap = top <= b.last_bottom && bottom >= b.last_top;
      // A jump in height is another object of the same colour at another distance.
      const bool same = std::abs(rows - last_rows) <= std::max(2, last_rows / 4);
      if (overlap && same)
      {
        joined = &b;
        break;
      }
    }
    if (joined)
    {
      joined->col1 = column;
      joined->top = std::min(joined->top, top);
      joined->bottom = std::max(joined->bottom, bottom);
      joined->last_top = top;
      joined->last_bottom = bottom;
      joined->area += rows;
      joined->bottom_hidden = joined->bottom_hidden || hidden;
      next_open_.push_back(static_cast<int>(joined - blobs_.data()));
    }
    else
    {
      next_open_.push_back(static_cast<int>(blobs_.size()));
      blobs_.push_back(Blob{c, column, column, top, bottom, top, bottom, rows, hidden});
    }
  }
}

Detection Detector::measure(const Blob& b, const Palette& palette) const
{
  const bool landmark = palette.isLandmark(b.entry);
  const double height = landmark ? p_.landmark_height : p_.object_height;
  const double radius = landmark ? p_.landmark_radius : p_.object_radius;
  const double horizon = 0.5 * p_.height;
  const bool cut_top = b.top == 0, cut_bottom = b.bottom == p_.height - 1;
  const double top = b.top, bottom = b.bottom + 1.0;  // edges
  double surface;                                     // depth of the front surface
  if (!cut_top && !cut_bottom && !b.bottom_hidden)
    surface = focal_ * height / (bottom - top);
  else if (!cut_bottom && !b.bottom_hidden && bottom > horizon)
    surface = focal_ * p_.mount_height / (bottom - horizon);
  else if (!cut_top && top < horizon)
    surface = focal_ * (height - p_.mount_height) / (horizon - top);
  else
  {
    // Cut at both ends: from the angle its width spans.
    const double half = 0.5 * (b.col1 - b.col0 + 1) * 180.0 / p_.width * kDegToRad;
    surface = radius / std::max(std::sin(half), 1e-3) - radius;
  }
  Detection d;
  d.entry = b.entry;
  d.distance = surface + radius;
  d.col0 = b.col0;
  d.col1 = b.col1;
  d.top = b.top;
  d.bottom = b.bottom;
  const double deg_per_col = 180.0 / p_.width;
  const double expected_half = std::asin(std::min(1.0, radius / d.distance)) / kDegToRad;
  const double left_edge = 180.0 - b.col0 * deg_per_col;         // bearing of the blob's left edge
  const double right_edge = 180.0 - (b.col1 + 1) * deg_per_col;  // and of its right edge
  if (b.col0 == 0 && b.col1 < p_.width - 1)
    d.bearing_deg = right_edge + expected_half;  // cut by the left side: completed from its width
  else if (b.col1 == p_.width - 1 && b.col0 > 0)
    d.bearing_deg = left_edge - expected_half;
  else
    d.bearing_deg = 0.5 * (left_edge + right_edge);
  d.confidence = std::min(1.0, (left_edge - right_edge) / (2.0 * expected_half));
  return d;
}

void Detector::detect(const cv::Mat& image, const Palette& palette, std::vector<Detection>& out)
{
  out.clear();
  if (image.rows != p_.height || image.cols != p_.width || image.type() != CV_8UC3)
    return;
  const int h = p_.height, w = p_.width;
  classes_.resize(static_cast<size_t>(h) * static_cast<size_t>(w));
  const uint8_t* lut = palette.lookupTable();
  for (int r = 0; r < h; ++r)
  {
    const uint8_t* px = image.ptr<uint8_t>(r);
    uint8_t* dst = classes_.data() + r;
    // Rows of a frame are long runs of one colour: the last pixel's class is kept. A pixel is read
    // as one 4-byte word (its 3 bytes and the next pixel's first), but for a row's last pixel.
    uint32_t last = 0xffffffff;
    uint8_t cls = kUnknown;
    auto classify = [&](uint32_t rgb)
    {
      if (rgb != last)
      {
        last = rgb;
        cls = lut[static_cast<size_t>((rgb & 0xf8) << 7 | (rgb & 0xf800) >> 6 | (rgb & 0xf80000) >> 19)];
      }
      return cls;
    };
    int c = 0;
    for (; c + 1 < w; ++c, px += 3, dst += h)
    {
      uint32_t word;
      std::memcpy(&word, px, sizeof(word));
      *dst = classify(word & 0xffffffu);  // little-endian: r in the low byte
    }
    *dst =
        classify(static_cast<uint32_t>(px[0]) | static_cast<uint32_t>(px[1]) << 8 | static_cast<uint32_t>(px[2]) << 16);
  }
  blobs_.clear();
  open_.clear();
  for (int c = 0; c < w; ++c)
  {
    // Only the blobs that reached the column before can grow into this one.
    next_open_.clear();
    runs(c);
    open_.swap(next_open_);
  }
  for (const Blob& b : blobs_)
  {
    if (b.entry > palette.size() || b.area < kMinArea || b.bottom - b.top + 1 < kMinRows ||
        b.col1 - b.col0 + 1 < kMinColumns)
      continue;  // a colour of no object of this world, or noise
    const Detection d = measure(b, palette);
    // Its centre outside the field of view, as the locator judges it: dropped. So is a sliver at
    // the image's side cut at both ends too: too near to say where its centre lies.
    const bool side = b.col0 == 0 || b.col1 == p_.width - 1;
    const bool ends = b.top == 0 && b.bottom == p_.height - 1;
    if (d.bearing_deg < 0.0 || d.bearing_deg > 180.0 || (side && ends))
      continue;
    out.push_back(d);
  }
  std::sort(out.begin(), out.end(),
            [](const Detection& a, const Detection& b)
            { return a.distance != b.distance ? a.distance < b.distance : a.col0 < b.col0; });
}

}  // namespace vision
}  // namespace lm_nav
