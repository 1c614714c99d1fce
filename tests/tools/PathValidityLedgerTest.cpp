#include "common/tools/PathValidityLedger.h"

#include <gtest/gtest.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <memory>

#include "common/core/MemoizedMotionValidator.h"
#include "tests/tools/TestProblems.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

// The unit square with a wall at 0.4 <= x <= 0.6 below y = 0.8; counts the validity checks made.
class PathValidityLedgerTest : public ::testing::Test {
 protected:
  PathValidityLedgerTest() : si_(rmpd::test::makeWalledSquare(0.8, 0.01, &checks_)) {}
  og::PathGeometric path(std::initializer_list<std::pair<double, double>> points) const {
    return rmpd::test::planarPath(si_, points);
  }

  int checks_ = 0;  // before si_, whose checker counts into it
  ob::SpaceInformationPtr si_;
};

TEST_F(PathValidityLedgerTest, TrustsTheInputsStatesAndLeavesMotionsToTheMemoizedValidator) {
  // As post-processing runs it: motions go through a MemoizedMotionValidator (ScopedCertifiedMotions).
  si_->setMotionValidator(std::make_shared<rmpd::MemoizedMotionValidator>(si_.get(), si_->getMotionValidator()));
  si_->setup();
  rmpd::PathValidityLedger ledger(si_, /*piecesAreValid=*/false);
  const auto input = path({{0.1, 0.1}, {0.1, 0.9}, {0.5, 0.95}, {0.9, 0.9}, {0.9, 0.1}});
  ledger.trust(input);
  EXPECT_TRUE(ledger.check(input));
  const int afterInput = checks_;  // its motions, once
  EXPECT_TRUE(ledger.check(input));
  EXPECT_EQ(checks_, afterInput);

  // A shortcut over the wall from the second state to the fourth: one new motion, checked once.
  const auto shortcut = path({{0.1, 0.1}, {0.1, 0.9}, {0.9, 0.9}, {0.9, 0.1}});
  EXPECT_TRUE(ledger.check(shortcut));
  const int afterShortcut = checks_;
  EXPECT_GT(afterShortcut, 0);
  EXPECT_TRUE(ledger.check(shortcut));
  EXPECT_EQ(checks_, afterShortcut);
}

TEST_F(PathValidityLedgerTest, RejectsANewMotionOrStateInCollision) {
  rmpd::PathValidityLedger ledger(si_, /*piecesAreValid=*/false);
  const auto input = path({{0.1, 0.1}, {0.1, 0.9}, {0.9, 0.9}, {0.9, 0.1}});
  ledger.trust(input);
  EXPECT_FALSE(ledger.check(path({{0.1, 0.1}, {0.9, 0.1}})));              // through the wall
  EXPECT_FALSE(ledger.check(path({{0.1, 0.1}, {0.5, 0.5}, {0.9, 0.1}})));  // a state in it
  EXPECT_FALSE(ledger.check(path({{0.1, 0.1}, {1.5, 0.9}})));              // out of bounds
  EXPECT_FALSE(ledger.check(og::PathGeometric(si_)));
}

TEST_F(PathValidityLedgerTest, APieceOfAnAcceptedMotionCostsNoCheckOnlyWhenPiecesAreValid) {
  // A split of the accepted motion (0.1, 0.9) -> (0.9, 0.9) at 0.25 and 0.75, as shortcutting makes.
  const auto input = path({{0.1, 0.1}, {0.1, 0.9}, {0.9, 0.9}});
  const auto split = path({{0.1, 0.1}, {0.1, 0.9}, {0.3, 0.9}, {0.7, 0.9}, {0.9, 0.9}});
  for (const bool piecesAreValid : {true, false}) {
    rmpd::PathValidityLedger ledger(si_, piecesAreValid);
    ledger.trust(input);
    checks_ = 0;
    EXPECT_TRUE(ledger.check(split));
    // Two new states either way; the three pieces' motions only when pieces are not taken as valid.
    if (piecesAreValid) {
      EXPECT_EQ(checks_, 2);
    } else {
      EXPECT_GT(checks_, 2);
    }
  }
  // Not a piece: a motion that leaves the accepted one is checked, and one through the wall fails.
  rmpd::PathValidityLedger ledger(si_, /*piecesAreValid=*/true);
  ledger.trust(input);
  EXPECT_FALSE(ledger.check(path({{0.1, 0.1}, {0.1, 0.9}, {0.3, 0.9}, {0.7, 0.1}})));
}

}  // namespace
