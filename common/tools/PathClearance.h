#pragma once

#include <ompl/geometric/PathGeometric.h>

#include <cstdint>
#include <optional>

namespace rmpd {

/** The smallest distance between the robot and the obstacles along a whole path, every motion
 * included (not only its waypoints), from the scene's exact distance queries. */
struct PathClearance {
  double value = 0.0;       ///< a distance the robot comes to on the path (the smallest one found)
  double lowerBound = 0.0;  ///< proved: the robot never comes closer than this; value - lowerBound <= tolerance
  std::uint64_t queries = 0;
};

/// pathClearance()'s default budget of distance queries.
constexpr std::uint64_t kPathClearanceMaxQueries = 20000;

/** Branch and bound over the path's motions (Lipschitz minimisation): the distance at fraction t of
 * a motion changes by at most t times the oracle's sweep bound, so a stretch between two measured
 * states comes no closer than (d_a + d_b - sweep) / 2. The stretch with the smallest such bound is
 * split until that bound is within `tolerance` of the smallest distance measured, or `maxQueries`
 * distance queries have been made (then lowerBound says how far the search got).
 *
 * The default tolerance is 1e-4 of the robot's radius or 1 % of the clearance, whichever is larger.
 * Not counted as collision checks. Empty when the path's scene has no distance queries (bitmaps)
 * or the path has no states.
 *
 * With `threads` > 1 the waypoints, then the motions, are shared out among that many threads (the
 * caller's among them), each with a queue of its own and all pruning by the smallest distance any has
 * found: for a caller whose planning threads are done, such as the parallel runner once its race is
 * over. The scene's oracle must be thread safe (ClearanceOracle says it is). The value found may then
 * differ from one call to the next, within the tolerance. */
std::optional<PathClearance> pathClearance(const ompl::geometric::PathGeometric& path,
                                           std::optional<double> tolerance = std::nullopt,
                                           std::uint64_t maxQueries = kPathClearanceMaxQueries,
                                           unsigned threads = 1);

}  // namespace rmpd
