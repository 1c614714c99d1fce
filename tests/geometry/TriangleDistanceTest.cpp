// closestPointOnTriangle against brute force: the point it returns lies on the triangle and no point
// of a fine barycentric grid over the triangle is closer to the query (Ericson's case analysis has
// seven regions; random triangles and queries far and near cover them all, degenerate ones included).
#include "common/geometry/TriangleDistance.h"

#include <gtest/gtest.h>

#include <Eigen/QR>

#include <algorithm>
#include <limits>
#include <random>

namespace rmpd {
namespace {

using Eigen::Vector3d;

/** Barycentric coordinates of q in (a, b, c), by least squares (q is on the triangle's plane). */
Eigen::Vector2d barycentric(const Vector3d& q, const Vector3d& a, const Vector3d& b, const Vector3d& c) {
  Eigen::Matrix<double, 3, 2> edges;
  edges << b - a, c - a;
  return edges.colPivHouseholderQr().solve(q - a);
}

double bruteForceDistance(const Vector3d& p, const Vector3d& a, const Vector3d& b, const Vector3d& c) {
  constexpr int kSteps = 200;
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= kSteps; ++i)
    for (int j = 0; i + j <= kSteps; ++j) {
      const double u = double(i) / kSteps, v = double(j) / kSteps;
      best = std::min(best, (p - (a + u * (b - a) + v * (c - a))).norm());
    }
  return best;
}

TEST(TriangleDistance, TheClosestPointIsOnTheTriangleAndNoGridPointIsCloser) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const auto point = [&] { return Vector3d(unit(random), unit(random), unit(random)); };
  for (int trial = 0; trial < 300; ++trial) {
    const Vector3d a = point(), b = point(), c = point();
    // Queries near the triangle (its plane, edges, vertices) and far from it.
    const double scale = trial % 3 == 0 ? 0.05 : (trial % 3 == 1 ? 0.5 : 3.0);
    const Vector3d p = (a + b + c) / 3.0 + scale * point();
    const Vector3d q = closestPointOnTriangle(p, a, b, c);
    const Eigen::Vector2d uv = barycentric(q, a, b, c);
    EXPECT_GE(uv.x(), -1e-9) << "trial " << trial;
    EXPECT_GE(uv.y(), -1e-9) << "trial " << trial;
    EXPECT_LE(uv.x() + uv.y(), 1.0 + 1e-9) << "trial " << trial;
    EXPECT_LT((a + uv.x() * (b - a) + uv.y() * (c - a) - q).norm(), 1e-9) << "off the triangle's plane, trial " << trial;
    // The grid's spacing bounds how much closer the true closest point can be than the grid's best.
    EXPECT_LE(distanceToTriangle(p, a, b, c), bruteForceDistance(p, a, b, c) + 1e-12) << "trial " << trial;
  }
}

TEST(TriangleDistance, DegenerateTrianglesGiveAPointOnTheirSegment) {
  const Vector3d a(0, 0, 0), b(1, 0, 0), c(2, 0, 0);  // collinear
  const Vector3d q = closestPointOnTriangle(Vector3d(1.5, 1.0, 0.0), a, b, c);
  EXPECT_NEAR(q.y(), 0.0, 1e-12);
  EXPECT_NEAR(q.z(), 0.0, 1e-12);
  EXPECT_NEAR(q.x(), 1.5, 1e-12);
  const Vector3d point = closestPointOnTriangle(Vector3d(0, 0, 2), a, a, a);  // a single point
  EXPECT_LT((point - a).norm(), 1e-12);
}

}  // namespace
}  // namespace rmpd
