#pragma once

#include <optional>
#include <string>
#include <vector>

#include "common/core/OccupancyGrid.h"
#include "common/core/Query.h"
#include "tests/benchmarks/RunRecord.h"

namespace rmpd::bench {

/** What --plot draws: box plots (median, quartiles, whiskers at 1.5 IQR, outliers) of the time and the
 * post-processed length of every planner's solved runs, and for a 2D bitmap problem the map with the
 * shortest post-processed path of each planner, the start and the goal. Plain SVG written by hand. */
struct PlotInput {
  std::string title;
  double timeLimit = 0.0;
  std::vector<PlannerRuns> planners;
  std::optional<OccupancyGrid> bitmap;  ///< set for R2 problems
  std::optional<Query> query;
};

std::string renderSvgPlot(const PlotInput& input);

}  // namespace rmpd::bench
