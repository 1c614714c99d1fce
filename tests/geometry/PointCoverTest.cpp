#include "common/geometry/PointCover.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "common/geometry/FarthestPointOrder.h"

namespace {

using V = Eigen::Vector3d;

std::vector<V> randomPoints(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<V> points;
  for (std::size_t i = 0; i < n; ++i) points.push_back(V(3.0 * unit(rng), unit(rng), 0.2 * unit(rng)));
  return points;
}

TEST(PointCover, CentersAreTheFarthestPointTraversalAndEveryOtherPointIsInItsNearestCentersBall) {
  const std::vector<V> points = randomPoints(500, 5);
  constexpr std::size_t kCenters = 40;
  const rmpd::PointCover cover(points, kCenters);
  std::vector<V> traversal = points;
  rmpd::moveFarthestFirst(traversal, kCenters);
  ASSERT_EQ(cover.points().size(), points.size());
  ASSERT_EQ(cover.balls().size(), kCenters);
  for (std::size_t k = 0; k < kCenters; ++k) EXPECT_EQ(cover.points()[k], traversal[k]) << k;

  std::vector<int> owner(points.size(), -1);
  std::size_t next = kCenters;
  for (std::size_t k = 0; k < kCenters; ++k) {
    const rmpd::PointCover::Ball& ball = cover.balls()[k];
    EXPECT_EQ(ball.begin, next) << "the balls follow the centers, one after another";
    next = ball.end;
    double farthest = 0.0;
    for (std::size_t i = ball.begin; i < ball.end; ++i) {
      owner[i] = static_cast<int>(k);
      const double d = (cover.points()[i] - cover.points()[k]).norm();
      farthest = std::max(farthest, d);
      for (std::size_t j = 0; j < kCenters; ++j)
        ASSERT_LE(d, (cover.points()[i] - cover.points()[j]).norm()) << "point " << i << " is nearer center " << j;
    }
    EXPECT_EQ(ball.radius, farthest);
  }
  EXPECT_EQ(next, points.size());

  // A permutation, each ball's points in their original order.
  for (std::size_t i = kCenters; i + 1 < points.size(); ++i) {
    if (owner[i] != owner[i + 1]) continue;
    const auto at = [&](const V& p) { return std::find(points.begin(), points.end(), p) - points.begin(); };
    EXPECT_LT(at(cover.points()[i]), at(cover.points()[i + 1])) << i;
  }
  auto sorted = [](std::vector<V> v) {
    std::sort(v.begin(), v.end(), [](const V& a, const V& b) {
      return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
    });
    return v;
  };
  EXPECT_EQ(sorted(cover.points()), sorted(points));
}

TEST(PointCover, FewerPointsThanCentersAreAllCenters) {
  const rmpd::PointCover cover(randomPoints(7, 2), 64);
  EXPECT_EQ(cover.points().size(), 7u);
  ASSERT_EQ(cover.balls().size(), 7u);
  for (const auto& ball : cover.balls()) {
    EXPECT_EQ(ball.begin, ball.end);
    EXPECT_EQ(ball.radius, 0.0);
  }
  EXPECT_TRUE(rmpd::PointCover({}, 64).empty());
}

TEST(PointCover, ScenesCoverWithAtMost64CentersAndAtLeast15PointsABall) {
  EXPECT_EQ(rmpd::coverCenters(1000), 64u);
  EXPECT_EQ(rmpd::coverCenters(90), 6u);
  EXPECT_EQ(rmpd::coverCenters(7), 1u);
  EXPECT_EQ(rmpd::PointCover(randomPoints(90, 4)).balls().size(), 6u);
}

}  // namespace
