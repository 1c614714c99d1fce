#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "common/geometry/FarthestPointOrder.h"

namespace {

using V = Eigen::Vector3d;

TEST(FarthestPointOrder, IsAPermutationWhoseGapsNeverGrow) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<V> points;
  for (int i = 0; i < 500; ++i) points.push_back(V(3.0 * unit(rng), unit(rng), 0.2 * unit(rng)));
  std::vector<V> ordered = points;
  rmpd::orderFarthestFirst(ordered);

  const auto lexicographic = [](const V& a, const V& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  };
  std::vector<V> before = points;
  std::vector<V> after = ordered;
  std::sort(before.begin(), before.end(), lexicographic);
  std::sort(after.begin(), after.end(), lexicographic);
  EXPECT_EQ(before, after);

  // Each point's distance to the nearest before it: the traversal's gaps, which never grow, so that
  // every prefix covers the set to within its last gap.
  double previous = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < ordered.size(); ++i) {
    double gap = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < i; ++j) gap = std::min(gap, (ordered[i] - ordered[j]).norm());
    EXPECT_LE(gap, previous) << i;
    previous = gap;
  }
  // The first reaches out along the long axis.
  EXPECT_GT(std::abs(ordered[0].x()), 2.5);
  EXPECT_GT(std::abs(ordered[1].x() - ordered[0].x()), 4.0);
}

TEST(FarthestPointOrder, LeavesTinySetsAlone) {
  std::vector<V> two = {V(1, 0, 0), V(0, 0, 0)};
  rmpd::orderFarthestFirst(two);
  EXPECT_EQ(two[0], V(1, 0, 0));
  std::vector<V> none;
  rmpd::orderFarthestFirst(none);
  EXPECT_TRUE(none.empty());
}

}  // namespace
