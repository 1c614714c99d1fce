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

/** Branch and bound over the path's motions (Lipschitz minimisation): the distance at fraction t of
 * a motion changes by at most t times the oracle's sweep bound, so a stretch between two measured
 * states comes no closer than (d_a + d_b - sweep) / 2. The stretch with the smallest such bound is
 * split until that bound is within `tolerance` of the smallest distance measured, or `maxQueries`
 * distance queries have been made (then lowerBound says how far the search got).
 *
 * The default tolerance is 1e-4 of the robot's radius or 1 % of the clearance, whichever is larger.
 * Not counted as collision checks. Empty when the path's scene has no distance queries (bitmaps)
 * or the path has no states. */
std::optional<PathClearance> pathClearance(const ompl::geometric::PathGeometric& path,
                                           std::optional<double> tolerance = std::nullopt,
                                           std::uint64_t maxQueries = 20000);

}  // namespace rmpd
