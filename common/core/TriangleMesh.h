#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace rmpd {

/** An indexed triangle mesh in its own frame. Plain data: what assimp loads, what the wire carries
 * and what FCL and the signed distance field are built from. */
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;  ///< indices into vertices

  bool empty() const { return triangles.empty(); }

  /** Throws std::invalid_argument naming `what` and the first problem: no triangles, an index out of
   * range, a non-finite vertex. */
  void validate(const std::string& what) const;

  /** Appends `other`, re-indexing its triangles. */
  void append(const TriangleMesh& other);

  /** The sum of the triangles' areas. */
  double area() const;

  Eigen::Vector3d boundsMin() const;
  Eigen::Vector3d boundsMax() const;
};

}  // namespace rmpd
