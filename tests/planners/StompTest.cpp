// STOMP specifics: the straight line in free space, bending round an obstacle, seeded reproducibility,
// an honest approximate answer, joint spaces with SO(2) joints, refusing SE(3), and the declared parameters.
#include <gtest/gtest.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "common/planners/PlannerRegistry.h"
#include "common/planners/Stomp.h"
#include "tests/planners/TestScenes.h"

namespace rmpd {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

struct StompRun {
  ob::PlannerStatus status;
  ob::SpaceInformationPtr si;
  ob::ProblemDefinitionPtr pdef;
  std::vector<std::vector<double>> states;
};

StompRun runStomp(const Problem& problem, std::uint64_t seed,
                  const std::map<std::string, std::string>& params = {}) {
  StompRun run;
  run.si = problem.makeSpaceInformation(seed);
  run.pdef = problem.makeProblemDefinition(run.si, *problem.defaultQuery());
  auto planner = allocatePlanner("stomp", run.si);
  dynamic_cast<SeedablePlanner&>(*planner).setLocalSeed(seed);
  EXPECT_TRUE(planner->params().setParams(params, false));
  planner->setProblemDefinition(run.pdef);
  planner->setup();
  run.status = planner->solve(ob::timedPlannerTerminationCondition(1.5));
  if (run.pdef->getSolutionPath()) {
    auto* path = run.pdef->getSolutionPath()->as<og::PathGeometric>();
    for (std::size_t i = 0; i < path->getStateCount(); ++i)
      run.states.push_back(problem.toValues(run.si, path->getState(i)));
  }
  return run;
}

/** Every motion of the solution valid by the planner's own motion validator. */
void expectEveryMotionValid(const StompRun& run) {
  auto* path = run.pdef->getSolutionPath()->as<og::PathGeometric>();
  for (std::size_t i = 1; i < path->getStateCount(); ++i)
    EXPECT_TRUE(run.si->checkMotion(path->getState(i - 1), path->getState(i))) << "segment " << i - 1;
}

/** Keeps OMPL's messages, so that a test can read what the planner said. */
class RecordingOutputHandler : public ompl::msg::OutputHandler {
 public:
  void log(const std::string& text, ompl::msg::LogLevel level, const char* /*filename*/,
           int /*line*/) override {
    if (level >= ompl::msg::LOG_ERROR) errors += text + "\n";
  }
  std::string errors;
};

TEST(Stomp, ReturnsTheStraightLineInFreeSpace) {
  const auto problem = test::emptyPlaneProblem();
  const auto run = runStomp(*problem, 1);
  ASSERT_EQ(run.status, ob::PlannerStatus::EXACT_SOLUTION) << run.status.asString();
  ASSERT_EQ(run.states.size(), 40u) << "num_timesteps waypoints, start and goal included";
  EXPECT_EQ(run.states.front(), problem->defaultQuery()->start);
  EXPECT_EQ(run.states.back(), problem->defaultQuery()->goal);
  // The linear initialisation is valid and costs nothing: the one iteration STOMP runs cannot improve it.
  const auto& a = run.states.front();
  const auto& b = run.states.back();
  for (std::size_t i = 0; i < run.states.size(); ++i) {
    const double t = static_cast<double>(i) / (run.states.size() - 1);
    EXPECT_NEAR(run.states[i][0], a[0] + t * (b[0] - a[0]), 1e-9);
    EXPECT_NEAR(run.states[i][1], a[1] + t * (b[1] - a[1]), 1e-9);
  }
}

TEST(Stomp, BendsTheTrajectoryRoundADisc) {
  const auto problem = test::oneDiscProblem();  // the straight line runs through the disc's centre
  const auto run = runStomp(*problem, 3);
  ASSERT_EQ(run.status, ob::PlannerStatus::EXACT_SOLUTION) << run.status.asString();
  expectEveryMotionValid(run);
  double farthest = 0.0;
  for (const auto& state : run.states) farthest = std::max(farthest, std::abs(state[1] - 5.0));
  EXPECT_GT(farthest, 2.0)
      << "a valid trajectory passes the disc of radius 2 at y = 5 by more than its radius";
  auto* path = run.pdef->getSolutionPath()->as<og::PathGeometric>();
  EXPECT_EQ(test::checkPathFinely(*problem, run.si, *path, test::fineStep(*problem, run.si)), "");
}

TEST(Stomp, SameSeedSamePath) {
  const auto problem = test::oneDiscProblem();
  const auto a = runStomp(*problem, 42);
  const auto b = runStomp(*problem, 42);
  const auto c = runStomp(*problem, 43);
  ASSERT_EQ(a.status, ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_EQ(a.states, b.states);
  EXPECT_NE(a.states, c.states) << "another seed draws other noise";
}

TEST(Stomp, AnUnfinishedTrajectoryIsOnlyItsValidPrefix) {
  const auto problem = test::oneDiscProblem();
  // One iteration cannot get round the disc: the answer must not pretend it did.
  const auto run = runStomp(*problem, 5, {{"num_iterations", "1"}});
  ASSERT_EQ(run.status, ob::PlannerStatus::APPROXIMATE_SOLUTION) << run.status.asString();
  EXPECT_FALSE(run.pdef->hasExactSolution());
  ASSERT_GE(run.states.size(), 2u);
  EXPECT_LT(run.states.size(), 40u);
  EXPECT_EQ(run.states.front(), problem->defaultQuery()->start);
  expectEveryMotionValid(run);
}

TEST(Stomp, TakesTheShortWayRoundAnSo2Joint) {
  auto space = std::make_shared<ob::CompoundStateSpace>();
  auto slide = std::make_shared<ob::RealVectorStateSpace>(1);
  slide->setBounds(0.0, 1.0);
  space->addSubspace(slide, 1.0);
  space->addSubspace(std::make_shared<ob::SO2StateSpace>(), 1.0);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([](const ob::State*) { return true; });  // no clearance: the binary cost
  si->setup();
  ob::ScopedState<> start(si), goal(si);
  start[0] = 0.2;
  start[1] = 3.0;
  goal[0] = 0.8;
  goal[1] = -3.0;
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(start, goal);
  Stomp stomp(si);
  stomp.setLocalSeed(9);
  stomp.setProblemDefinition(pdef);
  stomp.setup();
  ASSERT_EQ(stomp.solve(ob::timedPlannerTerminationCondition(1.0)), ob::PlannerStatus::EXACT_SOLUTION);
  auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
  for (std::size_t i = 0; i < path->getStateCount(); ++i) {
    const double angle =
        path->getState(i)->as<ob::CompoundState>()->as<ob::SO2StateSpace::StateType>(1)->value;
    EXPECT_GE(std::abs(angle), 3.0 - 1e-9) << "waypoint " << i << " goes the long way, through 0";
    EXPECT_LT(angle, M_PI) << "SO(2) values stay in [-pi, pi)";
  }
  EXPECT_TRUE(si->equalStates(path->getState(path->getStateCount() - 1), goal.get()));
}

TEST(Stomp, RefusesSpacesThatAreNotVectors) {
  EXPECT_EQ(Stomp::unsupportedSpace(ob::RealVectorStateSpace(3)), "");
  EXPECT_EQ(Stomp::unsupportedSpace(ob::SE2StateSpace()), "");
  EXPECT_NE(Stomp::unsupportedSpace(ob::SE3StateSpace()).find("vector joint space"), std::string::npos);

  const auto problem = test::rodWallProblem(false);  // SE(3)
  auto si = problem->makeSpaceInformation(1);
  auto pdef = problem->makeProblemDefinition(si, *problem->defaultQuery());
  auto planner = allocatePlanner("stomp", si);
  planner->setProblemDefinition(pdef);
  auto recorder = std::make_shared<RecordingOutputHandler>();
  ompl::msg::useOutputHandler(recorder.get());
  planner->setup();
  const auto status = planner->solve(ob::timedPlannerTerminationCondition(1.0));
  ompl::msg::restorePreviousOutputHandler();
  EXPECT_EQ(status, ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE) << status.asString();
  EXPECT_NE(recorder->errors.find("stomp needs a vector joint space"), std::string::npos) << recorder->errors;
  EXPECT_FALSE(pdef->getSolutionPath());
}

TEST(Stomp, DeclaresStompMoveitsParameters) {
  const auto problem = test::oneDiscProblem();
  auto planner = allocatePlanner("stomp", problem->makeSpaceInformation());
  auto& params = planner->params();
  for (const char* key :
       {"num_timesteps", "num_iterations", "num_iterations_after_valid", "num_rollouts", "max_rollouts",
        "exponentiated_cost_sensitivity", "control_cost_weight", "stddev", "epsilon_fraction"})
    EXPECT_TRUE(params.hasParam(key)) << key;
  auto value = [&](const std::string& key) { return std::stod(params[key].getValue()); };
  EXPECT_DOUBLE_EQ(value("num_timesteps"), 40);
  EXPECT_DOUBLE_EQ(value("num_iterations"), 50);
  EXPECT_DOUBLE_EQ(value("num_iterations_after_valid"), 0);
  EXPECT_DOUBLE_EQ(value("num_rollouts"), 10);
  EXPECT_DOUBLE_EQ(value("max_rollouts"), 100);
  EXPECT_DOUBLE_EQ(value("exponentiated_cost_sensitivity"), 10);
  EXPECT_DOUBLE_EQ(value("control_cost_weight"), 0);
  EXPECT_EQ(params["stddev"].getValue(), "auto");
  EXPECT_TRUE(params.setParam("stddev", "0.5"));
  EXPECT_TRUE(params.setParam("stddev", "0.5, 0.25"));
  EXPECT_FALSE(params.setParam("stddev", "0.5,0.25,1")) << "R^2 has two dimensions";
  EXPECT_FALSE(params.setParam("stddev", "-1"));
  EXPECT_FALSE(params.setParam("stddev", "wide"));
  EXPECT_FALSE(params.setParam("num_timesteps", "2"));
  EXPECT_FALSE(params.setParam("num_rollouts", "0"));
}

}  // namespace
}  // namespace rmpd
