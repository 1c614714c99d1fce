#include <gtest/gtest.h>

#include <vector>

#include "common/core/MiddleOutOrder.h"

namespace {

std::vector<int> order(int first, int last, int stopAt = -1) {
  std::vector<int> seen;
  rmpd::visitMiddleOut(first, last, [&](int i) {
    seen.push_back(i);
    return i != stopAt;
  });
  return seen;
}

TEST(MiddleOutOrder, VisitsEveryIndexOnceFromTheMiddleOutwardsAlternately) {
  EXPECT_EQ(order(1, 5), (std::vector<int>{3, 2, 4, 1, 5}));
  EXPECT_EQ(order(1, 4), (std::vector<int>{2, 1, 3, 4}));
  EXPECT_EQ(order(1, 1), (std::vector<int>{1}));
  EXPECT_TRUE(order(1, 0).empty());
}

TEST(MiddleOutOrder, StopsAtTheFirstRefusal) {
  EXPECT_EQ(order(1, 5, 2), (std::vector<int>{3, 2}));
  EXPECT_FALSE(rmpd::visitMiddleOut(0, 3, [](int) { return false; }));
  EXPECT_TRUE(rmpd::visitMiddleOut(0, 3, [](int) { return true; }));
}

}  // namespace
