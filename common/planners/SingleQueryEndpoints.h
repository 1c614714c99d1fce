#pragma once

#include <ompl/base/Planner.h>

#include <optional>
#include <string>
#include <vector>

namespace rmpd {

/** The first usable start and goal of a single-query planner (RMPD, cRMPD, crmpd-rrt), usable as
 * EndpointValidity decides it, or the status that says why there is none: INVALID_START,
 * UNRECOGNIZED_GOAL_TYPE (a goal that cannot be sampled) or INVALID_GOAL, logged with the planner's
 * name. Restarts `pis` first, so that a second solve() sees the same goal again. The states belong
 * to the problem definition and `pis`. */
struct SingleQueryEndpoints {
  const ompl::base::State* start = nullptr;
  const ompl::base::State* goal = nullptr;
  /// Every usable goal state when the goal lists states (goal first, then the rest in the goal's
  /// order); just `goal` for a region that is sampled. For planners that can grow from several.
  std::vector<const ompl::base::State*> goals;
  std::optional<ompl::base::PlannerStatus::StatusType> failure;

  static SingleQueryEndpoints take(const ompl::base::SpaceInformation& si, ompl::base::PlannerInputStates& pis,
                                   const ompl::base::ProblemDefinitionPtr& pdef, const std::string& planner);
};

}  // namespace rmpd
