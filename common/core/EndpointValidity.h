#pragma once

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>

#include <optional>
#include <string>
#include <vector>

namespace rmpd {

/** Whether a state may start or end a plan: inside the space's bounds and valid by the
 * SpaceInformation's checker (collision-free, with the margin that checker keeps). The one place
 * that decides it, for the parallel runner, the project's planners and OMPL's behind
 * EndpointCheckedPlanner, so that every planner reports a bad start or goal the same way.
 *
 * Empty when the state is usable, else what is wrong with it, phrased to follow "start " or
 * "goal ": "is out of bounds: x = -5 is outside [0, 400]" (the coordinate that is out, for the
 * translation of R^n, SE(2) and SE(3) spaces), "has a rotation that is not a unit quaternion",
 * "is out of bounds" (other spaces), "is in collision". */
std::string endpointProblem(const ompl::base::SpaceInformation& si, const ompl::base::State* state);

inline bool isUsableEndpoint(const ompl::base::SpaceInformation& si, const ompl::base::State* state) {
  return endpointProblem(si, state).empty();
}

/** The first start state of `pdef` that isUsableEndpoint(), nullptr when none is. */
const ompl::base::State* firstUsableStart(const ompl::base::SpaceInformation& si,
                                          const ompl::base::ProblemDefinition& pdef);

/** When the goal of `pdef` is one state (GoalState) or a list (GoalStates): those of them that
 * isUsableEndpoint(), in the goal's order (empty when none is). Nothing for any other goal. */
std::optional<std::vector<const ompl::base::State*>> usableGoalStates(const ompl::base::SpaceInformation& si,
                                                                      const ompl::base::ProblemDefinition& pdef);

/** When the goal of `pdef` is one state (GoalState) or a list (GoalStates): the first of them that
 * isUsableEndpoint(), nullptr when none is. Nothing for any other goal, which a planner samples
 * (and OMPL's goal sampling keeps valid states only). */
std::optional<const ompl::base::State*> firstUsableGoalState(const ompl::base::SpaceInformation& si,
                                                             const ompl::base::ProblemDefinition& pdef);

/** False when the goal is listed states none of which is usable (firstUsableGoalState()). */
inline bool hasUsableGoal(const ompl::base::SpaceInformation& si, const ompl::base::ProblemDefinition& pdef) {
  const auto listed = firstUsableGoalState(si, pdef);
  return !listed || *listed != nullptr;
}

}  // namespace rmpd
