#include "common/geometry/FarthestPointOrder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace {

using V = Eigen::Vector3d;

TEST(FarthestPointOrder, MovesAFarthestPointTraversalFirstAndKeepsTheRestInOrder) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<V> points;
  for (int i = 0; i < 500; ++i) points.push_back(V(3.0 * unit(rng), unit(rng), 0.2 * unit(rng)));
  constexpr std::size_t kCount = 40;
  std::vector<V> ordered = points;
  rmpd::moveFarthestFirst(ordered, kCount);

  const auto lexicographic = [](const V& a, const V& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  };
  std::vector<V> before = points;
  std::vector<V> after = ordered;
  std::sort(before.begin(), before.end(), lexicographic);
  std::sort(after.begin(), after.end(), lexicographic);
  EXPECT_EQ(before, after) << "a permutation";

  // Each leading point's distance to the nearest before it (the traversal's gaps) never grows, and
  // is the largest such distance of any point left.
  double previous = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < kCount; ++i) {
    const auto gapTo = [&](const V& p) {
      double gap = std::numeric_limits<double>::infinity();
      for (std::size_t j = 0; j < i; ++j) gap = std::min(gap, (p - ordered[j]).norm());
      return gap;
    };
    const double gap = gapTo(ordered[i]);
    EXPECT_LE(gap, previous) << i;
    for (std::size_t k = i + 1; k < ordered.size(); ++k) ASSERT_LE(gapTo(ordered[k]), gap) << i << " " << k;
    previous = gap;
  }
  EXPECT_GT(std::abs(ordered[0].x()), 2.5) << "the first reaches out along the long axis";

  // The others in their original order.
  std::vector<V> rest;
  for (const V& p : points)
    if (std::find(ordered.begin(), ordered.begin() + kCount, p) == ordered.begin() + kCount) rest.push_back(p);
  EXPECT_TRUE(std::equal(rest.begin(), rest.end(), ordered.begin() + kCount));
}

TEST(FarthestPointOrder, TakesCountsBeyondTheSetAndEmptySets) {
  std::vector<V> two = {V(0, 0, 0), V(1, 0, 0), V(0.2, 0, 0)};
  rmpd::moveFarthestFirst(two, 10);
  EXPECT_EQ(two[0], V(1, 0, 0));
  EXPECT_EQ(two[1], V(0, 0, 0));
  std::vector<V> none;
  rmpd::moveFarthestFirst(none, 4);
  EXPECT_TRUE(none.empty());
}

}  // namespace
