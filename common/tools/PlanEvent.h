#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace rmpd {

/** What one planner instance of planParallel() did, as it happens: for a caller that shows progress
 * or acts on the first usable path before the final answer (anytime use). */
struct PlanEvent {
  enum class Kind {
    FIRST_SOLUTION,     ///< the planner returned its path (not yet proved: no path attached)
    STAGE_DONE,         ///< a post-processing stage ended ("proved", "shortcut", "smoothed"; "polished": the
                        ///< leading path post-processed once more by this instance, PlanOptions::raceGrace)
    INSTANCE_FINISHED,  ///< the instance is done with a proved path
    INSTANCE_FAILED     ///< the instance ended without one (message says why)
  };
  unsigned instance = 0;
  Kind kind = Kind::FIRST_SOLUTION;
  std::string stage;    ///< STAGE_DONE: the stage's name
  std::string message;  ///< INSTANCE_FAILED: why
  double elapsed = 0.0;                ///< seconds since planParallel() started
  std::uint64_t collisionChecks = 0;   ///< the instance's so far
  unsigned instancesSolved = 0;        ///< instances finished with a proved path so far
  unsigned instances = 0;              ///< instances run
  /// The best proved path of all instances so far, when this event made it (better by the request's
  /// objective than every path an earlier event carried); empty otherwise. OMPL matrix format.
  std::vector<std::vector<double>> path;
  double length = 0.0;  ///< with path
  double qsmt = 0.0;    ///< with path
};

/** Called by planParallel() from the instances' threads, one call at a time and in the order the
 * events happened; it should return quickly (the calling instance waits for it). */
using PlanObserver = std::function<void(const PlanEvent&)>;

}  // namespace rmpd
