#include "tests/benchmarks/PlannerSummary.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace rmpd::bench {

std::optional<double> median(std::vector<double> values) {
  if (values.empty()) return std::nullopt;
  std::sort(values.begin(), values.end());
  return quantileSorted(values, 0.5);
}

std::optional<double> mean(const std::vector<double>& values) {
  if (values.empty()) return std::nullopt;
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

double quantileSorted(const std::vector<double>& sorted, double q) {
  const double position = q * static_cast<double>(sorted.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  const double fraction = position - static_cast<double>(below);
  return sorted[below] + fraction * (sorted[above] - sorted[below]);
}

PlannerSummary summarize(const PlannerRuns& planner) {
  PlannerSummary summary;
  summary.name = planner.name;
  summary.runs = static_cast<unsigned>(planner.runs.size());
  std::vector<double> times, lengths, qsmts, checks, postChecks, proofChecks, clearances, firstSolutions, postProcessing;
  for (const auto& run : planner.runs) {
    // The paper's protocol: an unsolved run counts at the time limit (BenchmarkRunner::run sets it).
    times.push_back(run.time);
    summary.replans += run.replans;
    summary.repairs += run.repairs;
    summary.detourRounds += run.detourRounds;
    if (!run.solved) continue;
    ++summary.solved;
    if (run.polished) ++summary.polishedRuns;
    if (std::isfinite(run.firstSolutionTime)) firstSolutions.push_back(run.firstSolutionTime);
    if (std::isfinite(run.postProcessingTime)) postProcessing.push_back(run.postProcessingTime);
    if (std::isfinite(run.clearance)) clearances.push_back(run.clearance);
    postChecks.push_back(static_cast<double>(run.postProcessingChecks));
    if (run.rechecked) {
      ++summary.rechecked;
      if (!run.recheckFailure.empty()) ++summary.recheckFailures;
    }
    proofChecks.push_back(static_cast<double>(run.proofChecks));
    lengths.push_back(run.length);
    qsmts.push_back(run.qsmt);
    checks.push_back(static_cast<double>(run.collisionChecks));
  }
  summary.timeMedian = median(times);
  summary.timeMean = mean(times);
  if (!times.empty()) summary.timeSlowest = *std::max_element(times.begin(), times.end());
  summary.lengthMedian = median(lengths);
  summary.qsmtMedian = median(qsmts);
  summary.ccMedian = median(checks);
  summary.postCcMedian = median(postChecks);
  summary.proofCcMedian = median(proofChecks);
  summary.clearanceMedian = median(clearances);
  summary.firstSolutionMedian = median(firstSolutions);
  summary.postProcessingMedian = median(postProcessing);
  return summary;
}

}  // namespace rmpd::bench
