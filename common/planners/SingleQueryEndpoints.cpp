#include "common/planners/SingleQueryEndpoints.h"

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/util/Console.h>

#include "common/core/EndpointValidity.h"

namespace ob = ompl::base;

namespace rmpd {

SingleQueryEndpoints SingleQueryEndpoints::take(const ob::SpaceInformation& si, ob::PlannerInputStates& pis,
                                                const ob::ProblemDefinitionPtr& pdef, const std::string& planner) {
  SingleQueryEndpoints endpoints;
  pis.restart();
  endpoints.start = firstUsableStart(si, *pdef);
  if (endpoints.start == nullptr) {
    OMPL_ERROR("%s: no valid start state (in collision or out of bounds)", planner.c_str());
    endpoints.failure = ob::PlannerStatus::INVALID_START;
    return endpoints;
  }
  if (dynamic_cast<const ob::GoalSampleableRegion*>(pdef->getGoal().get()) == nullptr) {
    OMPL_ERROR("%s: the goal cannot be sampled: this planner plans to one goal state", planner.c_str());
    endpoints.failure = ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
    return endpoints;
  }
  // A goal state (or list) is judged here; other regions are sampled, and OMPL keeps valid samples.
  const auto listed = usableGoalStates(si, *pdef);
  if (listed)
    endpoints.goals = *listed;
  else if (const ob::State* sampled = pis.nextGoal())
    endpoints.goals = {sampled};
  if (endpoints.goals.empty()) {
    OMPL_ERROR("%s: no valid goal state (in collision or out of bounds)", planner.c_str());
    endpoints.failure = ob::PlannerStatus::INVALID_GOAL;
  }
  return endpoints;
}

}  // namespace rmpd
