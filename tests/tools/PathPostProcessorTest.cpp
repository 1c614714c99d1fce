#include <gtest/gtest.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include <cstdio>
#include <map>

#include "common/core/CountingValidityChecker.h"
#include "common/tools/PathMetrics.h"
#include "common/tools/PathPostProcessor.h"
#include "tests/tools/TestProblems.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

og::PathGeometric planRrtConnect(const rmpd::Problem& problem, const ob::SpaceInformationPtr& si) {
  auto pdef = problem.makeProblemDefinition(si, *problem.defaultQuery());
  auto planner = std::make_shared<og::RRTConnect>(si);
  planner->setProblemDefinition(pdef);
  planner->setup();
  const ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(10.0));
  EXPECT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);
  return *pdef->getSolutionPath()->as<og::PathGeometric>();
}

// RRT-Connect on narrow2d with several seeds; every post-processed path re-validated by an
// independent check 10x finer than the planning resolution. Prints the lengths and the stages kept.
TEST(PathPostProcessor, NeverReturnsAnInvalidPathOnNarrow2d) {
  const auto problem = rmpd::test::makeNarrow2dProblem();
  const double fineStep = rmpd::test::kCellsPerCheck / 10.0;
  std::map<std::string, int> stages;
  double rawTotal = 0.0, processedTotal = 0.0;
  const int runs = 12;
  for (int seed = 1; seed <= runs; ++seed) {
    const auto si = problem->makeSpaceInformation(static_cast<std::uint64_t>(seed));
    const og::PathGeometric raw = planRrtConnect(*problem, si);
    const rmpd::PathPostProcessor processor(si, static_cast<std::uint64_t>(seed));
    ASSERT_TRUE(processor.isValid(raw));
    const auto result = processor.process(raw, ob::plannerNonTerminatingCondition());
    ASSERT_TRUE(result.valid);
    ++stages[result.stage];
    EXPECT_TRUE(processor.isValid(result.path)) << "seed " << seed;
    EXPECT_TRUE(rmpd::test::fineCheck(*problem, rmpd::test::toValues(result.path), fineStep))
        << "seed " << seed << ": post-processed path (" << result.stage
        << ") collides at the fine resolution";
    EXPECT_LE(result.path.length(), raw.length() + 1e-9);
    rawTotal += raw.length();
    processedTotal += result.path.length();
    std::printf("seed %2d: raw length %7.1f (%3zu states), processed %7.1f (%s), q_smt %.3f -> %.3f\n", seed,
                raw.length(), raw.getStateCount(), result.path.length(), result.stage.c_str(),
                rmpd::smoothnessQsmt(raw), rmpd::smoothnessQsmt(result.path));
  }
  std::printf("mean raw length %.1f, mean processed %.1f; stages kept:", rawTotal / runs,
              processedTotal / runs);
  for (const auto& [stage, count] : stages) std::printf(" %s %d", stage.c_str(), count);
  std::printf("\n");
}

TEST(PathPostProcessor, SameSeedSameResult) {
  const auto problem = rmpd::test::makeNarrow2dProblem();
  const auto si = problem->makeSpaceInformation(3);
  const og::PathGeometric raw = planRrtConnect(*problem, si);
  const auto a = rmpd::PathPostProcessor(si, 5).process(raw, ob::plannerNonTerminatingCondition());
  const auto b = rmpd::PathPostProcessor(si, 5).process(raw, ob::plannerNonTerminatingCondition());
  EXPECT_EQ(rmpd::test::toValues(a.path), rmpd::test::toValues(b.path));
}

TEST(PathPostProcessor, InvalidInputIsReportedNotRepaired) {
  const auto problem = rmpd::test::makeNarrow2dProblem();
  const auto si = problem->makeSpaceInformation(1);
  og::PathGeometric straight(si, problem->toState(si, {20, 20}).get(),
                             problem->toState(si, {380, 380}).get());
  const rmpd::PathPostProcessor processor(si);
  EXPECT_FALSE(processor.isValid(straight));
  const auto result = processor.process(straight, ob::plannerNonTerminatingCondition());
  EXPECT_FALSE(result.valid);
  EXPECT_EQ(result.stage, "invalid");
  EXPECT_FALSE(processor.isValid(og::PathGeometric(si)));  // empty
}

TEST(PathPostProcessor, StopsAtTheLastValidStageWhenTerminated) {
  const auto problem = rmpd::test::makeNarrow2dProblem();
  const auto si = problem->makeSpaceInformation(2);
  const og::PathGeometric raw = planRrtConnect(*problem, si);
  const auto result =
      rmpd::PathPostProcessor(si).process(raw, ob::PlannerTerminationCondition([] { return true; }));
  EXPECT_TRUE(result.valid);
  EXPECT_EQ(result.stage, "raw");
  EXPECT_EQ(rmpd::test::toValues(result.path), rmpd::test::toValues(raw));
}

TEST(PathPostProcessor, ChecksCountAsCollisionChecks) {
  const auto problem = rmpd::test::makeNarrow2dProblem();
  const auto si = problem->makeSpaceInformation(4);
  const og::PathGeometric raw = planRrtConnect(*problem, si);
  const std::uint64_t before = rmpd::collisionChecks(*si);
  rmpd::PathPostProcessor(si).process(raw, ob::plannerNonTerminatingCondition());
  EXPECT_GT(rmpd::collisionChecks(*si), before);
}

}  // namespace
