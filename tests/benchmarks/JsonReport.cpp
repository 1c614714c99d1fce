#include "tests/benchmarks/JsonReport.h"

#include <fstream>
#include <optional>
#include <stdexcept>

namespace rmpd::bench {

namespace {

JsonValue orNull(const std::optional<double>& value) { return value ? JsonValue(*value) : JsonValue(nullptr); }

}  // namespace

JsonValue makeJsonReport(const std::string& problem, unsigned runs, double timeLimit,
                         const std::vector<PlannerSummary>& planners) {
  JsonValue report;
  report.set("problem", problem);
  report.set("runs", runs);
  report.set("time_limit", timeLimit);
  JsonValue::Array entries;
  for (const auto& planner : planners) {
    JsonValue entry;
    entry.set("name", planner.name);
    entry.set("runs", planner.runs);
    entry.set("solved", planner.solved);
    entry.set("time_median_s", orNull(planner.timeMedian));
    entry.set("time_mean_s", orNull(planner.timeMean));
    entry.set("time_slowest_s", orNull(planner.timeSlowest));
    entry.set("length_median", orNull(planner.lengthMedian));
    entry.set("qsmt_median", orNull(planner.qsmtMedian));
    entry.set("cc_median", orNull(planner.ccMedian));
    entry.set("cc_post_median", orNull(planner.postCcMedian));
    entry.set("cc_proof_median", orNull(planner.proofCcMedian));
    entry.set("clearance_min_median", orNull(planner.clearanceMedian));
    entry.set("paths_rechecked", planner.rechecked);
    entry.set("paths_failing_recheck", planner.recheckFailures);
    entries.push_back(std::move(entry));
  }
  report.set("planners", std::move(entries));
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
