#include "common/geometry/SurfaceCoverage.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_map>

namespace rmpd {

namespace {

/// The points bucketed in cubes, for nearest-point queries that look at the cubes around the query,
/// ring by ring, until no unvisited cube can hold a nearer point.
class PointBuckets {
 public:
  PointBuckets(const std::vector<Eigen::Vector3d>& points, double cube) : points_(points), cube_(cube) {
    for (std::size_t i = 0; i < points.size(); ++i) buckets_[key(points[i])].push_back(i);
    Eigen::Vector3d lo = points.front();
    Eigen::Vector3d hi = points.front();
    for (const auto& p : points) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    lo_ = key(lo);
    hi_ = key(hi);
  }

  double nearestDistance(const Eigen::Vector3d& q) const {
    const std::array<long long, 3> c = key(q);
    double best2 = std::numeric_limits<double>::infinity();
    for (long long ring = 0;; ++ring) {
      for (long long dx = -ring; dx <= ring; ++dx)
        for (long long dy = -ring; dy <= ring; ++dy)
          for (long long dz = -ring; dz <= ring; ++dz) {
            if (std::max({std::llabs(dx), std::llabs(dy), std::llabs(dz)}) != ring)
              continue;  // the shell only
            const auto it = buckets_.find({c[0] + dx, c[1] + dy, c[2] + dz});
            if (it == buckets_.end()) continue;
            for (std::size_t i : it->second) best2 = std::min(best2, (points_[i] - q).squaredNorm());
          }
      // Every cube outside this ring is at least `ring` cubes from the query's own cube.
      const double unseen = static_cast<double>(ring) * cube_;
      if (best2 <= unseen * unseen || coversAll(c, ring)) return std::sqrt(best2);
    }
  }

 private:
  std::array<long long, 3> key(const Eigen::Vector3d& p) const {
    return {static_cast<long long>(std::floor(p.x() / cube_)),
            static_cast<long long>(std::floor(p.y() / cube_)),
            static_cast<long long>(std::floor(p.z() / cube_))};
  }
  /// Whether the cubes within `ring` of `c` hold every point's cube.
  bool coversAll(const std::array<long long, 3>& c, long long ring) const {
    for (int a = 0; a < 3; ++a)
      if (c[a] - ring > lo_[a] || c[a] + ring < hi_[a]) return false;
    return true;
  }

  struct KeyHash {
    std::size_t operator()(const std::array<long long, 3>& k) const {
      return static_cast<std::size_t>(k[0] * 73856093LL ^ k[1] * 19349663LL ^ k[2] * 83492791LL);
    }
  };

  const std::vector<Eigen::Vector3d>& points_;
  double cube_;
  std::array<long long, 3> lo_{};
  std::array<long long, 3> hi_{};
  std::unordered_map<std::array<long long, 3>, std::vector<std::size_t>, KeyHash> buckets_;
};

struct Piece {
  Eigen::Vector3d a, b, c;
};

}  // namespace

double surfaceCoverageRadius(const TriangleMesh& mesh, const std::vector<Eigen::Vector3d>& points,
                             double tolerance) {
  if (!(tolerance > 0.0))
    throw std::invalid_argument("surfaceCoverageRadius: the tolerance must be positive");
  if (mesh.empty()) return 0.0;
  if (points.empty()) return std::numeric_limits<double>::infinity();
  // Cubes about as wide as the points' spacing on the surface: a few points each.
  const double spacing = std::sqrt(mesh.area() / static_cast<double>(points.size()));
  const double extent = (mesh.boundsMax() - mesh.boundsMin()).norm();
  const double cube = std::max(spacing, 1e-6 * std::max(extent, 1e-12));
  const PointBuckets buckets(points, cube);

  double radius = 0.0;
  std::vector<Piece> todo;
  for (const auto& t : mesh.triangles) {
    todo.push_back({mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]});
    while (!todo.empty()) {
      const Piece piece = todo.back();
      todo.pop_back();
      const Eigen::Vector3d centroid = (piece.a + piece.b + piece.c) / 3.0;
      const double rho =
          std::sqrt(std::max({(piece.a - centroid).squaredNorm(), (piece.b - centroid).squaredNorm(),
                              (piece.c - centroid).squaredNorm()}));
      const double d = buckets.nearestDistance(centroid);
      radius = std::max(radius, d);  // a true distance: the radius is at least this
      if (d + rho <= radius) continue;
      if (rho <= tolerance) {
        radius = d + rho;
        continue;
      }
      const Eigen::Vector3d ab = 0.5 * (piece.a + piece.b);
      const Eigen::Vector3d bc = 0.5 * (piece.b + piece.c);
      const Eigen::Vector3d ca = 0.5 * (piece.c + piece.a);
      todo.push_back({piece.a, ab, ca});
      todo.push_back({ab, piece.b, bc});
      todo.push_back({ca, bc, piece.c});
      todo.push_back({ab, bc, ca});
    }
  }
  return radius;
}

}  // namespace rmpd
