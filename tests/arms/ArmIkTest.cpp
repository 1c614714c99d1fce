// Inverse kinematics of the UR5's flange, and pose goals that OMPL's planners reach.
#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include "common/arms/ArmIk.h"
#include "common/arms/JointSpace.h"
#include "common/arms/PoseGoal.h"
#include "common/arms/Ur5Arm.h"
#include "common/arms/UrdfLoader.h"
#include "common/geometry/BoxMesh.h"

namespace rmpd {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

const ArmModel& ur5() {
  static const ArmModel arm = armFromUrdf(ur5Urdf(), ".", "ur5");
  return arm;
}

PoseTarget targetAt(const ArmModel& arm, int tool, const std::vector<double>& q) {
  PoseTarget target;
  target.pose = arm.linkPoses(q)[static_cast<std::size_t>(tool)];
  target.positionTolerance = 1e-4;
  target.angleTolerance = 1e-4;
  return target;
}

TEST(ArmIkTest, FindsJointValuesForThePoseOfEveryRandomConfiguration) {
  const int tool = ur5().linkIndex("ee_link");
  const ArmIk ik(ur5(), tool);
  ompl::RNG rng(11);
  for (int trial = 0; trial < 30; ++trial) {
    const PoseTarget target = targetAt(ur5(), tool, ik.randomConfiguration(rng));
    const auto q = ik.solve(target, rng);
    ASSERT_TRUE(q) << "trial " << trial;
    const ArmIk::PoseError e = ik.error(target, *q);
    EXPECT_TRUE(e.meets(target)) << "trial " << trial << ": " << e.position << " m, " << e.angle << " rad";
    for (std::size_t i = 0; i < q->size(); ++i) {
      EXPECT_GE((*q)[i], ur5().joints()[i].lower) << "joint " << i;
      EXPECT_LE((*q)[i], ur5().joints()[i].upper) << "joint " << i;
    }
  }
}

TEST(ArmIkTest, AFreeRollIgnoresTheRotationAboutTheApproachAxisOnly) {
  const int tool = ur5().linkIndex("ee_link");
  const ArmIk ik(ur5(), tool);
  const std::vector<double> q{0.3, -1.0, 1.2, -0.4, 0.8, 0.1};
  PoseTarget target = targetAt(ur5(), tool, q);
  target.pose.rotate(Eigen::AngleAxisd(1.0, target.approachAxis));  // rolled about the approach axis
  EXPECT_NEAR(ik.error(target, q).angle, 1.0, 1e-9);
  target.approachRollFree = true;
  EXPECT_LT(ik.error(target, q).angle, 1e-9);
  // Tilting the approach axis itself still counts.
  target.pose.rotate(Eigen::AngleAxisd(0.2, target.approachAxis.unitOrthogonal()));
  EXPECT_NEAR(ik.error(target, q).angle, 0.2, 1e-9);
}

TEST(ArmIkTest, SaysSoWhenThePoseIsOutOfReach) {
  const int tool = ur5().linkIndex("ee_link");
  const ArmIk ik(ur5(), tool, ArmIk::Settings{0.05, 0.3, 100, 5});
  PoseTarget far;
  far.pose.translation() = Eigen::Vector3d(3.0, 0.0, 0.0);  // the arm reaches about 0.85 m
  ompl::RNG rng(3);
  EXPECT_FALSE(ik.solve(far, rng));
  EXPECT_THROW(ArmIk(ur5(), 99), std::invalid_argument);
  EXPECT_THROW(ArmIk(ur5(), tool, ArmIk::Settings{0.0, 0.3, 100, 5}), std::invalid_argument);
}

TEST(ArmIkTest, RrtConnectPlansToAPoseGoalAroundAPost) {
  auto arm = std::make_shared<const ArmModel>(armFromUrdf(ur5Urdf(), ".", "ur5"));
  const int tool = arm->linkIndex("ee_link");
  // A post at x = 0.6, in the way of the arm stretched along x (as in JointSpaceTest).
  const auto checker =
      std::make_shared<const ArmCollisionChecker>(arm, makeBox({0.55, -0.3, -0.5}, {0.65, 0.3, 0.5}));
  const ob::SpaceInformationPtr si = makeArmSpaceInformation(checker);
  const ArmIk ik(*arm, tool);
  PoseTarget target = targetAt(*arm, tool, {M_PI / 2, 0, 0, 0, 0, 0});
  target.approachRollFree = true;

  const auto goal = makePoseGoal(si, ik, target, 4, 5);
  ASSERT_GE(goal->getStateCount(), 1u);
  for (std::size_t i = 0; i < goal->getStateCount(); ++i) {
    EXPECT_TRUE(si->isValid(goal->getState(i)));
    EXPECT_TRUE(ik.error(target, jointValues(*si->getStateSpace(), goal->getState(i))).meets(target))
        << "goal " << i;
  }

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> start(si);
  setJointValues(*si->getStateSpace(), start.get(), {-M_PI / 2, 0, 0, 0, 0, 0});
  pdef->addStartState(start);
  pdef->setGoal(goal);
  og::RRTConnect planner(si);
  planner.setProblemDefinition(pdef);
  planner.setup();
  ASSERT_EQ(planner.solve(ob::timedPlannerTerminationCondition(60.0)), ob::PlannerStatus::EXACT_SOLUTION);
  const auto& path = *pdef->getSolutionPath()->as<og::PathGeometric>();
  const auto last = jointValues(*si->getStateSpace(), path.getState(path.getStateCount() - 1));
  EXPECT_TRUE(ik.error(target, last).meets(target));
}

TEST(ArmIkTest, AnUnreachablePoseGivesAnEmptyGoal) {
  auto arm = std::make_shared<const ArmModel>(armFromUrdf(ur5Urdf(), ".", "ur5"));
  const auto checker =
      std::make_shared<const ArmCollisionChecker>(arm, makeBox({2.0, 2.0, 2.0}, {2.1, 2.1, 2.1}));
  const ob::SpaceInformationPtr si = makeArmSpaceInformation(checker);
  const ArmIk ik(*arm, arm->linkIndex("ee_link"), ArmIk::Settings{0.05, 0.3, 50, 2});
  PoseTarget far;
  far.pose.translation() = Eigen::Vector3d(3.0, 0.0, 0.0);
  EXPECT_EQ(makePoseGoal(si, ik, far, 4, 1, 5)->getStateCount(), 0u);
}

}  // namespace
}  // namespace rmpd
