#include "common/geometry/CylinderMesh.h"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

namespace rmpd {

TriangleMesh makeCylinder(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double radius, int sides) {
  const Eigen::Vector3d axis = to - from;
  if (!(axis.norm() > 0.0)) throw std::invalid_argument("cylinder: its axis has no length");
  if (!(radius > 0.0)) throw std::invalid_argument("cylinder: its radius must be positive");
  if (sides < 3) throw std::invalid_argument("cylinder: it needs at least 3 sides");
  const Eigen::Vector3d w = axis.normalized();
  // Any two unit vectors perpendicular to the axis and to each other, (u, v, w) right-handed.
  const Eigen::Vector3d u = w.unitOrthogonal();
  const Eigen::Vector3d v = w.cross(u);
  TriangleMesh mesh;
  for (int k = 0; k < sides; ++k) {
    const double a = 2.0 * M_PI * k / sides;
    const Eigen::Vector3d rim = radius * (std::cos(a) * u + std::sin(a) * v);
    mesh.vertices.push_back(from + rim);  // 2k: bottom ring
    mesh.vertices.push_back(to + rim);    // 2k + 1: top ring
  }
  const int bottomCentre = static_cast<int>(mesh.vertices.size());
  mesh.vertices.push_back(from);
  mesh.vertices.push_back(to);
  for (int k = 0; k < sides; ++k) {
    const int b0 = 2 * k, t0 = 2 * k + 1, b1 = 2 * ((k + 1) % sides), t1 = b1 + 1;
    mesh.triangles.emplace_back(b0, b1, t1);  // side, counter-clockwise seen from outside
    mesh.triangles.emplace_back(b0, t1, t0);
    mesh.triangles.emplace_back(bottomCentre, b1, b0);      // bottom cap, facing -w
    mesh.triangles.emplace_back(bottomCentre + 1, t0, t1);  // top cap, facing +w
  }
  return mesh;
}

}  // namespace rmpd
