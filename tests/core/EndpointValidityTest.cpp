#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include <memory>

#include "common/core/EndpointValidity.h"

namespace ob = ompl::base;

namespace rmpd {
namespace {

/** A space over [0, 10] in every translation coordinate, with a wall where x is in [4, 6]. */
template <class Space>
ob::SpaceInformationPtr makeSpace(std::shared_ptr<Space> space, unsigned translationDimension) {
  ob::RealVectorBounds bounds(translationDimension);
  bounds.setLow(0.0);
  bounds.setHigh(10.0);
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([](const ob::State* state) {
    const auto* se3 = dynamic_cast<const ob::SE3StateSpace::StateType*>(state);
    const auto* se2 = dynamic_cast<const ob::SE2StateSpace::StateType*>(state);
    const double x = se3   ? se3->getX()
                     : se2 ? se2->getX()
                           : state->as<ob::RealVectorStateSpace::StateType>()->values[0];
    return x < 4.0 || x > 6.0;
  });
  return si;
}

TEST(EndpointValidity, NamesTheCoordinateThatIsOutOfBounds) {
  const auto plane = makeSpace(std::make_shared<ob::RealVectorStateSpace>(2), 2);
  ob::ScopedState<> s(plane);
  s[0] = 1.0;
  s[1] = 12.5;
  EXPECT_EQ(endpointProblem(*plane, s.get()), "is out of bounds: y = 12.5 is outside [0, 10]");
  EXPECT_FALSE(isUsableEndpoint(*plane, s.get()));

  const auto se2 = makeSpace(std::make_shared<ob::SE2StateSpace>(), 2);
  ob::ScopedState<ob::SE2StateSpace> p(se2);
  p->setXY(-1.0, 5.0);
  p->setYaw(0.0);
  EXPECT_EQ(endpointProblem(*se2, p.get()), "is out of bounds: x = -1 is outside [0, 10]");

  const auto se3 = makeSpace(std::make_shared<ob::SE3StateSpace>(), 3);
  ob::ScopedState<ob::SE3StateSpace> r(se3);
  r->setXYZ(1.0, 2.0, 11.0);
  r->rotation().setIdentity();
  EXPECT_EQ(endpointProblem(*se3, r.get()), "is out of bounds: z = 11 is outside [0, 10]");
  r->setXYZ(1.0, 2.0, 3.0);
  r->rotation().w = 2.0;  // not a unit quaternion
  EXPECT_EQ(endpointProblem(*se3, r.get()), "has a rotation that is not a unit quaternion");
}

TEST(EndpointValidity, InBoundsStatesAreJudgedByTheChecker) {
  const auto plane = makeSpace(std::make_shared<ob::RealVectorStateSpace>(2), 2);
  ob::ScopedState<> s(plane);
  s[0] = 5.0;
  s[1] = 5.0;
  EXPECT_EQ(endpointProblem(*plane, s.get()), "is in collision");
  s[0] = 1.0;
  EXPECT_EQ(endpointProblem(*plane, s.get()), "");
  EXPECT_TRUE(isUsableEndpoint(*plane, s.get()));
}

TEST(EndpointValidity, FindsTheFirstUsableStartAndAUsableGoal) {
  const auto si = makeSpace(std::make_shared<ob::RealVectorStateSpace>(2), 2);
  ob::ScopedState<> inWall(si), outside(si), free(si), otherFree(si);
  inWall[0] = 5.0;
  inWall[1] = 1.0;
  outside[0] = -3.0;
  outside[1] = 1.0;
  free[0] = 1.0;
  free[1] = 1.0;
  otherFree[0] = 9.0;
  otherFree[1] = 9.0;

  ob::ProblemDefinition pdef(si);
  pdef.addStartState(inWall);
  pdef.addStartState(outside);
  EXPECT_EQ(firstUsableStart(*si, pdef), nullptr);
  pdef.addStartState(free);
  ASSERT_NE(firstUsableStart(*si, pdef), nullptr);
  EXPECT_TRUE(si->equalStates(firstUsableStart(*si, pdef), free.get()));

  pdef.setGoalState(inWall);
  EXPECT_FALSE(hasUsableGoal(*si, pdef));
  pdef.setGoalState(otherFree);
  EXPECT_TRUE(hasUsableGoal(*si, pdef));

  auto several = std::make_shared<ob::GoalStates>(si);
  several->addState(inWall);
  several->addState(outside);
  pdef.setGoal(several);
  EXPECT_FALSE(hasUsableGoal(*si, pdef));
  several->addState(otherFree);
  EXPECT_TRUE(hasUsableGoal(*si, pdef));
}

}  // namespace
}  // namespace rmpd
