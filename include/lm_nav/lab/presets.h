// Parameter presets: flat YAML files of trial parameters (config/presets/), applied over the
// defaults. The paper's preset lists every place where lm_nav deviates from the paper.
#ifndef LM_NAV_LAB_PRESETS_H
#define LM_NAV_LAB_PRESETS_H

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "lm_nav/core/trial_params.h"

namespace lm_nav
{
namespace lab
{
/// A parameter file's limits: bytes (refused unread beyond) and YAML nodes (a preset has about 60
/// keys).
constexpr int64_t kMaxParamFileBytes = 64 * 1024;
constexpr int64_t kMaxParamFileNodes = 4096;
/// The keys and values of a flat parameter file, in file order. Throws std::runtime_error
/// "<file>: ..." for an unreadable file, one beyond the limits, more than one YAML document, a
/// value that is not a scalar, a repeated key.
std::vector<std::pair<std::string, std::string>> loadParamFile(const std::string& path);
/// Applies a parameter file over `params` and validates; errors name the file and the field.
void applyParamFile(core::TrialParams& params, const std::string& path);
/// A preset by name (`<config_dir>/presets/<name>.yaml`) or, when `name` holds a '/' or ends in
/// .yaml, by path.
std::string presetPath(const std::string& name, const std::string& config_dir);
/// The preset names shipped in `<config_dir>/presets`, sorted.
std::vector<std::string> presetNames(const std::string& config_dir);

}  // namespace lab
}  // namespace lm_nav

#endif  // LM_NAV_LAB_PRESETS_H
