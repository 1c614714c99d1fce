#include "common/geometry/BoxMesh.h"

namespace rmpd {

TriangleMesh makeBox(const Eigen::Vector3d& lower, const Eigen::Vector3d& upper) {
  TriangleMesh box;
  for (int k = 0; k < 8; ++k)
    box.vertices.emplace_back((k & 1) ? upper.x() : lower.x(), (k & 2) ? upper.y() : lower.y(),
                              (k & 4) ? upper.z() : lower.z());
  // Vertex k has bit 0 = x, bit 1 = y, bit 2 = z. Each face counter-clockwise seen from outside.
  box.triangles = {{0, 2, 3}, {0, 3, 1},   // z = lower
                   {4, 5, 7}, {4, 7, 6},   // z = upper
                   {0, 1, 5}, {0, 5, 4},   // y = lower
                   {2, 6, 7}, {2, 7, 3},   // y = upper
                   {0, 4, 6}, {0, 6, 2},   // x = lower
                   {1, 3, 7}, {1, 7, 5}};  // x = upper
  return box;
}

}  // namespace rmpd
