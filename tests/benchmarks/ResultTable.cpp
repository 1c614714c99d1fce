#include "tests/benchmarks/ResultTable.h"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <optional>
#include <sstream>

namespace rmpd::bench {

namespace {

using Metric = std::function<std::optional<double>(const PlannerSummary&)>;

std::optional<double> bestOf(const std::vector<PlannerSummary>& planners, const Metric& metric) {
  std::optional<double> best;
  for (const auto& planner : planners)
    if (const auto value = metric(planner)) best = best ? std::min(*best, *value) : *value;
  return best;
}

/// A q_smt at most this fraction of the path's length is a straight line's, rounding left in it.
constexpr double kStraightLineQsmt = 1e-9;

std::string format(const char* pattern, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, value);
  return buffer;
}

std::string normalised(const std::optional<double>& value, const std::optional<double>& best) {
  // A trailing mark column keeps the digits aligned.
  if (!value || !best) return "- ";
  if (*value == *best) return "1.00*";
  if (*best <= 0.0) return "inf ";  // a zero best (a straight-line q_smt) makes every other ratio infinite
  return format("%.2f", *value / *best) + " ";
}

std::string raw(const std::optional<double>& value, const char* pattern) {
  return value ? format(pattern, *value) : "-";
}

std::string pad(const std::string& text, std::size_t width, bool left = false) {
  if (text.size() >= width) return text;
  const std::string fill(width - text.size(), ' ');
  return left ? text + fill : fill + text;
}

}  // namespace

void printResultTable(std::ostream& out, const std::string& title, const std::vector<PlannerSummary>& planners) {
  const Metric time = [](const PlannerSummary& s) { return s.timeMedian; };
  const Metric length = [](const PlannerSummary& s) { return s.lengthMedian; };
  // Normalised as 0 when straight, so that rounding (1e-13 of a straight path) does not make the best
  // of the column and every other planner's ratio to it a figure like 4e11.
  const Metric qsmt = [](const PlannerSummary& s) -> std::optional<double> {
    if (!s.qsmtMedian || !s.lengthMedian) return s.qsmtMedian;
    return *s.qsmtMedian <= kStraightLineQsmt * *s.lengthMedian ? 0.0 : *s.qsmtMedian;
  };
  const Metric checks = [](const PlannerSummary& s) { return s.ccMedian; };
  const auto bestTime = bestOf(planners, time);
  const auto bestLength = bestOf(planners, length);
  const auto bestQsmt = bestOf(planners, qsmt);
  const auto bestChecks = bestOf(planners, checks);

  std::size_t nameWidth = 8;
  for (const auto& planner : planners) nameWidth = std::max(nameWidth, planner.name.size() + 1);

  out << title << "\n";
  std::ostringstream header;
  header << pad("planner", nameWidth, true) << pad("Time ", 10) << pad("Length ", 9) << pad("q_smt ", 9)
      << pad("#CC ", 10) << pad("SR(%)", 8) << "  |" << pad("time(s)", 11) << pad("length", 11)
      << pad("q_smt", 11) << pad("#CC", 12) << pad("solved", 9) << pad("1st sol(s)", 12) << pad("post(s)", 10)
         << pad("slowest(s)", 12) << pad("#CC post", 10) << pad("#CC proof", 11) << pad("clearance", 11)
         << pad("clipped", 9);
  const std::string headerText = header.str();
  const std::size_t bar = headerText.find('|');
  out << headerText << "\n" << std::string(bar, '-') << "+" << std::string(headerText.size() - bar - 1, '-') << "\n";
  for (const auto& planner : planners) {
    out << pad(planner.name, nameWidth, true) << pad(normalised(time(planner), bestTime), 10)
        << pad(normalised(length(planner), bestLength), 9) << pad(normalised(qsmt(planner), bestQsmt), 9)
        << pad(normalised(checks(planner), bestChecks), 10) << pad(format("%.1f", 100.0 * planner.successRate()), 8)
        << "  |" << pad(raw(planner.timeMedian, "%.4g"), 11) << pad(raw(planner.lengthMedian, "%.4g"), 11)
        << pad(raw(planner.qsmtMedian, "%.4g"), 11) << pad(raw(planner.ccMedian, "%.0f"), 12)
        << pad(std::to_string(planner.solved) + "/" + std::to_string(planner.runs), 9)
        << pad(raw(planner.firstSolutionMedian, "%.4g"), 12) << pad(raw(planner.postProcessingMedian, "%.4g"), 10)
        << pad(raw(planner.timeSlowest, "%.4g"), 12) << pad(raw(planner.postCcMedian, "%.0f"), 10) << pad(raw(planner.proofCcMedian, "%.0f"), 11)
        << pad(raw(planner.clearanceMedian, "%.3g"), 11)
        << pad(planner.rechecked == 0 ? std::string("-")
                                      : std::to_string(planner.recheckFailures) + "/" + std::to_string(planner.rechecked),
               9)
        << "\n";
  }
  out.flush();
}

}  // namespace rmpd::bench
