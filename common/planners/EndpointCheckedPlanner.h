#pragma once

#include <ompl/base/Planner.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>

namespace rmpd {

/** One of OMPL's planners, unchanged except that solve() first reports a start (INVALID_START) or a
 * goal (INVALID_GOAL) that is in collision or out of bounds, in that order, as RMPD does.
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
    bool anyStart = false;
    for (unsigned i = 0; i < this->pdef_->getStartStateCount() && !anyStart; ++i)
      anyStart = isUsable(this->pdef_->getStartState(i));
    if (!anyStart) {
      OMPL_ERROR("%s: no valid start state (in collision or out of bounds)", this->getName().c_str());
      return ompl::base::PlannerStatus::INVALID_START;
    }
    const auto& goal = this->pdef_->getGoal();
    if (const auto* single = dynamic_cast<const ompl::base::GoalState*>(goal.get())) {
      if (!isUsable(single->getState())) return invalidGoal();
    } else if (const auto* several = dynamic_cast<const ompl::base::GoalStates*>(goal.get())) {
      bool any = false;
      for (std::size_t i = 0; i < several->getStateCount() && !any; ++i) any = isUsable(several->getState(i));
      if (!any) return invalidGoal();
    }
    return OmplPlanner::solve(ptc);
  }

 private:
  bool isUsable(const ompl::base::State* state) const {
    return this->si_->satisfiesBounds(state) && this->si_->isValid(state);
  }

  ompl::base::PlannerStatus invalidGoal() const {
    OMPL_ERROR("%s: no valid goal state (in collision or out of bounds)", this->getName().c_str());
    return ompl::base::PlannerStatus::INVALID_GOAL;
  }
};

}  // namespace rmpd
