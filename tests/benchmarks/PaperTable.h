#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace rmpd::bench {

/** A table of the paper's Section 4 as published: per planner, each column normalised to the best
 * (1.00) and the success rate in percent; a column the table does not have is empty. */
struct PaperTable {
  struct Row {
    std::string planner;
    double time = 0.0;
    double length = 0.0;
    double qsmt = 0.0;
    std::optional<double> collisionChecks;
    double successRate = 0.0;
  };
  std::string caption;
  std::vector<Row> rows;
};

/** The paper's table for one of the built-in problems it reproduces ("pruning": Table 4), if any. */
std::optional<PaperTable> paperTableFor(const std::string& problem);

/** Prints `table` as the bench's table is printed, for reading the two side by side. */
void printPaperTable(std::ostream& out, const PaperTable& table);

}  // namespace rmpd::bench
