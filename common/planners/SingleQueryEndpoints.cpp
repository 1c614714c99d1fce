#include "common/planners/SingleQueryEndpoints.h"

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/util/Console.h>

namespace ob = ompl::base;

namespace rmpd {

SingleQueryEndpoints SingleQueryEndpoints::take(ob::PlannerInputStates& pis, const ob::ProblemDefinitionPtr& pdef,
                                                const std::string& planner) {
  SingleQueryEndpoints endpoints;
  pis.restart();
  endpoints.start = pis.nextStart();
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
  endpoints.goal = pis.nextGoal();
  if (endpoints.goal == nullptr) {
    OMPL_ERROR("%s: no valid goal state (in collision or out of bounds)", planner.c_str());
    endpoints.failure = ob::PlannerStatus::INVALID_GOAL;
  }
  return endpoints;
}

}  // namespace rmpd
