#include "tests/benchmarks/PaperTable.h"

#include <cstdio>

namespace rmpd::bench {

std::optional<PaperTable> paperTableFor(const std::string& problem) {
  if (problem == "pruning" || problem == "builtin:pruning")
    // Table 4, "Relative performance on the tree pruning benchmark": 13 queries x 10 runs, 5 s each,
    // a scanned tree and the paper's arm; STOMP is stomp_moveit in MoveIt.
    return PaperTable{"the paper's Table 4 (its tree, its arm; 13 queries x 10 runs, 5 s each)",
                      {{"RRT", 17.28, 1.47, 2.16, std::nullopt, 91.5},
                       {"RRT-C", 1.00, 1.12, 15.49, std::nullopt, 100.0},
                       {"RRT*", 37.55, 1.19, 1.34, std::nullopt, 93.1},
                       {"STOMP", 24.75, 1.00, 1.00, std::nullopt, 41.5},
                       {"cRMPD", 1.81, 1.07, 1.68, std::nullopt, 100.0}}};
  return std::nullopt;
}

void printPaperTable(std::ostream& out, const PaperTable& table) {
  out << "\n" << table.caption << "\n";
  char line[160];
  std::snprintf(line, sizeof line, "%-14s %7s %8s %8s %9s %8s\n", "planner", "Time", "Length", "q_smt", "#CC", "SR(%)");
  out << line;
  for (const auto& row : table.rows) {
    char checks[16] = "-";
    if (row.collisionChecks) std::snprintf(checks, sizeof checks, "%.2f", *row.collisionChecks);
    std::snprintf(line, sizeof line, "%-14s %7.2f %8.2f %8.2f %9s %8.1f\n", row.planner.c_str(), row.time, row.length,
                  row.qsmt, checks, row.successRate);
    out << line;
  }
}

}  // namespace rmpd::bench
