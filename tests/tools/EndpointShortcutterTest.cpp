#include "common/tools/EndpointShortcutter.h"

#include <gtest/gtest.h>

#include <memory>

#include "common/core/MemoizedMotionValidator.h"
#include "tests/tools/TestProblems.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

// The unit square with a wall at 0.4 <= x <= 0.6 below y = 0.5, motions checked every 0.001.
class EndpointShortcutterTest : public ::testing::Test {
 protected:
  EndpointShortcutterTest() : si_(rmpd::test::makeWalledSquare(0.5, 0.001)) {}
  og::PathGeometric path(std::initializer_list<std::pair<double, double>> points) const {
    return rmpd::test::planarPath(si_, points);
  }
  static double x(const og::PathGeometric& p, std::size_t i) { return rmpd::test::coordinate(p, i, 0); }
  static double y(const og::PathGeometric& p, std::size_t i) { return rmpd::test::coordinate(p, i, 1); }
  bool valid(const og::PathGeometric& p) const { return rmpd::test::isFreePath(*si_, p); }

  ob::SpaceInformationPtr si_;
};

TEST_F(EndpointShortcutterTest, LeavesAndEntersTheEndsAlongNewDirectionsOverTheWall) {
  // Up, across above the wall, down: OMPL's shortcuts between points of the path would keep the
  // vertical first and last motions.
  auto p = path({{0.1, 0.1}, {0.1, 0.9}, {0.9, 0.9}, {0.9, 0.1}});
  const double before = p.length();
  ASSERT_TRUE(valid(p));
  const rmpd::EndpointShortcutter shortcutter(si_);
  ASSERT_TRUE(shortcutter.shortcutEnds(p));
  EXPECT_TRUE(valid(p));
  EXPECT_LT(p.length(), before - 0.3);
  const std::size_t n = p.getStateCount();
  ASSERT_GE(n, 3U);
  // The ends stay where they were; the motions out of and into them are no longer vertical.
  EXPECT_DOUBLE_EQ(x(p, 0), 0.1);
  EXPECT_DOUBLE_EQ(y(p, 0), 0.1);
  EXPECT_DOUBLE_EQ(x(p, n - 1), 0.9);
  EXPECT_DOUBLE_EQ(y(p, n - 1), 0.1);
  EXPECT_GT(x(p, 1), 0.2);
  EXPECT_LT(x(p, n - 2), 0.8);
}

TEST_F(EndpointShortcutterTest, ChecksEachNewMotionInTheDirectionThePathRunsIt) {
  // Post-processing re-checks the result behind a MemoizedMotionValidator, which knows a motion by
  // its two states in order: the start's new motion, tried on the reversed path, must be answered
  // from its memory. (The last motion may be a piece of the goal's new one, which is not checked.)
  const auto memo = std::make_shared<rmpd::MemoizedMotionValidator>(si_.get(), si_->getMotionValidator());
  si_->setMotionValidator(memo);
  si_->setup();
  auto p = path({{0.1, 0.1}, {0.1, 0.9}, {0.9, 0.9}, {0.9, 0.1}});
  const rmpd::EndpointShortcutter shortcutter(si_);
  ASSERT_TRUE(shortcutter.shortcutEnds(p));
  ASSERT_GT(x(p, 1), 0.2) << "the start reconnected";
  const std::size_t hits = memo->hits();
  EXPECT_TRUE(si_->checkMotion(p.getState(0), p.getState(1)));
  EXPECT_EQ(memo->hits(), hits + 1);
}

TEST_F(EndpointShortcutterTest, JoinsTheEndsWhenTheyConnect) {
  auto p = path({{0.1, 0.6}, {0.5, 0.95}, {0.9, 0.9}, {0.95, 0.6}});
  const rmpd::EndpointShortcutter shortcutter(si_);
  ASSERT_TRUE(shortcutter.shortcutEnds(p));
  ASSERT_EQ(p.getStateCount(), 2U);
  EXPECT_DOUBLE_EQ(x(p, 1), 0.95);
}

TEST_F(EndpointShortcutterTest, LeavesAPathItCannotShortenAsItWas) {
  auto two = path({{0.1, 0.1}, {0.9, 0.9}});
  const rmpd::EndpointShortcutter shortcutter(si_);
  EXPECT_FALSE(shortcutter.shortcutEnds(two));
  EXPECT_EQ(two.getStateCount(), 2U);
  // Over the wall as tightly as it allows: every straight motion from an end to a later point of the
  // path cuts the wall's corner.
  auto tight = path({{0.3, 0.1}, {0.4, 0.5001}, {0.6, 0.5001}, {0.7, 0.1}});
  ASSERT_TRUE(valid(tight));
  EXPECT_FALSE(shortcutter.shortcutEnds(tight));
  EXPECT_EQ(tight.getStateCount(), 4U);
}

}  // namespace
