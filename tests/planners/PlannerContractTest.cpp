// The contract every planner the project offers must keep, run for each name in plannerNames() through
// the same rmpd::Problem (the pattern of OMPL's tests/base/PlannerTest.h).
#include <gtest/gtest.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>

#include <chrono>

#include "common/core/CountingValidityChecker.h"
#include "common/planners/PlannerRegistry.h"
#include "common/planners/SeedablePlanner.h"
#include "tests/planners/TestScenes.h"

namespace rmpd {
namespace {

namespace ob = ompl::base;

struct PlanRun {
  ob::PlannerStatus status;
  ob::SpaceInformationPtr si;
  ob::ProblemDefinitionPtr pdef;
  double seconds = 0.0;
};

PlanRun runPlanner(const std::string& name, const Problem& problem, const Query& query,
               const ob::PlannerTerminationCondition& ptc, std::uint64_t seed = 7) {
  PlanRun run;
  run.si = problem.makeSpaceInformation(seed);
  run.pdef = problem.makeProblemDefinition(run.si, query);
  auto planner = allocatePlanner(name, run.si);
  if (auto* seedable = dynamic_cast<SeedablePlanner*>(planner.get())) seedable->setLocalSeed(seed);
  planner->setProblemDefinition(run.pdef);
  planner->setup();
  const auto begin = std::chrono::steady_clock::now();
  run.status = planner->solve(ptc);
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  return run;
}

class PlannerContract : public ::testing::TestWithParam<std::string> {};

TEST_P(PlannerContract, SolvesAroundAnObstacleWithAValidPath) {
  const auto problem = test::oneDiscProblem();
  // RRT* and PRM use all of the time given: keep it short.
  const auto run = runPlanner(GetParam(), *problem, *problem->defaultQuery(), ob::timedPlannerTerminationCondition(1.0));
  ASSERT_EQ(run.status, ob::PlannerStatus::EXACT_SOLUTION) << run.status.asString();
  auto path = run.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
  ASSERT_GE(path->getStateCount(), 2u);
  EXPECT_EQ(test::checkPathFinely(*problem, run.si, *path, test::fineStep(*problem, run.si)), "");
  EXPECT_TRUE(run.si->equalStates(path->getState(0), run.pdef->getStartState(0)));
  EXPECT_GT(collisionChecks(*run.si), 0u);
}

TEST_P(PlannerContract, StartInCollisionIsInvalidStart) {
  const auto problem = test::oneDiscProblem();
  const auto run = runPlanner(GetParam(), *problem, {{5, 5}, {9, 5}}, ob::timedPlannerTerminationCondition(2.0));
  EXPECT_EQ(run.status, ob::PlannerStatus::INVALID_START) << run.status.asString();
}

TEST_P(PlannerContract, StartOutOfBoundsIsInvalidStart) {
  const auto problem = test::oneDiscProblem();
  const auto run = runPlanner(GetParam(), *problem, {{-1, 5}, {9, 5}}, ob::timedPlannerTerminationCondition(2.0));
  EXPECT_EQ(run.status, ob::PlannerStatus::INVALID_START) << run.status.asString();
}

TEST_P(PlannerContract, GoalInCollisionIsInvalidGoal) {
  const auto problem = test::oneDiscProblem();
  const auto run = runPlanner(GetParam(), *problem, {{1, 5}, {5.5, 5}}, ob::timedPlannerTerminationCondition(2.0));
  EXPECT_EQ(run.status, ob::PlannerStatus::INVALID_GOAL) << run.status.asString();
  EXPECT_LT(run.seconds, 1.0) << "an invalid goal must be reported at once, not at the time limit";
}

TEST_P(PlannerContract, GoalOutOfBoundsIsInvalidGoal) {
  const auto problem = test::oneDiscProblem();
  const auto run = runPlanner(GetParam(), *problem, {{1, 5}, {9, 11}}, ob::timedPlannerTerminationCondition(2.0));
  EXPECT_EQ(run.status, ob::PlannerStatus::INVALID_GOAL) << run.status.asString();
}

TEST_P(PlannerContract, ExpiredTerminationConditionReturnsPromptly) {
  const auto problem = test::oneDiscProblem();
  const auto run = runPlanner(GetParam(), *problem, *problem->defaultQuery(), ob::plannerAlwaysTerminatingCondition());
  EXPECT_NE(run.status, ob::PlannerStatus::EXACT_SOLUTION) << "solved without being allowed to plan";
  EXPECT_NE(run.status, ob::PlannerStatus::CRASH);
  // Generous: "promptly" means no planning happened, not a benchmark.
  EXPECT_LT(run.seconds, 1.0);
}

TEST_P(PlannerContract, SolvesInSE3) {
  const auto problem = test::rodWallProblem(false);
  // The easy rod wall is easy for every planner with a few seconds; RMPD and cRMPD are single attempts by
  // default, so they get attempts=0 (repeat until the time limit) here: this test is about the
  // contract in SE(3), not about single-attempt success rates.
  PlanRun run;
  run.si = problem->makeSpaceInformation(3);
  run.pdef = problem->makeProblemDefinition(run.si, *problem->defaultQuery());
  const std::string unsupported = unsupportedSpace(GetParam(), *run.si->getStateSpace());
  if (!unsupported.empty()) GTEST_SKIP() << unsupported;
  auto planner = allocatePlanner(GetParam(), run.si);
  if (auto* seedable = dynamic_cast<SeedablePlanner*>(planner.get())) seedable->setLocalSeed(3);
  if (planner->params().hasParam("attempts")) planner->params().setParam("attempts", "0");
  planner->setProblemDefinition(run.pdef);
  planner->setup();
  run.status = planner->solve(ob::timedPlannerTerminationCondition(3.0));
  ASSERT_EQ(run.status, ob::PlannerStatus::EXACT_SOLUTION) << run.status.asString();
  auto path = run.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
  EXPECT_EQ(test::checkPathFinely(*problem, run.si, *path, test::fineStep(*problem, run.si)), "");
}

INSTANTIATE_TEST_SUITE_P(AllPlanners, PlannerContract, ::testing::ValuesIn(plannerNames()),
                         [](const auto& test) {
                           std::string name = test.param;
                           for (auto& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

TEST(PlannerRegistry, KnowsEveryNameAndRejectsUnknownOnes) {
  const auto names = plannerNames();
  for (const char* expected : {"rmpd", "crmpd", "rrt", "rrtconnect", "rrtstar", "prm"})
    EXPECT_TRUE(isKnownPlanner(expected)) << expected;
  EXPECT_TRUE(isKnownPlanner(defaultPlannerName()));
  EXPECT_FALSE(isKnownPlanner("nope"));
  const auto problem = test::oneDiscProblem();
  auto si = problem->makeSpaceInformation();
  try {
    allocatePlanner("nope", si);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("nope"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("rrtconnect"), std::string::npos);
  }
}

}  // namespace
}  // namespace rmpd
