#include "common/core/TriangleMesh.h"

#include <Eigen/Geometry>
#include <limits>
#include <stdexcept>

namespace rmpd {

void TriangleMesh::validate(const std::string& what) const {
  if (triangles.empty()) throw std::invalid_argument(what + ": mesh has no triangles");
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    if (!vertices[i].allFinite())
      throw std::invalid_argument(what + ": vertex " + std::to_string(i) + " is not finite");
  }
  const auto count = static_cast<long>(vertices.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int index = triangles[t][k];
      if (index < 0 || index >= count)
        throw std::invalid_argument(what + ": triangle " + std::to_string(t) + " has vertex index " +
                                    std::to_string(index) + " out of range [0, " + std::to_string(count) +
                                    ")");
    }
  }
}

void TriangleMesh::append(const TriangleMesh& other) {
  const int offset = static_cast<int>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  triangles.reserve(triangles.size() + other.triangles.size());
  for (const auto& t : other.triangles) triangles.emplace_back(t.array() + offset);
}

double TriangleMesh::area() const {
  double total = 0.0;
  for (const auto& t : triangles)
    total += 0.5 * (vertices[t[1]] - vertices[t[0]]).cross(vertices[t[2]] - vertices[t[0]]).norm();
  return total;
}

Eigen::Vector3d TriangleMesh::boundsMin() const {
  Eigen::Vector3d m = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  for (const auto& v : vertices) m = m.cwiseMin(v);
  return m;
}

Eigen::Vector3d TriangleMesh::boundsMax() const {
  Eigen::Vector3d m = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());
  for (const auto& v : vertices) m = m.cwiseMax(v);
  return m;
}

}  // namespace rmpd
