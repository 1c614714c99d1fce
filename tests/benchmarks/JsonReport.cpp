#include "tests/benchmarks/JsonReport.h"

#include <fstream>
#include <optional>
#include <stdexcept>

namespace rmpd::bench {

namespace {

Json orNull(const std::optional<double>& value) { return value ? Json(*value) : Json(nullptr); }

}  // namespace

Json makeJsonReport(const std::string& problem, unsigned runs, double timeLimit,
                         const std::vector<PlannerSummary>& planners) {
  Json report;
  report["problem"] = problem;
  report["runs"] = runs;
  report["time_limit"] = timeLimit;
  Json entries = Json::array();
  for (const auto& planner : planners) {
    Json entry;
    entry["name"] = planner.name;
    entry["runs"] = planner.runs;
    entry["solved"] = planner.solved;
    entry["time_median_s"] = orNull(planner.timeMedian);
    entry["time_mean_s"] = orNull(planner.timeMean);
    entry["time_slowest_s"] = orNull(planner.timeSlowest);
    entry["length_median"] = orNull(planner.lengthMedian);
    entry["qsmt_median"] = orNull(planner.qsmtMedian);
    entry["cc_median"] = orNull(planner.ccMedian);
    entry["cc_post_median"] = orNull(planner.postCcMedian);
    entry["cc_proof_median"] = orNull(planner.proofCcMedian);
    entry["clearance_min_median"] = orNull(planner.clearanceMedian);
    entry["paths_rechecked"] = planner.rechecked;
    entry["paths_failing_recheck"] = planner.recheckFailures;
    entry["replans"] = planner.replans;
    entry["repairs"] = planner.repairs;
    entry["detour_rounds"] = planner.detourRounds;
    entry["polished_runs"] = planner.polishedRuns;
    entries.push_back(std::move(entry));
  }
  report["planners"] = std::move(entries);
  return report;
}

void writeTextFile(const std::string& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error("cannot open '" + file + "' for writing");
  out << text;
  out.close();
  if (!out) throw std::runtime_error("error writing '" + file + "'");
}

}  // namespace rmpd::bench
