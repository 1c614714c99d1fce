#pragma once

#include <fcl/geometry/shape/convex.h>

#include <Eigen/Core>
#include <memory>
#include <vector>

namespace rmpd {

/** The convex hull of `points` as FCL's convex solid: qhull's facets, triangulated and wound outward.
 *
 * Why: whatever lies inside the hull is at least as far from an obstacle as the hull's solid is, so
 * the distance from the hull of a robot's vertices to the environment's triangles is a lower bound on
 * the robot's own (MeshScene::distanceLowerBound). For a boxy robot the two agree wherever the robot's
 * outer surface is nearest the obstacles, and the hull has tens of vertices where the robot has
 * thousands of triangles.
 *
 * Nothing when the points span no volume (fewer than 4, or all within a millionth of their extent of
 * one plane) or qhull fails on them. */
std::shared_ptr<const fcl::Convexd> makeConvexHull(const std::vector<Eigen::Vector3d>& points);

}  // namespace rmpd
