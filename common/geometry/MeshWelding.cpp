#include "common/geometry/MeshWelding.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

namespace rmpd {

namespace {

struct KeyHash {
  std::size_t operator()(const std::array<long long, 3>& k) const {
    std::size_t h = 1469598103934665603ull;
    for (long long v : k) h = (h ^ static_cast<std::size_t>(v)) * 1099511628211ull;
    return h;
  }
};

}  // namespace

TriangleMesh weldMesh(const TriangleMesh& mesh, double tolerance) {
  TriangleMesh out;
  std::unordered_map<std::array<long long, 3>, int, KeyHash> index;
  std::vector<int> remap(mesh.vertices.size());
  const double scale = tolerance > 0.0 ? 1.0 / tolerance : 1e12;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3d& v = mesh.vertices[i];
    const std::array<long long, 3> key{std::llround(v.x() * scale), std::llround(v.y() * scale),
                                       std::llround(v.z() * scale)};
    const auto [it, inserted] = index.emplace(key, static_cast<int>(out.vertices.size()));
    if (inserted) out.vertices.push_back(v);
    remap[i] = it->second;
  }
  // Copies of each triangle (any orientation), in order of first appearance.
  std::unordered_map<std::array<long long, 3>, std::size_t, KeyHash> slot;
  std::vector<std::pair<Eigen::Vector3i, int>> unique;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3i r(remap[t[0]], remap[t[1]], remap[t[2]]);
    if (r[0] == r[1] || r[1] == r[2] || r[0] == r[2]) continue;
    const Eigen::Vector3d& a = out.vertices[r[0]];
    if ((out.vertices[r[1]] - a).cross(out.vertices[r[2]] - a).squaredNorm() <= 0.0) continue;
    std::array<long long, 3> key{r[0], r[1], r[2]};
    std::sort(key.begin(), key.end());
    const auto [it, inserted] = slot.emplace(key, unique.size());
    if (inserted) unique.emplace_back(r, 0);
    ++unique[it->second].second;
  }
  out.triangles.reserve(unique.size());
  for (const auto& [t, copies] : unique)
    for (int k = 0; k < std::max(1, copies / 2); ++k) out.triangles.push_back(t);
  return out;
}

}  // namespace rmpd
