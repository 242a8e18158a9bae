#include <sstream>

#include "lm_nav/lab/trial.h"

namespace lm_nav
{
namespace lab
{
using namespace core;

std::string trialCsvHeader()
{
  return "kind,seed,follower,scout_found,scout_steps,raw_points,packed_points,follower_steps,success,"
         "success_in_remaining,lost_ticks,route_class,scout_homed,scout_home_steps,follower_homed,follower_home_steps";
}

std::string trialCsvRows(const TrialResult& r, const std::string& kind, const std::string& extra)
{
  std::ostringstream os;
  auto row = [&](const FollowerOutcome* f)
  {
    os << kind << ',' << r.seed << ',' << (f ? toString(f->kind) : "") << ',' << (r.scout_found ? 1 : 0) << ','
       << r.scout_steps << ',' << r.raw_points << ',' << r.packed_points << ',' << (f ? f->steps : 0) << ','
       << (f && f->success ? 1 : 0) << ',' << (f && f->success_in_remaining ? 1 : 0) << ',' << (f ? f->lost_ticks : 0)
       << ',' << toString(r.route_class) << ',' << (r.scout_homed ? 1 : 0) << ',' << r.scout_home_steps << ','
       << (f && f->homed ? 1 : 0) << ',' << (f ? f->home_steps : 0) << extra << '\n';
  };
  if (r.followers.empty())
    row(nullptr);
  for (const FollowerOutcome& f : r.followers)
    row(&f);
  return os.str();
}

}  // namespace lab
}  // namespace lm_nav
