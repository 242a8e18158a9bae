#include <sstream>

#include "lm_nav/lab/trial.h"

namespace lm_nav
{
namespace core
{
std::string trialCsvHeader()
{
  return "kind,seed,scout_found,scout_steps,raw_points,packed_points,follower_steps,success,route_class,"
         "scout_homed,scout_home_steps,follower_homed,follower_home_steps";
}

std::string trialCsvRow(const TrialResult& r, const std::string& kind)
{
  std::ostringstream os;
  os << kind << ',' << r.seed << ',' << (r.scout_found ? 1 : 0) << ',' << r.scout_steps << ',' << r.raw_points << ','
     << r.packed_points << ',' << r.follower_steps << ',' << (r.success ? 1 : 0) << ',' << toString(r.route_class)
     << ',' << (r.scout_homed ? 1 : 0) << ',' << r.scout_home_steps << ',' << (r.follower_homed ? 1 : 0) << ','
     << r.follower_home_steps;
  return os.str();
}

}  // namespace core
}  // namespace lm_nav
