#pragma once

#include <ompl/base/Planner.h>

#include "common/core/EndpointValidity.h"

namespace rmpd {

/** One of OMPL's planners, unchanged except that solve() first reports a start (INVALID_START) or a
 * goal (INVALID_GOAL) that is not usable (EndpointValidity), in that order, as RMPD does.
 *
 * Why: OMPL's RRT and RRT* never validate a GoalState; they sample it as a goal bias and run until the
 * time limit, reporting TIMEOUT. Every planner the project offers must give a request with an invalid
 * goal the same status promptly (PRM and RRT-Connect already do). Costs one validity check per goal
 * and start state per solve(). Everything else — parameters, name, planner data — is the OMPL planner's. */
template <typename OmplPlanner>
class EndpointCheckedPlanner : public OmplPlanner {
 public:
  using OmplPlanner::OmplPlanner;

  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override {
    this->checkValidity();
    if (firstUsableStart(*this->si_, *this->pdef_) == nullptr) {
      OMPL_ERROR("%s: no valid start state (in collision or out of bounds)", this->getName().c_str());
      return ompl::base::PlannerStatus::INVALID_START;
    }
    if (!hasUsableGoal(*this->si_, *this->pdef_)) {
      OMPL_ERROR("%s: no valid goal state (in collision or out of bounds)", this->getName().c_str());
      return ompl::base::PlannerStatus::INVALID_GOAL;
    }
    return OmplPlanner::solve(ptc);
  }
};

}  // namespace rmpd
