#include "common/core/MemoizedMotionValidator.h"

#include <gtest/gtest.h>
#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <atomic>
#include <memory>

namespace ob = ompl::base;

namespace {

// The unit square with a wall at 0.4 <= x <= 0.6 below y = 0.8; counts the validity checks made.
struct WalledSquare {
  std::shared_ptr<ob::RealVectorStateSpace> space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::SpaceInformationPtr si;
  std::shared_ptr<std::atomic<int>> checks = std::make_shared<std::atomic<int>>(0);

  WalledSquare() {
    space->setBounds(0.0, 1.0);
    si = std::make_shared<ob::SpaceInformation>(space);
    auto counter = checks;
    si->setStateValidityChecker([counter](const ob::State* s) {
      ++*counter;
      const auto* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
      return !(v[0] >= 0.4 && v[0] <= 0.6 && v[1] < 0.8);
    });
    si->setStateValidityCheckingResolution(0.01);
    si->setup();
  }
  ob::ScopedState<> state(double x, double y) const {
    ob::ScopedState<> s(space);
    s[0] = x;
    s[1] = y;
    return s;
  }
};

TEST(MemoizedMotionValidator, AnswersARepeatedMotionFromMemory) {
  WalledSquare square;
  const auto base = std::make_shared<ob::DiscreteMotionValidator>(square.si.get());
  const rmpd::MemoizedMotionValidator memo(square.si.get(), base);
  const auto a = square.state(0.1, 0.1), b = square.state(0.9, 0.1), c = square.state(0.1, 0.9);

  EXPECT_FALSE(memo.checkMotion(a.get(), b.get()));  // through the wall
  EXPECT_TRUE(memo.checkMotion(a.get(), c.get()));
  const int afterFirst = *square.checks;
  EXPECT_GT(afterFirst, 0);
  EXPECT_FALSE(memo.checkMotion(a.get(), b.get()));
  EXPECT_TRUE(memo.checkMotion(a.get(), c.get()));
  EXPECT_EQ(*square.checks, afterFirst);  // no state checked again
  EXPECT_EQ(memo.hits(), 2u);
  EXPECT_EQ(memo.getValidMotionCount(), 2u);
  EXPECT_EQ(memo.getInvalidMotionCount(), 2u);

  // Direction matters: the reverse motion is another key.
  EXPECT_TRUE(memo.checkMotion(c.get(), a.get()));
  EXPECT_GT(*square.checks, afterFirst);
}

TEST(MemoizedMotionValidator, LastValidVariantRecomputesRememberedFailures) {
  WalledSquare square;
  const auto base = std::make_shared<ob::DiscreteMotionValidator>(square.si.get());
  const rmpd::MemoizedMotionValidator memo(square.si.get(), base);
  const auto a = square.state(0.1, 0.1), b = square.state(0.9, 0.1), c = square.state(0.1, 0.9);

  EXPECT_FALSE(memo.checkMotion(a.get(), b.get()));
  std::pair<ob::State*, double> lastValid{square.si->allocState(), -1.0};
  EXPECT_FALSE(memo.checkMotion(a.get(), b.get(), lastValid));
  // The wall starts at x = 0.4, 3/8 of the way: the last valid fraction lies just before it.
  EXPECT_GT(lastValid.second, 0.3);
  EXPECT_LT(lastValid.second, 0.375);

  EXPECT_TRUE(memo.checkMotion(a.get(), c.get()));
  const int before = *square.checks;
  lastValid.second = -1.0;
  EXPECT_TRUE(memo.checkMotion(a.get(), c.get(), lastValid));
  EXPECT_EQ(*square.checks, before);
  EXPECT_EQ(lastValid.second, -1.0);  // untouched for a valid motion, as OMPL's validators do
  square.si->freeState(lastValid.first);
}

}  // namespace
