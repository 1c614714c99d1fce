#include "common/tools/CornerRelaxer.h"

#include <gtest/gtest.h>

#include <memory>
#include <utility>

#include "common/core/MemoizedMotionValidator.h"
#include "common/tools/PathMetrics.h"
#include "tests/tools/TestProblems.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

// 100 x 100 cells of 1, free but for a block at 70 <= x < 84, 48 <= y < 58, just before the goal
// (90, 50) on the straight line from the start (10, 50). The block's nearest side to that line is its
// bottom, 2 below it.
std::shared_ptr<rmpd::Problem> blockProblem() {
  rmpd::OccupancyGrid grid;
  grid.width = grid.height = 100;
  grid.occupied.assign(100 * 100, 0);
  for (int y = 48; y < 58; ++y)
    for (int x = 70; x < 84; ++x) grid.occupied[static_cast<std::size_t>(y) * 100 + x] = 1;
  return rmpd::test::makeBitmapProblem("block", grid, rmpd::Query{{10, 50}, {90, 50}});
}

class CornerRelaxerTest : public ::testing::Test {
 protected:
  CornerRelaxerTest() : problem_(blockProblem()), si_(problem_->makeSpaceInformation()) {}
  og::PathGeometric path(std::initializer_list<std::pair<double, double>> points) const {
    return rmpd::test::planarPath(si_, points);
  }
  rmpd::CornerRelaxer relaxer() const { return rmpd::CornerRelaxer(si_, si_->getMaximumExtent()); }
  static double x(const og::PathGeometric& p, std::size_t i) { return rmpd::test::coordinate(p, i, 0); }
  static double y(const og::PathGeometric& p, std::size_t i) { return rmpd::test::coordinate(p, i, 1); }
  bool valid(const og::PathGeometric& p) const { return rmpd::test::isFreePath(*si_, p); }
  /** Relaxes `p`, expecting a valid path before and one valid corner between its ends after; returns
   * its length and q_smt before. */
  std::pair<double, double> relaxToOneCorner(og::PathGeometric& p) const {
    EXPECT_TRUE(valid(p));
    const std::pair<double, double> before{p.length(), rmpd::smoothnessQsmt(p)};
    EXPECT_TRUE(relaxer().relaxCorners(p));
    EXPECT_EQ(p.getStateCount(), 3U);
    EXPECT_TRUE(valid(p));
    return before;
  }

  std::shared_ptr<rmpd::Problem> problem_;
  ob::SpaceInformationPtr si_;
};

// Over the block's top, then a sharp turn down into the goal: the turn a shortcut cannot take out,
// since no point of the path reaches the goal on a straight line.
constexpr std::initializer_list<std::pair<double, double>> kHook = {{10, 50}, {86, 62}, {90, 50}};

TEST_F(CornerRelaxerTest, MovesAHookingCornerToTheNearSideOfTheObstacle) {
  auto p = path(kHook);
  const auto [length, turning] = relaxToOneCorner(p);
  // Below the block now, and the ends where they were. The corner is pushed from the line's deepest
  // point, the block's front (72.5, 50), at most to a clearance of 4 times 1 % of the extent; its
  // motion to the goal clears the block's back corner (84, 48) below y = 44.16 there, and 4
  // bisections of the way back from the push find it within half a unit.
  EXPECT_LT(y(p, 1), 44.16);
  EXPECT_GT(y(p, 1), 43.6);
  EXPECT_GT(x(p, 1), 68.0);
  EXPECT_LT(x(p, 1), 86.0);
  EXPECT_DOUBLE_EQ(x(p, 0), 10.0);
  EXPECT_DOUBLE_EQ(x(p, 2), 90.0);
  EXPECT_LT(p.length(), length);
  EXPECT_LT(rmpd::smoothnessQsmt(p), 0.5 * turning);
}

TEST_F(CornerRelaxerTest, ReplacesTheWholePathByOneCornerBetweenItsEnds) {
  // Over the block in three corners: the straight line between the ends, pushed below the block,
  // makes one.
  auto p = path({{10, 50}, {40, 70}, {86, 62}, {90, 50}});
  relaxToOneCorner(p);
  EXPECT_LT(y(p, 1), 48.0);
}

TEST_F(CornerRelaxerTest, KeepsACornerThatTheBisectionMakesNoLongerThoughThePushDidNot) {
  // Below the block already, turning sharply into the goal. The corner pushed from the line to a
  // clearance that frees both its motions (about (72.5, 42.3)) is longer than this one; the
  // bisection's, nearer the line, is shorter.
  auto p = path({{10, 50}, {79, 44}, {90, 50}});
  const auto [length, turning] = relaxToOneCorner(p);
  EXPECT_LT(p.length(), length);
  EXPECT_LT(rmpd::smoothnessQsmt(p), turning);
}

TEST(CornerRelaxer, SeedsTheWholePathAtOneOfItsVerticesWhenThePushFromTheLineIsBlocked) {
  // A block on the straight line (40 <= x < 60, 46 <= y < 58) above a wall (30 <= x < 70,
  // 30 <= y < 44): pushed down from the line, the corner meets the wall; the path over the block has
  // a vertex that, alone between the ends, clears the block's top corners.
  rmpd::OccupancyGrid grid;
  grid.width = grid.height = 100;
  grid.occupied.assign(100 * 100, 0);
  for (int y = 30; y < 58; ++y)
    for (int x = 30; x < 70; ++x)
      if (y >= 46 ? x >= 40 && x < 60 : y < 44) grid.occupied[static_cast<std::size_t>(y) * 100 + x] = 1;
  const auto problem =
      rmpd::test::makeBitmapProblem("block-over-wall", grid, rmpd::Query{{10, 50}, {90, 50}});
  const auto si = problem->makeSpaceInformation();
  const auto over = {std::pair<double, double>{10, 50}, {30, 62}, {50, 64}, {70, 62}, {90, 50}};
  auto p = rmpd::test::planarPath(si, over);
  ASSERT_TRUE(rmpd::test::isFreePath(*si, p));
  const double length = p.length();
  ASSERT_TRUE(rmpd::CornerRelaxer(si, si->getMaximumExtent()).relaxCorners(p));
  ASSERT_EQ(p.getStateCount(), 3U);
  EXPECT_GT(rmpd::test::coordinate(p, 1, 1), 58.0);
  EXPECT_TRUE(rmpd::test::isFreePath(*si, p));
  EXPECT_LT(p.length(), length);
  // Without vertex seeds the whole path keeps its vertices.
  auto unseeded = rmpd::test::planarPath(si, over);
  rmpd::CornerRelaxer(si, si->getMaximumExtent(), 0.01, 4, /*vertexSeeds=*/0).relaxCorners(unseeded);
  EXPECT_GT(unseeded.getStateCount(), 3U);
}

TEST_F(CornerRelaxerTest, ChecksEachNewMotionInTheDirectionThePathRunsIt) {
  // Post-processing re-checks the result behind a MemoizedMotionValidator, which knows a motion by its
  // two states in order.
  const auto memo = std::make_shared<rmpd::MemoizedMotionValidator>(si_.get(), si_->getMotionValidator());
  si_->setMotionValidator(memo);
  si_->setup();
  auto p = path(kHook);
  ASSERT_TRUE(relaxer().relaxCorners(p));
  const std::size_t hits = memo->hits();
  EXPECT_TRUE(si_->checkMotion(p.getState(0), p.getState(1)));
  EXPECT_TRUE(si_->checkMotion(p.getState(1), p.getState(2)));
  EXPECT_EQ(memo->hits(), hits + 2);
}

TEST_F(CornerRelaxerTest, LeavesAStraightPathAlone) {
  auto p = path({{10, 20}, {50, 20}, {90, 20}});
  EXPECT_FALSE(relaxer().relaxCorners(p));
  EXPECT_DOUBLE_EQ(y(p, 1), 20.0);
}

TEST(CornerRelaxer, LeavesEveryCornerAloneWithoutAClearance) {
  // OMPL's default validity checker answers 0 for every clearance: there is no gradient to follow.
  const auto si = rmpd::test::makeWalledSquare(0.5, 0.001);
  auto p = rmpd::test::planarPath(si, {{0.1, 0.1}, {0.5, 0.9}, {0.9, 0.1}});
  const rmpd::CornerRelaxer relaxer(si, 1.0);
  EXPECT_FALSE(relaxer.relaxCorners(p));
  EXPECT_DOUBLE_EQ(rmpd::test::coordinate(p, 1, 1), 0.9);
}

TEST(CornerRelaxer, RejectsALengthScaleThatIsNotPositive) {
  const auto si = rmpd::test::makeWalledSquare(0.5, 0.001);
  EXPECT_THROW(rmpd::CornerRelaxer(si, 0.0), std::invalid_argument);
  EXPECT_THROW(rmpd::CornerRelaxer(si, 1.0, -0.01), std::invalid_argument);
}

}  // namespace
