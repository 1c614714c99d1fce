#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/core/SpaceKind.h"

namespace rmpd::bench {

/** The parallel best-of-N runner's name on the command line. It is not an OMPL planner: the bench
 * runs it through planParallel() over instances of defaultPlannerName(). */
inline constexpr const char* kParallelPlannerName = "crmpd-par";
/** OMPL's RRT-Connect as OMPL.app runs it, the baseline a user of OMPL.app would pick instead: OMPL's
 * own DiscreteMotionValidator at the problem's resolution over the same FCL collision check,
 * SimpleSetup::solve() and SimpleSetup::simplifySolution(), nothing of this project's. Its paths are
 * sampled, not proved, and may clip obstacles between samples: the bench's re-check counts them. */
inline constexpr const char* kOmplAppRrtConnectName = "ompl-rrtconnect";

/** Time limit per run when --time is not given. The paper's 2D bitmap protocol is 0.5 s; for rigid
 * bodies (SE2/SE3) the paper only says "long enough for RRT* to converge", so 60 s — enough for
 * RRT* to find and improve a first solution on Apartment on this machine. Per space kind, never
 * per problem. */
inline constexpr double kDefaultTimeBitmap = 0.5;
inline constexpr double kDefaultTimeRigidBody = 60.0;
/// The paper's pruning protocol (Table 4): 5 s a query.
inline constexpr double kDefaultTimeArm = 5.0;

/** The time limit per run when --time is not given, by space kind (above). */
double defaultTimeLimit(SpaceKind space);

struct BenchOptions {
  std::string problem;                ///< built-in name or OMPL.app .cfg (anything loadScene() takes)
  std::vector<std::string> planners;  ///< in the order given
  unsigned runs = 30;                ///< of every query, for a problem with several
  std::optional<unsigned> query;     ///< only this query (from 1); unset = every query
  std::optional<double> timeLimit;  ///< seconds per run; unset = by space kind (see above)
  std::uint64_t seed = 1;
  unsigned instances = 4;  ///< for crmpd-par
  double margin = 0.0;     ///< clearance margin (robot padding) of every run
  /// Planners that keep improving until the time limit (asymptotically optimal ones). Every other
  /// planner stops at its first exact solution. Their Time is still the time to the first solution.
  std::vector<std::string> optimizeUntilLimit = {"rrtstar"};
  /// --param PLANNER.KEY=VALUE: planner parameters (OMPL ParamSet keys) by planner name; for
  /// crmpd-par they go to each of its instances.
  std::map<std::string, std::map<std::string, std::string>> plannerParams;
  std::string jsonFile;
  std::string logFile;
  std::string plotFile;
  std::string savePathsDir;
  bool recheck = true;   ///< re-check every solved path continuously (--no-recheck: not)
  bool quiet = false;    ///< no progress line
  bool verbose = false;  ///< OMPL's informational messages too
  bool help = false;
};

/** Parses argv. Throws std::invalid_argument naming the offending flag or value; `--help` sets help.
 * Planner names are checked later, against the registry (see BenchmarkRunner). */
BenchOptions parseBenchOptions(int argc, const char* const* argv);

/** The help CLI11 writes from the options (--help). */
std::string benchUsage();

}  // namespace rmpd::bench
