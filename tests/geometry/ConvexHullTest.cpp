// makeConvexHull() against what a hull is: every input point inside or on it, its vertices input
// points, its faces wound outward and closed (FCL validates that), and nothing for input without a
// volume.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "common/geometry/ConvexHull.h"

namespace {

/** The largest signed distance of `point` beyond the planes of `hull`'s faces (at most 0 inside). */
double largestExcess(const fcl::Convexd& hull, const Eigen::Vector3d& point) {
  const auto& vertices = hull.getVertices();
  const auto& faces = hull.getFaces();
  double excess = -1e300;
  for (std::size_t f = 0; f < faces.size(); f += static_cast<std::size_t>(faces[f]) + 1) {
    const Eigen::Vector3d& a = vertices[static_cast<std::size_t>(faces[f + 1])];
    const Eigen::Vector3d& b = vertices[static_cast<std::size_t>(faces[f + 2])];
    const Eigen::Vector3d& c = vertices[static_cast<std::size_t>(faces[f + 3])];
    const Eigen::Vector3d normal = (b - a).cross(c - a).normalized();
    excess = std::max(excess, normal.dot(point - a));
  }
  return excess;
}

TEST(ConvexHull, OfABoxAndPointsInsideIsTheBoxWithOutwardFaces) {
  std::vector<Eigen::Vector3d> points;
  for (int corner = 0; corner < 8; ++corner)
    points.emplace_back(corner & 1 ? 2.0 : -2.0, corner & 2 ? 1.0 : -1.0, corner & 4 ? 0.5 : -0.5);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-0.99, 0.99);
  for (int i = 0; i < 200; ++i) points.emplace_back(2.0 * unit(rng), unit(rng), 0.5 * unit(rng));
  const auto hull = rmpd::makeConvexHull(points);
  ASSERT_NE(hull, nullptr);
  EXPECT_EQ(hull->getVertices().size(), 8u);
  EXPECT_EQ(hull->getFaceCount(), 12);  // two triangles a side
  for (const auto& p : points) EXPECT_LE(largestExcess(*hull, p), 1e-9);
  // Outward: a point beyond a side is outside that side's plane.
  EXPECT_NEAR(largestExcess(*hull, Eigen::Vector3d(3.0, 0.0, 0.0)), 1.0, 1e-9);
  EXPECT_NEAR(largestExcess(*hull, Eigen::Vector3d(0.0, 0.0, -1.5)), 1.0, 1e-9);
}

TEST(ConvexHull, HoldsEveryPointOfARandomCloud) {
  std::mt19937 rng(11);
  std::normal_distribution<double> gauss(0.0, 3.0);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 5000; ++i) points.emplace_back(gauss(rng), 0.2 * gauss(rng), gauss(rng) + 10.0);
  const auto hull = rmpd::makeConvexHull(points);
  ASSERT_NE(hull, nullptr);
  EXPECT_GT(hull->getVertices().size(), 32u);  // so FCL walks the hull's edges to find a support point
  for (const auto& p : points) EXPECT_LE(largestExcess(*hull, p), 1e-9);
}

TEST(ConvexHull, IsNothingWithoutAVolume) {
  EXPECT_EQ(rmpd::makeConvexHull({}), nullptr);
  EXPECT_EQ(rmpd::makeConvexHull({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}), nullptr);
  std::vector<Eigen::Vector3d> flat;
  for (int i = 0; i < 50; ++i) flat.emplace_back(i % 7, i / 7, 2.0);
  EXPECT_EQ(rmpd::makeConvexHull(flat), nullptr);
  std::vector<Eigen::Vector3d> same(10, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(rmpd::makeConvexHull(same), nullptr);
}

}  // namespace
