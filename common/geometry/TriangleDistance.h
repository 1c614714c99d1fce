#pragma once

#include <Eigen/Core>

namespace rmpd {

/** The point of triangle (a, b, c) closest to p (Ericson, "Real-Time Collision Detection", 5.1.5).
 * Degenerate triangles are handled: the result is then a point on one of the edges. */
Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c);

inline double distanceToTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                 const Eigen::Vector3d& c) {
  return (p - closestPointOnTriangle(p, a, b, c)).norm();
}

}  // namespace rmpd
