#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "tests/benchmarks/PlannerSummary.h"

namespace rmpd::bench {

/** The paper's table (Tables 1-3): Time, Length, q_smt and #CC each normalised against the best
 * performer of its column (the best reads 1.00 and carries a '*'), the success rate in percent, and
 * beside them the raw medians over solved runs, and where the time went (the median time to the
 * planner's first solution and of post-processing). A planner without a solved run shows '-'. */
void printResultTable(std::ostream& out, const std::string& title, const std::vector<PlannerSummary>& planners);

}  // namespace rmpd::bench
