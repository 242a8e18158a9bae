#include "lm_nav/lab/perception.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <sstream>
#include <utility>

namespace lm_nav
{
namespace lab
{
using namespace core;

namespace
{
const char* const kBandNames[vision::PerceptionStats::kBands] = {"0-5", "5-10", "10-15", "15-20"};

double share(long part, long whole)
{
  return whole > 0 ? 100.0 * static_cast<double>(part) / static_cast<double>(whole) : 0.0;
}

std::string pct(long part, long whole)
{
  return whole > 0 ? formatNumber("%.1f", share(part, whole)) : "-";
}

/// Success through the camera minus success with the truth, paired on the seeds where both scouts
/// found the target (the camera's scout walks by its own sensing, so the routes may differ).
Estimate pairedSuccess(const CameraComparison& c)
{
  std::map<std::pair<std::string, uint64_t>, int> truth;
  for (const TrialRow& r : c.truth)
  {
    if (r.result.scout_found && !r.result.followers.empty())
      truth[{r.kind.name(), r.result.seed}] = r.result.followers[0].success ? 1 : 0;
  }
  std::vector<double> diffs;
  for (const TrialRow& r : c.camera)
  {
    const auto it = truth.find({r.kind.name(), r.result.seed});
    if (it != truth.end() && r.result.scout_found && !r.result.followers.empty())
      diffs.push_back(100.0 * ((r.result.followers[0].success ? 1 : 0) - it->second));
  }
  Estimate e;
  e.n = diffs.size();
  if (diffs.empty())
    return e;
  for (double d : diffs)
    e.mean += d;
  e.mean /= static_cast<double>(diffs.size());
  double ss = 0;
  for (double d : diffs)
    ss += (d - e.mean) * (d - e.mean);
  if (diffs.size() > 1)
    e.ci95 = 1.96 * std::sqrt(ss / static_cast<double>(diffs.size() - 1) / static_cast<double>(diffs.size()));
  return e;
}

GroupStats all(const std::vector<TrialRow>& rows)
{
  return summarise(selectRows(rows, nullptr, nullptr), FollowerKind::Route);
}

/// The figures of one comparison, by name, in report order.
std::vector<std::pair<std::string, std::string>> figures(const CameraComparison& c)
{
  const vision::PerceptionStats& s = c.stats;
  std::vector<std::pair<std::string, std::string>> f;
  f.emplace_back("frames", std::to_string(s.frames));
  for (int b = 0; b < vision::PerceptionStats::kBands; ++b)
    f.emplace_back(std::string("recall_clear_") + kBandNames[b],
                   pct(s.found_clear[static_cast<size_t>(b)], s.truth_clear[static_cast<size_t>(b)]));
  for (int b = 0; b < vision::PerceptionStats::kBands; ++b)
    f.emplace_back(std::string("recall_hidden_") + kBandNames[b],
                   pct(s.found_hidden[static_cast<size_t>(b)], s.truth_hidden[static_cast<size_t>(b)]));
  f.emplace_back("precision", pct(s.true_positive + s.seen_past_truth, s.detections));
  f.emplace_back("confused", std::to_string(s.confused));
  f.emplace_back("band_differs", pct(s.true_positive - s.band_agree, s.true_positive));
  const double median = s.distanceErrorQuantile(0.5), p95 = s.distanceErrorQuantile(0.95);
  f.emplace_back("distance_error_median", median < 0 ? "-" : formatNumber("%.1f", 100.0 * median));
  f.emplace_back("distance_error_p95", p95 < 0 ? "-" : formatNumber("%.1f", 100.0 * p95));
  f.emplace_back("objects_recall", pct(s.objects_found, s.objects_truth));
  const GroupStats t = all(c.truth), k = all(c.camera);
  const Estimate d = pairedSuccess(c);
  f.emplace_back("success_truth", successText(t));
  f.emplace_back("success_camera", successText(k));
  f.emplace_back("success_change", formatNumber("%+.1f", d.mean) + " +- " + formatNumber("%.1f", d.ci95));
  f.emplace_back("steps_truth", formatNumber("%.0f", t.step_change_pct.mean));
  f.emplace_back("steps_camera", formatNumber("%.0f", k.step_change_pct.mean));
  f.emplace_back("packed_truth", formatNumber("%.1f", t.packed_pct.mean));
  f.emplace_back("packed_camera", formatNumber("%.1f", k.packed_pct.mean));
  f.emplace_back("homing_truth", pct(static_cast<long>(t.scout_homed + t.follower_homed),
                                     static_cast<long>(t.homing_trials + t.follower_homing_trials)));
  f.emplace_back("homing_camera", pct(static_cast<long>(k.scout_homed + k.follower_homed),
                                      static_cast<long>(k.homing_trials + k.follower_homing_trials)));
  return f;
}
}  // namespace

CameraComparison compareCamera(const ExperimentParams& params, const std::string& label,
                               const std::function<void(size_t, size_t)>& progress)
{
  CameraComparison c;
  c.label = label;
  ExperimentParams truth = params;
  truth.followers = {FollowerKind::Route};
  truth.trial.sim.sensing = Sensing::Truth;
  truth.trial.sim.locator = nullptr;
  c.truth = runExperiment(truth, progress);
  ExperimentParams camera = truth;
  camera.trial.sim.sensing = Sensing::Camera;
  auto stats = std::make_shared<vision::PerceptionStats>();
  stats->distance_error.assign(200, 0);
  camera.trial.sim.locator = vision::cameraLocator(camera.trial.sim.camera, camera.trial.sim.sensors, stats);
  c.camera = runExperiment(camera, progress);
  c.stats = *stats;
  return c;
}

std::string perceptionReport(const std::vector<CameraComparison>& runs, bool markdown)
{
  std::ostringstream os;
  if (runs.empty())
    return "";
  // One row: a markdown table's, or a text table's of fixed widths.
  auto row = [&os, markdown](const std::string& first, const std::vector<std::string>& cells)
  {
    char field[64];
    std::snprintf(field, sizeof(field), markdown ? "| %s |" : "%-24s", first.c_str());
    os << field;
    for (const std::string& c : cells)
    {
      std::snprintf(field, sizeof(field), markdown ? " %s |" : " %18s", c.c_str());
      os << field;
    }
    os << "\n";
  };
  std::vector<std::string> labels;
  std::vector<std::vector<std::pair<std::string, std::string>>> all_figures;
  for (const CameraComparison& c : runs)
  {
    labels.push_back(c.label);
    all_figures.push_back(figures(c));
  }
  row("figure", labels);
  if (markdown)
  {
    os << "|---|";
    for (size_t k = 0; k < runs.size(); ++k)
      os << "---:|";
    os << "\n";
  }
  for (size_t i = 0; i < all_figures.front().size(); ++i)
  {
    std::vector<std::string> cells;
    for (const auto& f : all_figures)
      cells.push_back(f[i].second);
    row(all_figures.front()[i].first, cells);
  }
  // The colour confusions of every setting, most frequent first.
  for (const CameraComparison& c : runs)
  {
    if (c.stats.confusions.empty())
      continue;
    auto list = c.stats.confusions;
    std::sort(list.begin(), list.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
    os << (markdown ? "\nColour confusions, " : "\ncolour confusions, ") << c.label << " (truth -> seen: frames):";
    for (size_t k = 0; k < list.size() && k < 10; ++k)
      os << " " << list[k].first.first << " -> " << list[k].first.second << ": " << list[k].second << ";";
    os << "\n";
  }
  return os.str();
}

std::string perceptionCsv(const std::vector<CameraComparison>& runs)
{
  std::ostringstream os;
  if (runs.empty())
    return "";
  os << "setting";
  for (const auto& f : figures(runs.front()))
    os << "," << f.first;
  os << "\n";
  for (const CameraComparison& c : runs)
  {
    os << "\"" << c.label << "\"";
    for (const auto& f : figures(c))
      os << ",\"" << f.second << "\"";
    os << "\n";
  }
  return os.str();
}

}  // namespace lab
}  // namespace lm_nav
