// The certification step of post-processing (PathCertifier), directly: a path whose motions can be
// proved is proved as it is; a motion through a wall that the planning check rejects too is the
// planner's error, reported INVALID, and the path is left as it was.
#include <gtest/gtest.h>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>

#include "common/core/CertifiedMotions.h"
#include "common/planners/PathCertifier.h"
#include "common/problems/ProblemBuilder.h"
#include "common/problems/SceneLoader.h"

namespace rmpd {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

TEST(PathCertifierTest, ProvesAFreePathAsItIsAndReportsAMotionThroughAWallAsInvalid) {
  const ProblemPtr problem = buildProblem(builtinScene("wallhole"));
  const ob::SpaceInformationPtr si = problem->makeSpaceInformation(3);
  const ob::MotionValidatorPtr planning = si->getMotionValidator();
  const Query& query = *problem->defaultQuery();
  const auto start = problem->toState(si, query.start, "start");
  const auto goal = problem->toState(si, query.goal, "goal");
  ASSERT_TRUE(si->isValid(start.get()) && si->isValid(goal.get()));
  ASSERT_FALSE(si->checkMotion(start.get(), goal.get())) << "the wall stands between the default query's ends";

  const ScopedCertifiedMotions proof(si);
  ASSERT_TRUE(proof.certifying());
  PathCertifier certifier(si);
  const ob::PlannerTerminationCondition never([] { return false; });

  // A short step beside the start, away from the wall: proved, nothing repaired.
  std::vector<double> beside = query.start;
  beside[1] += 0.2;
  const auto next = problem->toState(si, beside, "beside");
  ASSERT_TRUE(si->isValid(next.get()));
  og::PathGeometric free(si, start.get(), next.get());
  EXPECT_EQ(certifier.certify(free, never, planning.get()), PathCertifier::Outcome::PROVED);
  EXPECT_EQ(certifier.repairs(), 0u);
  EXPECT_EQ(free.getStateCount(), 2u);
  EXPECT_TRUE(si->checkMotion(free.getState(0), free.getState(1)));

  // Straight through the wall: the planning check rejects it too, so it is no path to repair.
  og::PathGeometric through(si, start.get(), goal.get());
  EXPECT_EQ(certifier.certify(through, never, planning.get()), PathCertifier::Outcome::INVALID);
  EXPECT_EQ(through.getStateCount(), 2u) << "left as it was";
  EXPECT_EQ(certifier.repairs(), 0u);
}

}  // namespace
}  // namespace rmpd
