#include <gtest/gtest.h>

#include <atomic>
#include <memory>
#include <string>

#include "common/planners/PlannerRegistry.h"
#include "common/tools/PathPostProcessor.h"
#include "common/tools/PlanUntilProved.h"
#include "tests/tools/TestProblems.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

using rmpd::PathPostProcessor;

/** A planner on narrow2d, set up, with the post-processing a caller would run. */
struct Planning {
  std::shared_ptr<rmpd::Problem> problem = rmpd::test::makeNarrow2dProblem();
  ob::SpaceInformationPtr si = problem->makeSpaceInformation(7);
  ob::ProblemDefinitionPtr pdef = problem->makeProblemDefinition(si, *problem->defaultQuery());
  ob::PlannerPtr planner;
  PathPostProcessor processor{si, 7};

  explicit Planning(const std::string& name = "rrtconnect") : planner(rmpd::allocatePlanner(name, si)) {
    planner->setProblemDefinition(pdef);
    planner->setup();
  }

  /** What post-processing says of a path it cannot use, at the given stage. */
  PathPostProcessor::Result rejected(const og::PathGeometric& raw, const char* stage) const {
    return PathPostProcessor::Result{raw, stage, "rejected by the test", false, false, 0};
  }
};

// Planning anew needs the planner to start over after clear(): RRT-Connect's and the default's.
class PlanUntilProvedWith : public ::testing::TestWithParam<std::string> {};

TEST_P(PlanUntilProvedWith, PlansAnUnprovedPathAnewAndReturnsTheOneProved) {
  Planning planning(GetParam());
  unsigned calls = 0;
  const rmpd::ProvedPlan plan = rmpd::planUntilProved(
      *planning.planner, *planning.pdef, ob::timedPlannerTerminationCondition(10.0),
      [&](const og::PathGeometric& raw) {
        // The pdef holds only the path of this attempt: the unproved one was cleared.
        EXPECT_EQ(planning.pdef->getSolutionCount(), 1u);
        return ++calls == 1 ? planning.rejected(raw, PathPostProcessor::kUnprovedStage)
                            : planning.processor.process(raw, ob::plannerNonTerminatingCondition());
      });
  EXPECT_EQ(calls, 2u);
  EXPECT_EQ(plan.replans, 1u);
  EXPECT_EQ(plan.status, ob::PlannerStatus::EXACT_SOLUTION);
  ASSERT_TRUE(plan.processed);
  EXPECT_TRUE(plan.processed->valid);
  EXPECT_TRUE(planning.processor.isValid(plan.processed->path));
}

INSTANTIATE_TEST_SUITE_P(Planners, PlanUntilProvedWith,
                         ::testing::Values("rrtconnect", rmpd::defaultPlannerName()), [](const auto& param) {
                           std::string name = param.param;
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

TEST(PlanUntilProved, AnInvalidPathIsFinal) {
  Planning planning;
  unsigned calls = 0;
  const rmpd::ProvedPlan plan =
      rmpd::planUntilProved(*planning.planner, *planning.pdef, ob::timedPlannerTerminationCondition(10.0),
                            [&](const og::PathGeometric& raw) {
                              ++calls;
                              return planning.rejected(raw, PathPostProcessor::kInvalidStage);
                            });
  EXPECT_EQ(calls, 1u);
  EXPECT_EQ(plan.replans, 0u);
  ASSERT_TRUE(plan.processed);
  EXPECT_EQ(plan.processed->stage, PathPostProcessor::kInvalidStage);
}

TEST(PlanUntilProved, DoesNotPlanAnewOnceTheTimeIsUp) {
  Planning planning;
  std::atomic<bool> timeUp{false};
  unsigned calls = 0;
  const rmpd::ProvedPlan plan = rmpd::planUntilProved(
      *planning.planner, *planning.pdef, ob::PlannerTerminationCondition([&] { return timeUp.load(); }),
      [&](const og::PathGeometric& raw) {
        ++calls;
        timeUp = true;
        return planning.rejected(raw, PathPostProcessor::kUnprovedStage);
      });
  EXPECT_EQ(calls, 1u);
  EXPECT_EQ(plan.replans, 0u);
  ASSERT_TRUE(plan.processed);
  EXPECT_FALSE(plan.processed->valid);
  EXPECT_EQ(plan.processed->stage, PathPostProcessor::kUnprovedStage);
}

TEST(PlanUntilProved, WithoutASolutionThereIsNothingToProcess) {
  Planning planning;
  unsigned calls = 0;
  const rmpd::ProvedPlan plan = rmpd::planUntilProved(
      *planning.planner, *planning.pdef, ob::PlannerTerminationCondition([] { return true; }),
      [&](const og::PathGeometric& raw) {
        ++calls;
        return planning.rejected(raw, PathPostProcessor::kUnprovedStage);
      });
  EXPECT_EQ(calls, 0u);
  EXPECT_NE(plan.status, ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_FALSE(plan.processed);
}

}  // namespace
