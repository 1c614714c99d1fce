#pragma once

#include <exception>
#include <optional>

#include "common/core/Query.h"
#include "common/tools/ParallelPlanner.h"
#include "common/tools/PlanEvent.h"
#include "idl/Messages.h"
#include "idl/RequestFailure.h"

namespace rmpd {

/** The planner's verdict as a wire status: EXACT_SOLUTION -> SOLVED, TIMEOUT -> TIMEOUT,
 * INVALID_START/GOAL -> same, ABORT (the cancel condition fired) -> CANCELLED, APPROXIMATE_SOLUTION
 * and UNKNOWN (no instance found a solution before giving up) -> NO_SOLUTION, CRASH and
 * anything else -> SERVER_ERROR. The message is the outcome's own when it has one. */
StatusReport statusOf(const PlanOutcome& outcome);

/** The request's planner, instances, budget, objective, seed and post-processing as core options.
 * Server policy (defaults for 0/empty, limits, the remaining budget) is the server's to apply. */
PlanOptions planOptionsOf(const msg::PlanRequest& request);

/** The request's start and goal, or `defaultQuery` when both are empty. Throws BadRequest when only
 * one is given, or neither and there is no default query. */
Query queryOf(const msg::PlanRequest& request, const std::optional<Query>& defaultQuery);

/** A result for `request` carrying `report` and no path (key fields copied from the request). */
msg::PlanResult resultOf(const msg::PlanRequest& request, const StatusReport& report);

/** A result for `request` from the planner's outcome: status via statusOf(outcome), path and metrics. */
msg::PlanResult resultOf(const msg::PlanRequest& request, const PlanOutcome& outcome);

/** The feedback sample for one planner event of `request`; `elapsed` is the event's time since the
 * server received the request, `sequence` its number (1, 2, ...). */
msg::PlanFeedback feedbackOf(const msg::PlanRequest& request, const PlanEvent& event, double elapsed,
                             std::uint64_t sequence);

}  // namespace rmpd
