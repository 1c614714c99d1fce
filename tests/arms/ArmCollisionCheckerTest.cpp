// The arm's collision checks: links against an obstacle, links against each other, and which pairs
// the checker leaves out.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "common/arms/ArmCollisionChecker.h"
#include "common/arms/UrdfLoader.h"
#include "common/arms/Ur5Arm.h"
#include "common/geometry/BoxMesh.h"

namespace rmpd {
namespace {

std::shared_ptr<const ArmModel> ur5() { return std::make_shared<const ArmModel>(armFromUrdf(ur5Urdf(), ".", "ur5")); }

TEST(ArmCollisionCheckerTest, AnObstacleInTheStretchedArmsWayCollidesAndTurningAwayFreesIt) {
  // A post at x = 0.6, where the forearm passes when the arm is stretched along x.
  const ArmCollisionChecker checker(ur5(), makeBox({0.55, -0.3, -0.5}, {0.65, 0.3, 0.5}));
  std::vector<double> q(6, 0.0);
  EXPECT_FALSE(checker.isValid(q));
  q[0] = M_PI;  // the shoulder turned half a turn: the arm points along -x
  EXPECT_TRUE(checker.isValid(q));
}

TEST(ArmCollisionCheckerTest, LeavesOutAdjacentAndNeverTouchingPairsButChecksTheForearmAgainstTheBase) {
  const auto arm = ur5();
  const ArmCollisionChecker checker(arm, TriangleMesh{});
  const auto checked = [&](const std::string& a, const std::string& b) {
    const std::pair<int, int> pair{std::min(arm->linkIndex(a), arm->linkIndex(b)), std::max(arm->linkIndex(a), arm->linkIndex(b))};
    return std::find(checker.checkedPairs().begin(), checker.checkedPairs().end(), pair) != checker.checkedPairs().end();
  };
  EXPECT_FALSE(checked("base_link", "shoulder_link")) << "adjacent";
  EXPECT_FALSE(checked("wrist_2_link", "ee_link")) << "adjacent through the fixed tool joint";
  EXPECT_TRUE(checked("base_link", "forearm_link")) << "the forearm can fold onto the base";
  EXPECT_FALSE(checker.checkedPairs().empty());

  // With no obstacle, stretched out is free, and some random configurations fold the arm into itself.
  EXPECT_TRUE(checker.isValid(std::vector<double>(6, 0.0)));
  std::mt19937_64 random(3);
  int folded = 0;
  for (int trial = 0; trial < 500; ++trial) {
    std::vector<double> q(6);
    for (std::size_t j = 0; j < 6; ++j)
      q[j] = std::uniform_real_distribution<double>(arm->joints()[j].lower, arm->joints()[j].upper)(random);
    folded += checker.isValid(q) ? 0 : 1;
  }
  EXPECT_GT(folded, 0);
  EXPECT_LT(folded, 500);
}

}  // namespace
}  // namespace rmpd
