#include "common/geometry/SurfaceSampler.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <unordered_map>

#include "common/geometry/MeshWelding.h"

namespace rmpd {

namespace {

struct CellHash {
  std::size_t operator()(const std::array<long long, 3>& k) const {
    return static_cast<std::size_t>(k[0] * 73856093LL ^ k[1] * 19349663LL ^ k[2] * 83492791LL);
  }
};

/// Candidates in priority order: vertices, points along feature edges, then points on the faces.
std::vector<Eigen::Vector3d> candidates(const TriangleMesh& mesh, std::size_t count) {
  const double area = mesh.area();
  // About eight candidates per wanted point on the faces, twice as dense along the edges.
  const double spacing = std::sqrt(area / (8.0 * static_cast<double>(std::max<std::size_t>(count, 1))));

  std::vector<Eigen::Vector3d> out(mesh.vertices.begin(), mesh.vertices.end());

  // Feature edges: on the boundary, non-manifold, or between faces that are not coplanar (the
  // diagonal of a quad is no feature).
  std::map<std::pair<int, int>, std::vector<Eigen::Vector3d>> edges;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d n = (mesh.vertices[t[1]] - mesh.vertices[t[0]])
                                  .cross(mesh.vertices[t[2]] - mesh.vertices[t[0]])
                                  .normalized();
    for (int k = 0; k < 3; ++k) {
      const int a = t[k];
      const int b = t[(k + 1) % 3];
      edges[{std::min(a, b), std::max(a, b)}].push_back(n);
    }
  }
  for (const auto& [edge, normals] : edges) {
    const bool feature = normals.size() != 2 || std::abs(normals[0].dot(normals[1])) < 0.999;
    if (!feature) continue;
    const Eigen::Vector3d& a = mesh.vertices[edge.first];
    const Eigen::Vector3d& b = mesh.vertices[edge.second];
    const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / (0.5 * spacing))));
    for (int s = 1; s < steps; ++s) out.push_back(a + (b - a) * (static_cast<double>(s) / steps));
  }

  // Faces: a barycentric lattice fine enough along the longest edge.
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[t[0]];
    const Eigen::Vector3d& b = mesh.vertices[t[1]];
    const Eigen::Vector3d& c = mesh.vertices[t[2]];
    const double longest = std::max({(b - a).norm(), (c - a).norm(), (c - b).norm()});
    const int m = std::max(1, static_cast<int>(std::ceil(longest / spacing)));
    for (int i = 1; i < m; ++i)
      for (int j = 1; i + j < m; ++j)
        out.push_back(a + (b - a) * (static_cast<double>(i) / m) + (c - a) * (static_cast<double>(j) / m));
  }
  return out;
}

/// Greedy thinning: keeps a candidate when no kept point is closer than `spacing`.
std::vector<Eigen::Vector3d> thin(const std::vector<Eigen::Vector3d>& points, double spacing,
                                  std::size_t limit) {
  std::unordered_map<std::array<long long, 3>, std::vector<std::size_t>, CellHash> cells;
  std::vector<Eigen::Vector3d> kept;
  const double s2 = spacing * spacing;
  for (const auto& p : points) {
    const std::array<long long, 3> cell{std::llround(std::floor(p.x() / spacing)),
                                        std::llround(std::floor(p.y() / spacing)),
                                        std::llround(std::floor(p.z() / spacing))};
    bool close = false;
    for (long long dx = -1; dx <= 1 && !close; ++dx)
      for (long long dy = -1; dy <= 1 && !close; ++dy)
        for (long long dz = -1; dz <= 1 && !close; ++dz) {
          const auto it = cells.find({cell[0] + dx, cell[1] + dy, cell[2] + dz});
          if (it == cells.end()) continue;
          for (std::size_t k : it->second)
            if ((kept[k] - p).squaredNorm() < s2) {
              close = true;
              break;
            }
        }
    if (close) continue;
    cells[cell].push_back(kept.size());
    kept.push_back(p);
    if (kept.size() > limit) break;  // too many already: the caller will try a larger spacing
  }
  return kept;
}

}  // namespace

SurfaceSamples sampleSurface(const TriangleMesh& input, std::size_t count) {
  if (input.empty() || count == 0) return {{}, 0.0};
  const TriangleMesh mesh =
      weldMesh(input, 1e-9 * std::max(1.0, (input.boundsMax() - input.boundsMin()).norm()));
  const auto all = candidates(mesh, count);
  // Bisection on the spacing for the largest point set that fits `count`.
  double lo = 0.0;
  double hi = (mesh.boundsMax() - mesh.boundsMin()).norm() + 1e-12;
  std::vector<Eigen::Vector3d> best = thin(all, hi, count);
  double bestSpacing = hi;
  for (int iteration = 0; iteration < 40; ++iteration) {
    const double mid = 0.5 * (lo + hi);
    auto kept = thin(all, mid, count);
    if (kept.size() <= count) {
      hi = mid;
      best = std::move(kept);
      bestSpacing = mid;
    } else {
      lo = mid;
    }
    if (best.size() >= count - count / 50) break;  // within 2% of the wanted count is good enough
  }
  return {best, bestSpacing};
}

}  // namespace rmpd
