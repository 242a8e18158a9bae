// Where the tools find the package's config directory at run time, so that the same binaries work
// in the devel space, in an install space and from any working directory.
#ifndef LM_NAV_TOOLS_CONFIG_DIR_H
#define LM_NAV_TOOLS_CONFIG_DIR_H

#include <string>

namespace lm_nav
{
namespace tools
{
/// $LM_NAV_CONFIG_DIR when it is set; else share/lm_nav/config beside the executable's lib/lm_nav
/// (both the devel and the install space have that layout). Throws std::runtime_error naming what
/// it tried when there is none.
std::string configDir();
}  // namespace tools
}  // namespace lm_nav

#endif  // LM_NAV_TOOLS_CONFIG_DIR_H
