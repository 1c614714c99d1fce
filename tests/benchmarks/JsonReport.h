#pragma once

#include <string>
#include <vector>

#include "tests/benchmarks/Json.h"
#include "tests/benchmarks/PlannerSummary.h"

namespace rmpd::bench {

/** The --json report, exactly the keys the benchmark issue specifies:
 * {"problem": str, "runs": int, "time_limit": float, "planners": [{"name": str, "runs": int,
 *  "solved": int, "time_median_s": float|null, "time_mean_s": float|null, "length_median": float|null,
 *  "qsmt_median": float|null, "cc_median": float|null}]}
 * `problem` is the --problem argument as given, so the report names what to re-run. */
JsonValue makeJsonReport(const std::string& problem, unsigned runs, double timeLimit,
                         const std::vector<PlannerSummary>& planners);

/** Throws std::runtime_error naming the file when it cannot be written. */
void writeTextFile(const std::string& file, const std::string& text);

}  // namespace rmpd::bench
