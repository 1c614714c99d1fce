#pragma once

#include <ompl/base/PlannerStatus.h>
#include <ompl/base/PlannerTerminationCondition.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "common/core/Problem.h"

namespace rmpd {

enum class Objective { LENGTH, SMOOTHNESS };

struct PlanOptions {
  std::string planner;  ///< a name from plannerNames(); empty = defaultPlannerName()
  unsigned instances = 1;
  double timeLimit = 5.0;  ///< seconds, end to end: planning and post-processing
  Objective objective = Objective::LENGTH;
  bool firstSolutionWins = false;  ///< stop the other instances at the first post-processed solution
  std::uint64_t seed = 0;
  bool postProcess = true;
  std::map<std::string, std::string> params;  ///< planner parameters (OMPL ParamSet keys)
};

struct PlanOutcome {
  ompl::base::PlannerStatus::StatusType status = ompl::base::PlannerStatus::UNKNOWN;
  std::string message;
  std::vector<std::vector<double>> path;  ///< OMPL matrix format, empty unless solved
  double length = 0.0;
  double qsmt = 0.0;
  std::uint64_t collisionChecks = 0;  ///< all instances, planning and post-processing
  double planningTime = 0.0;          ///< wall time of the whole call, seconds
  unsigned instancesRun = 0;
  unsigned instancesSolved = 0;
};

/** Runs `options.instances` independent instances of one planner on as many threads over the
 * problem's shared read-only scene. Each instance has its own SpaceInformation, seed (derived from
 * options.seed and its index), RNG and collision-check counter. Keeps the best post-processed exact
 * solution by the objective. `cancel` (e.g. a client's Cancel) stops every instance.
 *
 * Status: EXACT_SOLUTION; INVALID_START / INVALID_GOAL; TIMEOUT when the budget ran out with no
 * solution; ABORT when cancelled; CRASH when a planner threw (message says what). Bad options (unknown
 * planner, zero instances, bad parameter) throw std::invalid_argument naming the problem. */
PlanOutcome planParallel(const Problem& problem, const Query& query, const PlanOptions& options,
                         const ompl::base::PlannerTerminationCondition& cancel =
                             ompl::base::plannerNonTerminatingCondition());

}  // namespace rmpd
