#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/benchmarks/PlannerSummary.h"

namespace rmpd::bench {

/** The --json report (nlohmann's ordered_json, so that its keys come in this order; reals are written
 * with a point, so that readers such as Python's json module type "30.0" as a float):
 * {"problem": str, "runs": int, "time_limit": float, "planners": [{"name": str, "runs": int,
 *  "solved": int, "time_median_s", "time_mean_s", "time_slowest_s", "length_median", "qsmt_median",
 *  "cc_median", "cc_post_median", "cc_proof_median", "clearance_min_median": float|null,
 *  "paths_rechecked": int, "paths_failing_recheck": int, "replans", "repairs", "detour_rounds",
 *  "polished_runs": int}]}
 * `problem` is the --problem argument as given, so the report names what to re-run. */
using Json = nlohmann::ordered_json;
Json makeJsonReport(const std::string& problem, unsigned runs, double timeLimit,
                         const std::vector<PlannerSummary>& planners);

/** Throws std::runtime_error naming the file when it cannot be written. */
void writeTextFile(const std::string& file, const std::string& text);

}  // namespace rmpd::bench
