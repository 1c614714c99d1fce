#pragma once

#include <Eigen/Core>

#include "common/core/TriangleMesh.h"

namespace rmpd {

/** The closed, outward-oriented 12-triangle mesh of the axis-aligned box [lower, upper]. */
TriangleMesh makeBox(const Eigen::Vector3d& lower, const Eigen::Vector3d& upper);

}  // namespace rmpd
