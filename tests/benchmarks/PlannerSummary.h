#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tests/benchmarks/RunRecord.h"

namespace rmpd::bench {

/** What the JSON report and the table show of one planner. Times are over every run, an unsolved
 * run counted at the time limit (the paper's protocol); the path's metrics are medians over the
 * solved runs, empty when no run solved. */
struct PlannerSummary {
  std::string name;
  unsigned runs = 0;
  unsigned solved = 0;
  std::optional<double> timeMedian;
  std::optional<double> timeMean;
  std::optional<double> timeSlowest;  ///< the slowest run (the heavy tail of randomised planners)
  std::optional<double> lengthMedian;
  std::optional<double> qsmtMedian;
  std::optional<double> ccMedian;
  std::optional<double> postCcMedian;     ///< the part of #CC spent post-processing
  std::optional<double> proofCcMedian;    ///< proving the returned path alone, from nothing known
  std::optional<double> clearanceMedian;  ///< of each path's minimum clearance (pathClearance())
  unsigned rechecked = 0;        ///< solved paths the independent continuous re-check ran on
  unsigned recheckFailures = 0;  ///< of them, paths with a motion it could not prove free
  unsigned replans = 0;          ///< paths post-processing could not prove, planned anew, in all runs
  unsigned repairs = 0;          ///< RunRecord::repairs, in all runs
  unsigned detourRounds = 0;     ///< RunRecord::detourRounds, in all runs
  unsigned polishedRuns = 0;     ///< solved runs whose path is a polished one (RunRecord::polished)
  /// Where the time goes (not in the JSON): the planner's first solution and the post-processing.
  /// Empty for crmpd-par, whose runner reports only its total.
  std::optional<double> firstSolutionMedian;
  std::optional<double> postProcessingMedian;

  double successRate() const { return runs == 0 ? 0.0 : static_cast<double>(solved) / runs; }
};

PlannerSummary summarize(const PlannerRuns& planner);

/** The median of `values` (the mean of the middle two for an even count); empty for no values. */
std::optional<double> median(std::vector<double> values);
std::optional<double> mean(const std::vector<double>& values);

/** Linear-interpolation quantile (q in [0, 1]) of sorted, non-empty values. */
double quantileSorted(const std::vector<double>& sorted, double q);

}  // namespace rmpd::bench
