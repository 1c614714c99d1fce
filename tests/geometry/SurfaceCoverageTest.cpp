// surfaceCoverageRadius: an upper bound on the distance from any point of a surface to the nearest of
// its sample points, at most its tolerance above the largest such distance found by sampling the surface
// densely.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "common/geometry/BoxMesh.h"
#include "common/geometry/SurfaceCoverage.h"
#include "common/geometry/SurfaceSampler.h"

namespace {

using rmpd::TriangleMesh;
using V = Eigen::Vector3d;

/// The largest distance to the nearest of `points` over `samples` random points of `mesh`'s surface.
double sampledRadius(const TriangleMesh& mesh, const std::vector<V>& points, int samples, std::mt19937& rng) {
  std::vector<double> cumulative;
  double area = 0.0;
  for (const auto& t : mesh.triangles) {
    area +=
        0.5 *
        (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]).norm();
    cumulative.push_back(area);
  }
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double worst = 0.0;
  for (int s = 0; s < samples; ++s) {
    const auto k = static_cast<std::size_t>(
        std::lower_bound(cumulative.begin(), cumulative.end(), unit(rng) * area) - cumulative.begin());
    const auto& t = mesh.triangles[std::min(k, mesh.triangles.size() - 1)];
    double u = unit(rng), v = unit(rng);
    if (u + v > 1.0) {
      u = 1.0 - u;
      v = 1.0 - v;
    }
    const V x = mesh.vertices[t[0]] + u * (mesh.vertices[t[1]] - mesh.vertices[t[0]]) +
                v * (mesh.vertices[t[2]] - mesh.vertices[t[0]]);
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& p : points) nearest = std::min(nearest, (p - x).norm());
    worst = std::max(worst, nearest);
  }
  return worst;
}

TEST(SurfaceCoverageTest, OnePointAtATrianglesCornerReachesItsFarthestCorner) {
  TriangleMesh triangle;
  triangle.vertices = {{0, 0, 0}, {3, 0, 0}, {0, 4, 0}};
  triangle.triangles = {{0, 1, 2}};
  const double tolerance = 1e-3;
  const double radius = rmpd::surfaceCoverageRadius(triangle, {V(0, 0, 0)}, tolerance);
  EXPECT_GE(radius, 4.0);
  EXPECT_LE(radius, 4.0 + tolerance);
}

TEST(SurfaceCoverageTest, BoundsTheSampledRadiusOfTheScenesSamplesFromAboveAndClosely) {
  std::mt19937 rng(3);
  TriangleMesh body = rmpd::makeBox(V(0, 0, 0), V(8, 2, 1));
  body.append(rmpd::makeBox(V(3, 2, 0), V(4, 6, 3)));  // an L with a tall arm: edges, corners, thin faces
  for (const std::size_t count : {50u, 400u, 1000u}) {
    const auto samples = rmpd::sampleSurface(body, count);
    const double tolerance = samples.spacing / 64.0;
    const double radius = rmpd::surfaceCoverageRadius(body, samples.points, tolerance);
    const double sampled = sampledRadius(body, samples.points, 40000, rng);
    EXPECT_GE(radius, sampled) << count << " points";
    EXPECT_LE(radius, 1.1 * sampled + tolerance) << count << " points";
  }
}

TEST(SurfaceCoverageTest, EdgeCases) {
  const TriangleMesh cube = rmpd::makeBox(V(0, 0, 0), V(1, 1, 1));
  EXPECT_EQ(rmpd::surfaceCoverageRadius(TriangleMesh{}, {V(0, 0, 0)}, 0.1), 0.0);
  EXPECT_EQ(rmpd::surfaceCoverageRadius(cube, {}, 0.1), std::numeric_limits<double>::infinity());
  EXPECT_THROW(rmpd::surfaceCoverageRadius(cube, {V(0, 0, 0)}, 0.0), std::invalid_argument);
  // A point far from the surface: the radius is its distance to the farthest corner.
  const double radius = rmpd::surfaceCoverageRadius(cube, {V(10, 0, 0)}, 1e-3);
  EXPECT_NEAR(radius, V(10, 1, 1).norm(), 1e-3);
}

}  // namespace
