// A trial's figures between the lab's TrialResult and the TrialResult message, both ways: the
// simulator publishes them, the batch driver turns them back into the lab's rows for its CSVs.
#ifndef LM_NAV_ROS_TRIAL_RESULT_H
#define LM_NAV_ROS_TRIAL_RESULT_H

#include <string>
#include <vector>

#include "lm_nav/TrialResult.h"
#include "lm_nav/lab/trial.h"

namespace lm_nav
{
/// One follower's figures, named `robot` (spawned: it has an outcome).
FollowerResult toMsg(const lab::FollowerOutcome& o, const std::string& robot);
/// `followers` names the follower robots, one per r.followers entry; `csv` is filled as lm_trial
/// --csv writes the trial (no follower rows when a scout ran and found no route).
TrialResult toMsg(const lab::TrialResult& r, const std::vector<std::string>& followers, bool has_scout);
/// Every follower is taken as the route follower (the only kind the nodes run). Throws MessageError
/// for a route class that does not match the scout's steps.
lab::TrialResult fromMsg(const TrialResult& msg);
/// One named row per robot of msg.scouts and msg.followers, with a header: robot, role, the scout
/// it follows, whether it started, reached its goal, steps, its route's raw and packed points (a
/// scout's), route class, ticks lost, and its homing.
std::string robotsCsv(const TrialResult& msg);

}  // namespace lm_nav

#endif  // LM_NAV_ROS_TRIAL_RESULT_H
