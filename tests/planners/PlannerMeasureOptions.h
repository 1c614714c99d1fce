#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace rmpd {

/** rmpd-planner-measure's command line (PlannerMeasure.cpp). */
struct PlannerMeasureOptions {
  std::string problem;  ///< narrow2d, wallhole, corridor or an OMPL.app .cfg (required)
  std::vector<std::string> planners{"rmpd", "crmpd", "crmpd-rrt", "rrtconnect"};
  unsigned runs = 20;
  double time = 10.0;                         ///< seconds per run
  std::uint64_t seed = 1;                     ///< run r uses seed + r
  std::map<std::string, std::string> params;  ///< --param key=value, for every planner that has the key
  bool verbose = false;
  bool profile = false;
  bool post = false;
  bool help = false;
};

/** Parses argv. Throws std::invalid_argument naming the bad or missing option; `--help` sets help. */
PlannerMeasureOptions parsePlannerMeasureOptions(int argc, const char* const* argv);

/** The help CLI11 writes from the options (--help). */
std::string plannerMeasureUsage();

}  // namespace rmpd
