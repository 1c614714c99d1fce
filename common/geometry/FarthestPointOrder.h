#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace rmpd {

/** Moves `count` of `points` to the front in farthest-point order (Gonzalez's traversal): the first
 * is the one farthest from their centroid, each next the farthest from all before it, so that the
 * front covers the whole set about evenly. The rest follow in their original order, which for the
 * surface samplers is spatially coherent: reading the field at neighbours in turn shares its cache
 * lines. A query that stops at the first point past a threshold
 * (SignedDistanceField::largestPenetration with a ceiling) thus sees every part of the robot within
 * its first reads, and a query that reads them all stays as fast. Deterministic (ties go to the lower
 * original index); O(count n). */
void moveFarthestFirst(std::vector<Eigen::Vector3d>& points, std::size_t count);

}  // namespace rmpd
