// The arm's joint space for OMPL, and OMPL's RRT-Connect planning the UR5 around an obstacle in it.
#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include "common/arms/JointSpace.h"
#include "common/arms/UrdfLoader.h"
#include "common/arms/Ur5Arm.h"
#include "common/geometry/BoxMesh.h"

namespace rmpd {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

std::shared_ptr<const ArmCollisionChecker> ur5BesideAPost() {
  auto arm = std::make_shared<const ArmModel>(armFromUrdf(ur5Urdf(), ".", "ur5"));
  // A post at x = 0.6, in the way of the arm stretched along x.
  return std::make_shared<const ArmCollisionChecker>(arm, makeBox({0.55, -0.3, -0.5}, {0.65, 0.3, 0.5}));
}

TEST(JointSpaceTest, JointValuesRoundTripAndContinuousJointsWrap) {
  const std::string urdf =
      "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>"
      "<joint name=\"spin\" type=\"continuous\"><parent link=\"a\"/><child link=\"b\"/><axis xyz=\"0 0 1\"/></joint>"
      "<joint name=\"slide\" type=\"prismatic\"><parent link=\"b\"/><child link=\"c\"/><axis xyz=\"1 0 0\"/>"
      "<limit lower=\"0\" upper=\"0.5\" effort=\"1\" velocity=\"1\"/></joint></robot>";
  const ArmModel arm = armFromUrdf(urdf, ".", "r");
  const ob::StateSpacePtr space = makeJointSpace(arm);
  EXPECT_EQ(space->getDimension(), 2u);
  ob::ScopedState<> state(space);
  setJointValues(*space, state.get(), {3.0 * M_PI / 2.0, 0.25});
  const std::vector<double> back = jointValues(*space, state.get());
  EXPECT_NEAR(back[0], -M_PI / 2.0, 1e-12) << "wrapped into (-pi, pi]";
  EXPECT_EQ(back[1], 0.25);
}

TEST(JointSpaceTest, RrtConnectPlansTheUr5AroundAPostAndEveryMotionIsFreeAtATenthOfTheResolution) {
  const ob::SpaceInformationPtr si = makeArmSpaceInformation(ur5BesideAPost());
  og::SimpleSetup setup(si);
  ob::ScopedState<> start(si), goal(si);
  setJointValues(*si->getStateSpace(), start.get(), {-M_PI / 2, 0, 0, 0, 0, 0});
  setJointValues(*si->getStateSpace(), goal.get(), {M_PI / 2, 0, 0, 0, 0, 0});
  ASSERT_TRUE(si->isValid(start.get()) && si->isValid(goal.get()));
  ASSERT_FALSE(si->checkMotion(start.get(), goal.get())) << "turning straight through x = 0 sweeps the arm into the post";

  setup.setStartAndGoalStates(start, goal);
  auto planner = std::make_shared<og::RRTConnect>(si);
  setup.setPlanner(planner);
  ASSERT_EQ(setup.solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
  const og::PathGeometric& path = setup.getSolutionPath();

  // Every motion sampled ten times finer than the planner checked it.
  const double step = si->getStateValidityCheckingResolution() * si->getMaximumExtent() / 10.0;
  ob::State* between = si->allocState();
  for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i) {
    const double length = si->distance(path.getState(i), path.getState(i + 1));
    const int samples = std::max(1, static_cast<int>(std::ceil(length / step)));
    for (int k = 0; k <= samples; ++k) {
      si->getStateSpace()->interpolate(path.getState(i), path.getState(i + 1), static_cast<double>(k) / samples, between);
      EXPECT_TRUE(si->isValid(between)) << "motion " << i << " at " << static_cast<double>(k) / samples;
    }
  }
  si->freeState(between);
}

}  // namespace
}  // namespace rmpd
