// RMPD and cRMPD specifics: the straight segment in free space, the bidirectional local planner, the
// cost-aware sampler, the paper's defaults and seeded reproducibility.
#include <gtest/gtest.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include "common/core/CountingValidityChecker.h"
#include "common/planners/BidirectionalSegmentChecker.h"
#include "common/planners/CostAwareFreeStateSampler.h"
#include "common/planners/Crmpd.h"
#include "common/planners/LocalGaussianSampler.h"
#include "common/planners/PlannerRegistry.h"
#include "common/planners/Rmpd.h"
#include "tests/planners/TestScenes.h"

namespace rmpd {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

struct Solved {
  ob::PlannerStatus status;
  ob::SpaceInformationPtr si;
  ob::ProblemDefinitionPtr pdef;
  std::vector<std::vector<double>> states;
};

Solved solveWith(const std::string& name, const Problem& problem, std::uint64_t seed,
                 const std::map<std::string, std::string>& params = {}, double seconds = 2.0) {
  Solved s;
  s.si = problem.makeSpaceInformation(seed);
  s.pdef = problem.makeProblemDefinition(s.si, *problem.defaultQuery());
  auto planner = allocatePlanner(name, s.si);
  dynamic_cast<SeedablePlanner&>(*planner).setLocalSeed(seed);
  EXPECT_TRUE(planner->params().setParams(params, false));
  planner->setProblemDefinition(s.pdef);
  planner->setup();
  s.status = planner->solve(ob::timedPlannerTerminationCondition(seconds));
  if (s.status == ob::PlannerStatus::EXACT_SOLUTION) {
    auto* path = s.pdef->getSolutionPath()->as<og::PathGeometric>();
    for (std::size_t i = 0; i < path->getStateCount(); ++i) s.states.push_back(problem.toValues(s.si, path->getState(i)));
  }
  return s;
}

class StraightInFreeSpace : public ::testing::TestWithParam<std::string> {};

TEST_P(StraightInFreeSpace, ReturnsExactlyTheSegment) {
  const auto problem = test::emptyPlaneProblem();
  const auto s = solveWith(GetParam(), *problem, 1);
  ASSERT_EQ(s.status, ob::PlannerStatus::EXACT_SOLUTION);
  ASSERT_EQ(s.states.size(), 2u);
  EXPECT_EQ(s.states.front(), problem->defaultQuery()->start);
  EXPECT_EQ(s.states.back(), problem->defaultQuery()->goal);
}

INSTANTIATE_TEST_SUITE_P(RmpdAndCrmpd, StraightInFreeSpace, ::testing::Values("rmpd", "crmpd"));

TEST(BidirectionalSegmentChecker, ChecksTheMiddleFirst) {
  const auto problem = test::oneDiscProblem();
  auto si = problem->makeSpaceInformation();
  BidirectionalSegmentChecker checker(si);
  auto a = problem->toState(si, {1, 5});
  auto b = problem->toState(si, {9, 5});
  const auto result = checker.check(a.get(), b.get(), ob::plannerNonTerminatingCondition());
  EXPECT_FALSE(result.valid);
  EXPECT_FALSE(result.midpointValid);
  EXPECT_EQ(collisionChecks(*si), 1u) << "the blocked mid-point is the first state checked";
}

TEST(BidirectionalSegmentChecker, ChecksTheSameStatesAsOmplsMotionValidator) {
  // An obstacle touching the segment only near its end: found last, after the other states.
  auto scene = std::make_shared<test::DiscScene>(std::vector<test::DiscScene::Disc>{{8.7, 5.0, 0.2}});
  Problem problem("near-end", SpaceKind::R2, {0, 0}, {10, 10}, scene, Query{{1, 5}, {9.5, 5}}, 0.005);
  auto si = problem.makeSpaceInformation();
  BidirectionalSegmentChecker checker(si);
  auto a = problem.toState(si, {1, 5});
  auto b = problem.toState(si, {9.5, 5});
  const auto result = checker.check(a.get(), b.get(), ob::plannerNonTerminatingCondition());
  EXPECT_FALSE(result.valid);
  EXPECT_TRUE(result.midpointValid);
  const auto ours = collisionChecks(*si);
  const unsigned n = si->getStateSpace()->validSegmentCount(a.get(), b.get());
  EXPECT_GT(ours, n / 2) << "the states near the far end come last";
  EXPECT_LE(ours, n + 1);
  // Agreement with OMPL's DiscreteMotionValidator on free and blocked segments.
  auto c = problem.toState(si, {1, 2});
  auto d = problem.toState(si, {9.5, 2});
  EXPECT_TRUE(checker.check(c.get(), d.get(), ob::plannerNonTerminatingCondition()).valid);
  EXPECT_TRUE(si->checkMotion(c.get(), d.get()));
  EXPECT_FALSE(si->checkMotion(a.get(), b.get()));
}

TEST(BidirectionalSegmentChecker, StopsWhenTheConditionFires) {
  auto scene = std::make_shared<test::DiscScene>(std::vector<test::DiscScene::Disc>{{8.7, 5.0, 0.2}});
  Problem problem("near-end", SpaceKind::R2, {0, 0}, {10, 10}, scene, Query{{1, 5}, {9.5, 5}}, 0.005);
  auto si = problem.makeSpaceInformation();
  BidirectionalSegmentChecker checker(si);
  auto a = problem.toState(si, {1, 5});
  auto b = problem.toState(si, {9.5, 5});
  const auto result = checker.check(a.get(), b.get(), ob::plannerAlwaysTerminatingCondition());
  EXPECT_TRUE(result.stopped);
  EXPECT_FALSE(result.valid);
}

TEST(CostAwareFreeStateSampler, MovesTheMidpointOutOfTheObstacle) {
  const auto problem = test::oneDiscProblem();
  for (auto update : {MidpointUpdate::EGD, MidpointUpdate::GREEDY}) {
    auto si = problem->makeSpaceInformation(5);
    LocalGaussianSampler gaussian(si);
    CostAwareFreeStateSampler::Settings settings;
    settings.update = update;
    settings.scaling = CostScaling::NONE;
    CostAwareFreeStateSampler sampler(si, gaussian, settings);
    auto ps = problem->toState(si, {1, 5});
    auto pm = problem->toState(si, {5, 5});
    auto pg = problem->toState(si, {9, 5});
    ob::ScopedState<> out(si);
    int free = 0;
    for (int i = 0; i < 20; ++i) {
      const auto validity = sampler.displace(ps.get(), pm.get(), pg.get(), out.get(), ob::plannerNonTerminatingCondition());
      EXPECT_EQ(validity, CandidateValidity::UNCHECKED) << "the paper's sampler leaves the check to the recursion";
      if (si->isValid(out.get())) ++free;
      EXPECT_LT(sampler.cost()(ps.get(), out.get(), pg.get()), sampler.cost()(ps.get(), pm.get(), pg.get()));
    }
    // Measured: 20/20 for both updates with seed 5; the bound leaves room for other seeds.
    EXPECT_GE(free, 15) << toString(update);
    EXPECT_GT(sampler.cost().evaluations(), 0u);
  }
}

TEST(CostAwareFreeStateSampler, RejectsEgdOutsideRealVectorSpaces) {
  const auto problem = test::rodWallProblem();
  auto si = problem->makeSpaceInformation();
  LocalGaussianSampler gaussian(si);
  CostAwareFreeStateSampler::Settings settings;
  settings.update = MidpointUpdate::EGD;
  EXPECT_THROW(CostAwareFreeStateSampler(si, gaussian, settings), std::invalid_argument);
  settings.update = MidpointUpdate::AUTO;
  EXPECT_FALSE(CostAwareFreeStateSampler(si, gaussian, settings).usesEgd());
}

TEST(Crmpd, DeclaresThePapersDefaults) {
  const auto problem = test::oneDiscProblem();
  auto planner = allocatePlanner("crmpd", problem->makeSpaceInformation());
  auto& params = planner->params();
  auto value = [&](const std::string& key) { return std::stod(params[key].getValue()); };
  EXPECT_DOUBLE_EQ(value("lambda"), 0.5);
  EXPECT_DOUBLE_EQ(value("h"), 5.0);
  EXPECT_DOUBLE_EQ(value("k"), 10);
  EXPECT_DOUBLE_EQ(value("max_waypoints"), 100);
  EXPECT_NEAR(value("sigma_fraction"), 1.0 / 6.0, 1e-6);
  EXPECT_DOUBLE_EQ(value("attempts"), 1);
  EXPECT_EQ(params["update"].getValue(), "auto");
  EXPECT_FALSE(planner->params().setParams({{"no_such_key", "1"}}, false));
  EXPECT_FALSE(planner->params().setParam("update", "sideways")) << "OMPL reports a rejected value as false";
}

TEST(Crmpd, BothUpdatesSolveAroundADiscInTheirSingleAttempt) {
  const auto problem = test::oneDiscProblem();
  for (const char* update : {"egd", "greedy"}) {
    const auto s = solveWith("crmpd", *problem, 11, {{"update", update}});
    ASSERT_EQ(s.status, ob::PlannerStatus::EXACT_SOLUTION) << update;
    EXPECT_GT(s.states.size(), 2u);
    auto path = s.pdef->getSolutionPath()->as<og::PathGeometric>();
    EXPECT_EQ(test::checkPathFinely(*problem, s.si, *path, test::fineStep(*problem, s.si)), "");
  }
}

TEST(Rmpd, SameSeedSamePath) {
  const auto problem = test::oneDiscProblem();
  for (const char* name : {"rmpd", "crmpd", "crmpd-rrt"}) {
    const auto a = solveWith(name, *problem, 42);
    const auto b = solveWith(name, *problem, 42);
    ASSERT_EQ(a.status, ob::PlannerStatus::EXACT_SOLUTION) << name;
    EXPECT_EQ(a.states, b.states) << name;
  }
}

// A goal of several states, the first walled in (a closed ring of discs round it), the second in the
// open: crmpd-rrt grows its goal tree from every listed state, as RRT-Connect does, so it reaches the
// second; with goal_roots = 1 it has only the first, which no path reaches.
TEST(CrmpdRrt, GrowsFromEveryListedGoalState) {
  std::vector<test::DiscScene::Disc> ring;
  for (int i = 0; i < 24; ++i) {
    const double a = 2.0 * M_PI * i / 24.0;
    ring.push_back({7.0 + 2.0 * std::cos(a), 7.0 + 2.0 * std::sin(a), 0.5});
  }
  const auto problem =
      std::make_shared<Problem>("walled-goal", SpaceKind::R2, std::vector<double>{0, 0}, std::vector<double>{10, 10},
                                std::make_shared<test::DiscScene>(ring), Query{{1, 1}, {7, 7}}, 0.005);
  const auto solve = [&](const std::string& goalRoots, double seconds) {
    auto si = problem->makeSpaceInformation(3);
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->addStartState(problem->toState(si, {1, 1}).get());
    auto goals = std::make_shared<ob::GoalStates>(si);
    goals->addState(problem->toState(si, {7, 7}).get());  // inside the ring
    goals->addState(problem->toState(si, {9, 2}).get());
    pdef->setGoal(goals);
    auto planner = allocatePlanner("crmpd-rrt", si);
    dynamic_cast<SeedablePlanner&>(*planner).setLocalSeed(3);
    EXPECT_TRUE(planner->params().setParam("goal_roots", goalRoots));
    planner->setProblemDefinition(pdef);
    planner->setup();
    const auto status = planner->solve(ob::timedPlannerTerminationCondition(seconds));
    std::vector<double> end;
    if (status == ob::PlannerStatus::EXACT_SOLUTION) {
      const auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
      end = problem->toValues(si, path->getState(path->getStateCount() - 1));
    }
    return std::make_pair(status, end);
  };
  const auto every = solve("0", 5.0);
  ASSERT_EQ(every.first, ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_EQ(every.second, (std::vector<double>{9, 2}));
  EXPECT_EQ(solve("1", 0.5).first, ob::PlannerStatus::TIMEOUT);
}

TEST(CrmpdRrt, IsTheDefaultAndDeclaresItsParameters) {
  EXPECT_EQ(defaultPlannerName(), "crmpd-rrt");
  const auto problem = test::oneDiscProblem();
  auto planner = allocatePlanner("crmpd-rrt", problem->makeSpaceInformation());
  auto& params = planner->params();
  for (const char* key : {"attempt_waypoints", "alternatives", "rotation_sigma", "k", "lambda", "h", "sigma_fraction",
                          "max_iterations", "validation_budget", "root_attempts", "tree_attempts", "extend_range",
                          "rrt_iterations", "range", "goal_roots"})
    EXPECT_TRUE(params.hasParam(key)) << key;
  EXPECT_DOUBLE_EQ(std::stod(params["lambda"].getValue()), 0.5);
  EXPECT_DOUBLE_EQ(std::stod(params["k"].getValue()), 10);
  EXPECT_FALSE(params.setParam("k", "0"));
  EXPECT_FALSE(params.setParam("root_attempts", "1.5"));
}

TEST(Rmpd, FailsOnceThePathHoldsMaxWaypoints) {
  const auto problem = test::oneDiscProblem();
  // Three waypoints allow one mid-point; the disc needs more than one to get round.
  const auto s = solveWith("rmpd", *problem, 3, {{"max_waypoints", "3"}});
  EXPECT_EQ(s.status, ob::PlannerStatus::TIMEOUT) << "a failed single attempt is OMPL's 'failed to find a solution'";
}

}  // namespace
}  // namespace rmpd
