#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace rmpd::bench {

/** One run of one planner, as measured. Times are wall-clock seconds from the start of the run
 * (planner set-up included). */
struct RunRecord {
  std::size_t query = 0;     ///< which of the problem's queries (Problem::benchmarkQueries())
  bool solved = false;       ///< an exact solution was found within the time limit
  std::string status;        ///< OMPL's PlannerStatus as text
  int statusCode = 0;        ///< the PlannerStatus::StatusType value (the log's ENUM)
  double time = 0.0;         ///< solved: first exact solution + post-processing; else the run's wall time
  double firstSolutionTime = 0.0;
  double planningTime = 0.0;        ///< until the planner returned (the time limit for RRT*)
  double postProcessingTime = 0.0;
  double rawLength = 0.0;           ///< of the planner's own path
  double length = 0.0;              ///< of the post-processed path
  double qsmt = 0.0;                ///< of the post-processed path
  double clearance = 0.0;           ///< the post-processed path's minimum clearance; NaN where unknown
  std::uint64_t collisionChecks = 0;  ///< planning and post-processing
  std::uint64_t postProcessingChecks = 0;  ///< the part of collisionChecks spent post-processing
  /// What proving the returned path free costs alone, from nothing known (not part of collisionChecks):
  /// the floor of any certification.
  std::uint64_t proofChecks = 0;
  std::string postProcessingStage;    ///< "raw", "shortcut" or "smoothed"
  unsigned replans = 0;               ///< paths post-processing could not prove, planned anew
  /// crmpd-par: the path returned is one instance's polish of another's (PlanOptions::raceGrace)
  bool polished = false;
  /// Over every raw path of the run: motions post-processing replaced by detours, and the rounds of
  /// detours it drew for them (more rounds than repairs: a round found no detour and was drawn
  /// again). Not counted for crmpd-par.
  unsigned repairs = 0;
  unsigned detourRounds = 0;
  /// Those raw paths, in the order they came (OMPL matrix format): what --save-paths keeps of them.
  std::vector<std::vector<std::vector<double>>> unprovedPaths;
  bool rechecked = false;             ///< the independent continuous re-check ran on the path
  std::string recheckFailure;         ///< empty when it proved every motion free, else what it found
  std::vector<std::vector<double>> path;  ///< post-processed, OMPL matrix format
};

/** Every run of one planner, in run order. */
struct PlannerRuns {
  std::string name;
  std::map<std::string, std::string> settings;  ///< planner parameters, for the log
  std::vector<RunRecord> runs;
};

}  // namespace rmpd::bench
