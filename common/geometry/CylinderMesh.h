#pragma once

#include <Eigen/Core>

#include "common/core/TriangleMesh.h"

namespace rmpd {

/** The closed, outward-oriented mesh of the cylinder of `radius` whose axis runs from `from` to
 * `to`: a prism of `sides` sides (at least 3) with both ends capped. Throws std::invalid_argument for
 * a zero-length axis, a radius that is not positive or fewer than 3 sides. */
TriangleMesh makeCylinder(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double radius, int sides = 12);

}  // namespace rmpd
