#pragma once

#include <Eigen/Core>
#include <vector>

#include "common/core/TriangleMesh.h"

namespace rmpd {

/** An upper bound on how far a point of `mesh`'s surface can be from the nearest of `points`: the
 * radius by which balls around the points cover every triangle. It overestimates the true radius by
 * at most `tolerance` (> 0). What turns distances measured at a surface's sample points into a
 * bound for all of the surface (MeshScene's proof that a pose is free).
 *
 * Each triangle is split in four until its pieces are small; a piece whose centroid is d from the
 * nearest point and whose corners are within rho of the centroid has every point within d + rho,
 * and pieces that cannot raise the largest bound found so far are not split further. Deterministic.
 * Infinity when there are no points; 0 for a mesh without triangles. */
double surfaceCoverageRadius(const TriangleMesh& mesh, const std::vector<Eigen::Vector3d>& points,
                             double tolerance);

}  // namespace rmpd
