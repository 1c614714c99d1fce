// The cores a server's requests share: as many as asked and free, at least one, given back when done.
#include <gtest/gtest.h>

#include <stdexcept>

#include "server/CoreBudget.h"

TEST(CoreBudget, GrantsWhatIsFreeAtLeastOneAndTakesItBack) {
  rmpd::CoreBudget budget(2);
  {
    const auto first = budget.acquire(4);
    EXPECT_EQ(first.cores(), 2u) << "no more than the server has";
    EXPECT_EQ(first.freeBefore(), 2u);
    const auto second = budget.acquire(2);
    EXPECT_EQ(second.cores(), 1u) << "a request always gets one core, even when none is free";
    EXPECT_EQ(second.freeBefore(), 0u);
    EXPECT_EQ(budget.inUse(), 3u);
  }
  EXPECT_EQ(budget.inUse(), 0u);
  const auto one = budget.acquire(1);
  EXPECT_EQ(one.cores(), 1u);
  const auto rest = budget.acquire(5);
  EXPECT_EQ(rest.cores(), 1u);
}

TEST(CoreBudget, NeedsACore) {
  EXPECT_THROW(rmpd::CoreBudget(0), std::invalid_argument);
}
