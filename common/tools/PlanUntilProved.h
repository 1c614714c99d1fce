#pragma once

#include <ompl/base/Planner.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/geometric/PathGeometric.h>

#include <functional>
#include <optional>

#include "common/tools/PathPostProcessor.h"

namespace rmpd {

/** What planUntilProved() ended with. */
struct ProvedPlan {
  /// The last solve()'s status: after an unproved path, that of the attempt to plan anew.
  ompl::base::PlannerStatus status = ompl::base::PlannerStatus::UNKNOWN;
  /// The post-processing of the last exact solution, empty when the planner found none; when the
  /// attempt to plan anew found none either, the unproved path's, which says why there is no path.
  std::optional<PathPostProcessor::Result> processed;
  /// Exact solutions planned anew because post-processing could not prove them ("unproved").
  unsigned replans = 0;
};

/** Post-processes (or only proves) one raw path: PathPostProcessor::process() or certify(), with
 * whatever the caller measures around it. */
using RawPathProcessing = std::function<PathPostProcessor::Result(const ompl::geometric::PathGeometric& raw)>;

/** Solves, then hands the exact solution to `process`; when that cannot prove the path (a motion that
 * the planning resolution's samples pass but that clips a wall between them, and that no detour
 * replaces), the planner plans again from scratch until `planPtc` fires. A user sent no path back
 * would ask again; the time left is better spent on that than returned unused. Paths the planner's
 * own check rejects ("invalid") and proofs cut short ("stopped") are final: planning again would hide
 * a planner's fault, or has no time left.
 *
 * The planner must have been set up with `pdef`. A planner that throws ends the call with the exception. */
ProvedPlan planUntilProved(ompl::base::Planner& planner, ompl::base::ProblemDefinition& pdef,
                           const ompl::base::PlannerTerminationCondition& planPtc,
                           const RawPathProcessing& process);

}  // namespace rmpd
