#pragma once

#include <ompl/base/Planner.h>

#include <optional>
#include <string>
#include <vector>

namespace rmpd {

/** The first usable start and the usable goals of a single-query planner (RMPD, cRMPD, crmpd-rrt),
 * usable as EndpointValidity decides it, or the status that says why there is none: INVALID_START,
 * UNRECOGNIZED_GOAL_TYPE (a goal that cannot be sampled) or INVALID_GOAL, logged with the planner's
 * name. Restarts `pis` first, so that a second solve() sees the same goal again. The states belong
 * to the problem definition and `pis`. */
struct SingleQueryEndpoints {
  const ompl::base::State* start = nullptr;
  /// Every usable goal state when the goal lists states, in the goal's order; one sample for a region
  /// that is sampled. Empty only on failure. Planners that can grow from several take them all.
  std::vector<const ompl::base::State*> goals;
  std::optional<ompl::base::PlannerStatus::StatusType> failure;

  /// The first usable goal state: the one a planner with a single goal plans to.
  const ompl::base::State* goal() const { return goals.empty() ? nullptr : goals.front(); }

  static SingleQueryEndpoints take(const ompl::base::SpaceInformation& si, ompl::base::PlannerInputStates& pis,
                                   const ompl::base::ProblemDefinitionPtr& pdef, const std::string& planner);
};

}  // namespace rmpd
