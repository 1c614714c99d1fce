#pragma once

#include <ompl/geometric/PathGeometric.h>

#include <cstddef>

namespace rmpd {

inline constexpr std::size_t kQsmtWaypoints = 100;

/** Path length in the state space's own distance (OMPL's PathGeometric::length()). */
double pathLength(const ompl::geometric::PathGeometric& path);

/** The paper's q_smt: upsample the path uniformly to M equally spaced waypoints, apply the M x M
 * second-order finite-difference matrix A, sum the norms of the rows. Only A's interior rows
 * (theta_{k-1} - 2 theta_k + theta_{k+1}) are applied: its boundary rows measure absolute positions,
 * not acceleration (see the .cpp, which also says how rotation enters for SE(2)/SE(3)). A uniformly
 * sampled straight line gives 0; a path with fewer than 2 states or of length 0 gives 0. Throws
 * std::invalid_argument when waypoints < 3 or the space has components other than R^n, SO(2), SO(3). */
double smoothnessQsmt(const ompl::geometric::PathGeometric& path, std::size_t waypoints = kQsmtWaypoints);

}  // namespace rmpd
