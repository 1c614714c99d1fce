#pragma once

#include <ompl/base/Planner.h>

#include <optional>
#include <string>

namespace rmpd {

/** The first valid start and goal of a single-query planner (RMPD, cRMPD, crmpd-rrt), or the status
 * that says why there is none: INVALID_START, UNRECOGNIZED_GOAL_TYPE (a goal that cannot be
 * sampled) or INVALID_GOAL, logged with the planner's name. Restarts `pis` first, so that a second
 * solve() sees the same start and goal again. The states belong to `pis` and the problem definition. */
struct SingleQueryEndpoints {
  const ompl::base::State* start = nullptr;
  const ompl::base::State* goal = nullptr;
  std::optional<ompl::base::PlannerStatus::StatusType> failure;

  static SingleQueryEndpoints take(ompl::base::PlannerInputStates& pis, const ompl::base::ProblemDefinitionPtr& pdef,
                                   const std::string& planner);
};

}  // namespace rmpd
