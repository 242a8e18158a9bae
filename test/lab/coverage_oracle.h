// The coverage oracle both generator tests use: independent of the generator's own bookkeeping,
// every free cell against every landmark, walking each line with lineOfSight().
#ifndef LM_NAV_TEST_CORE_COVERAGE_ORACLE_H
#define LM_NAV_TEST_CORE_COVERAGE_ORACLE_H

#include <cmath>
#include <vector>

#include "lm_nav/core/sensors.h"
#include "lm_nav/core/world.h"

namespace lm_nav
{
namespace test
{
/// Free cells that see no landmark within `range` (in line of sight when `occlusion`).
inline std::vector<core::Cell> bruteForceUncovered(const core::World& w, double range, bool occlusion = true)
{
  std::vector<core::Cell> out;
  for (int y = 0; y < w.height(); ++y)
  {
    for (int x = 0; x < w.width(); ++x)
    {
      const core::Cell c{x, y};
      if (!w.isFree(c))
        continue;
      bool seen = false;
      for (const auto& lm : w.landmarks())
      {
        double dx, dy;
        w.displacement(x + 0.5, y + 0.5, lm.cell.x + 0.5, lm.cell.y + 0.5, dx, dy);
        seen = std::hypot(dx, dy) <= range &&
               (!occlusion || core::lineOfSight(w, x + 0.5, y + 0.5, lm.cell.x + 0.5, lm.cell.y + 0.5));
        if (seen)
          break;
      }
      if (!seen)
        out.push_back(c);
    }
  }
  return out;
}

}  // namespace test
}  // namespace lm_nav

#endif  // LM_NAV_TEST_CORE_COVERAGE_ORACLE_H
