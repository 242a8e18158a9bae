// report.md: the batch's results as one readable page, every figure beside its baselines on the
// same seeds and beside the paper's.
#ifndef LM_NAV_LAB_REPORT_MD_H
#define LM_NAV_LAB_REPORT_MD_H

#include <string>
#include <vector>

#include "lm_nav/lab/studies.h"

namespace lm_nav
{
namespace lab
{
struct ReportInputs
{
  const ExperimentParams* params = nullptr;
  const std::vector<TrialRow>* rows = nullptr;
  const std::vector<PaperRow>* paper = nullptr;
  std::string preset;                                  ///< the preset's name, empty for none
  const std::vector<Deviation>* deviations = nullptr;  ///< may be null
  const std::vector<Deviation>* ablation = nullptr;    ///< may be null (runAblation)
  /// Per sweep: its key, its points, and the picture's file name.
  struct Sweep
  {
    std::string key;
    std::vector<SweepPoint> points;
    std::string png;
  };
  std::vector<Sweep> sweeps;
  /// Example pictures: outcome name and file name.
  std::vector<std::pair<std::string, std::string>> pictures;
};

std::string reportMarkdown(const ReportInputs& in);

}  // namespace lab
}  // namespace lm_nav

#endif  // LM_NAV_LAB_REPORT_MD_H
