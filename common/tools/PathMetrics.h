#pragma once

#include <ompl/geometric/PathGeometric.h>

#include <cstddef>

namespace rmpd {

/** Path length in the state space's own distance (OMPL's PathGeometric::length()). */
double pathLength(const ompl::geometric::PathGeometric& path);

/** The paper's q_smt: upsample the path uniformly to M equally spaced waypoints, apply the M x M
 * second-order finite-difference matrix A, sum the norms of the M rows. The header of the .cpp says
 * how rotation enters for SE(2)/SE(3). A straight line gives 0. */
double smoothnessQsmt(const ompl::geometric::PathGeometric& path, std::size_t waypoints = kQsmtWaypoints);

inline constexpr std::size_t kQsmtWaypoints = 100;

}  // namespace rmpd
