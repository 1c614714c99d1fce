#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "common/core/TriangleMesh.h"

namespace rmpd {

/** About `count` points spread evenly over the surface of `mesh` (never more than `count`),
 * deterministic. Corners and sharp edges come first: a polyhedron pressed into a flat wall enters
 * it first with a vertex, and into a convex edge of the wall with an edge or a face, so vertices,
 * feature edges and faces are taken in that order and then thinned to a common spacing (no two
 * points closer than it). Used to represent the robot in the signed-clearance query. */
struct SurfaceSamples {
  std::vector<Eigen::Vector3d> points;
  double spacing = 0.0;  ///< no two points are closer than this
};
SurfaceSamples sampleSurface(const TriangleMesh& mesh, std::size_t count);

}  // namespace rmpd
