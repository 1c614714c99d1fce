#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "tests/benchmarks/PlannerSummary.h"

namespace rmpd::bench {

/** The paper's table (Tables 1-3): Time, Length, q_smt and #CC each normalised against the best
 * performer of its column (the best reads 1.00 and carries a '*'), the success rate in percent, and
 * beside them the raw medians (time over every run, an unsolved one at the limit; the path's metrics
 * over solved runs), where the time went (the median time to the planner's first solution and of
 * post-processing), the slowest run, the checks post-processing made, and the median of each path's
 * minimum clearance. A metric without a value shows '-'. A q_smt of rounding size (a straight line's) is
 * normalised as 0: every planner with a straight path reads 1.00*, every other inf. */
void printResultTable(std::ostream& out, const std::string& title, const std::vector<PlannerSummary>& planners);

}  // namespace rmpd::bench
