#pragma once

#include <ompl/base/PlannerStatus.h>
#include <ompl/base/PlannerTerminationCondition.h>

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/core/Problem.h"
#include "common/tools/Objective.h"
#include "common/tools/PlanEvent.h"

namespace rmpd {

struct PlanOptions {
  std::string planner;  ///< a name from plannerNames(); empty = defaultPlannerName()
  unsigned instances = 1;
  double timeLimit = 5.0;  ///< seconds, end to end: planning and post-processing
  Objective objective = Objective::LENGTH;
  /// The instances race: once the first has a post-processed path, after t seconds, the others that
  /// are post-processing a path have until (1 + raceGrace) * t to finish it (never past the budget),
  /// then the best finished path wins and the rest stop. The others still planning stop at once (one
  /// that has no path yet when another is done rarely has a finished one within the grace), and so
  /// does one whose shortcut path is already longer than a finished one (by the LENGTH objective:
  /// smoothing, what is left, hardly changes the length). Their cores, and the finished instances',
  /// polish the leading path instead for the rest of the grace: each post-processes it once more with
  /// seeds of its own (PathPostProcessor::improve()), pass after pass while the grace left holds half
  /// the time the improvement that made the leading path took, until a pass gains under 1 %; a better
  /// polish leads in its turn. So more instances mean a sooner answer (the fastest of N) that several
  /// improve. 0: the first path wins; infinity: every instance finishes (and none polishes), and the
  /// result is reproducible from the seed (with a finite grace, which instances finish depends on
  /// timing). One instance does not race.
  double raceGrace = 0.1;
  std::uint64_t seed = 0;
  bool postProcess = true;
  /// Robot padding every instance's planning and post-processing keep (CountingValidityChecker).
  double clearanceMargin = 0.0;
  std::map<std::string, std::string> params;  ///< planner parameters (OMPL ParamSet keys)
  /// Told what each instance does as it happens, with each new best proved path (PlanEvent); empty =
  /// nobody listens, and nothing is prepared for it.
  PlanObserver observer;
};

/** What one instance did: its seed and status, and its post-processed path when it solved. */
struct InstanceOutcome {
  std::uint64_t seed = 0;  ///< the instance's seed: its SpaceInformation's (samplers) and planner's
  ompl::base::PlannerStatus::StatusType status = ompl::base::PlannerStatus::UNKNOWN;  ///< the planner's
  std::string message;
  bool solved = false;  ///< its planner's exact solution passed the validity check
  /// The instance whose path this one's path polished (PlanOptions::raceGrace), -1 when it is its own
  int polishedFrom = -1;
  std::string stage;  ///< the post-processing stage kept (PathPostProcessor), "raw" without it
  /// OMPL matrix format: its own post-processed path, or the path it polished better; empty without either
  std::vector<std::vector<double>> path;
  double length = 0.0;
  double qsmt = 0.0;
  std::uint64_t collisionChecks = 0;       ///< planning and post-processing
  std::uint64_t postProcessingChecks = 0;  ///< the part of collisionChecks spent post-processing
  double time = 0.0;                       ///< wall time of this instance, seconds
  bool stoppedByRace = false;              ///< stopped when the race's grace ran out
  unsigned replans = 0;  ///< paths post-processing could not prove, planned anew (planUntilProved())
};

struct PlanOutcome {
  ompl::base::PlannerStatus::StatusType status = ompl::base::PlannerStatus::UNKNOWN;
  std::string message;
  std::vector<std::vector<double>> path;  ///< OMPL matrix format, empty unless solved
  double length = 0.0;
  double qsmt = 0.0;
  /// The path's minimum clearance (pathClearance()); empty when unsolved or the scene has no distances.
  std::optional<double> clearance;
  std::uint64_t collisionChecks = 0;       ///< all instances, planning and post-processing
  std::uint64_t postProcessingChecks = 0;  ///< the part of collisionChecks spent post-processing
  double planningTime = 0.0;  ///< wall time of the planners: the call but for measuring the clearance
  unsigned instancesRun = 0;
  /// Instances that ended with a proved path: their own, or the leading one they polished better
  unsigned instancesSolved = 0;
  int bestInstance = -1;  ///< index into instanceOutcomes of the path returned, -1 if none
  std::vector<InstanceOutcome> instanceOutcomes;  ///< one per instance run, in instance order
};

/** Runs `options.instances` independent instances of one planner on as many threads over the
 * problem's shared read-only scene. Each instance has its own SpaceInformation, seed (derived from
 * options.seed and its index), RNG and collision-check counter. Keeps the best post-processed exact
 * solution by the objective. `cancel` (e.g. a client's Cancel) stops every instance; it is evaluated
 * from every instance's thread, so it must be thread safe.
 *
 * Status: EXACT_SOLUTION; INVALID_START / INVALID_GOAL; TIMEOUT when the budget ran out with no
 * solution; ABORT when cancelled before any instance had a solution (a solution found before the
 * cancel is still returned, with EXACT_SOLUTION); CRASH when a planner threw (message says what). Bad
 * options (unknown planner, zero instances, bad parameter) throw std::invalid_argument naming the
 * problem. */
PlanOutcome planParallel(
    const Problem& problem, const Query& query, const PlanOptions& options,
    const ompl::base::PlannerTerminationCondition& cancel = ompl::base::plannerNonTerminatingCondition());

}  // namespace rmpd
