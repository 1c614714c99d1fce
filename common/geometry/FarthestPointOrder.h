#pragma once

#include <Eigen/Core>
#include <vector>

namespace rmpd {

/** Reorders `points` coarse to fine: the first is the one farthest from their centroid, and each next
 * one the farthest from all before it (Gonzalez's farthest-point traversal), so that every prefix
 * covers the whole set about evenly. A query that may stop at the first point past a threshold
 * (SignedDistanceField::largestPenetration with a ceiling) then sees every part of the robot within
 * its first few reads. Deterministic (ties go to the lower original index); O(n^2). */
void orderFarthestFirst(std::vector<Eigen::Vector3d>& points);

}  // namespace rmpd
