// The planners on the project's narrow-passage problems: the faithful RMPD and cRMPD on narrow2d (the
// paper's 2D case), and crmpd-rrt on narrow2d, wallhole, corridor, the analytic rod wall and the
// shared Twistycool. Every returned path is re-validated by checkPathFinely (the scene itself, at a
// tenth of the planning resolution). Seeds are fixed; the success counts asserted are below what was
// measured (given in each comment), so that the tests check the planners still work, not luck.
#include <gtest/gtest.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>

#include <filesystem>
#include <map>

#include "common/planners/PlannerRegistry.h"
#include "common/planners/SeedablePlanner.h"
#include "common/problems/ProblemBuilder.h"
#include "common/problems/SceneLoader.h"
#include "common/tools/PathPostProcessor.h"
#include "tests/planners/TestScenes.h"

namespace rmpd {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

/** Solves `problem` with planner `name` and seed `seed`; returns "" when it found an exact solution
 * that passes the fine independent check, "unsolved" when it found none, or what failed the check. */
std::string solveAndCheck(const Problem& problem, const std::string& name, std::uint64_t seed, double seconds,
                          const std::map<std::string, std::string>& params = {}) {
  auto si = problem.makeSpaceInformation(seed);
  auto pdef = problem.makeProblemDefinition(si, *problem.defaultQuery());
  auto planner = allocatePlanner(name, si);
  dynamic_cast<SeedablePlanner&>(*planner).setLocalSeed(seed);
  if (!planner->params().setParams(params, false)) return "bad parameters";
  planner->setProblemDefinition(pdef);
  planner->setup();
  if (planner->solve(ob::timedPlannerTerminationCondition(seconds)) != ob::PlannerStatus::EXACT_SOLUTION)
    return "unsolved";
  // What a planner returns is checked at the planning resolution; the pipeline proves it before it
  // is reported (PathPostProcessor::certify), and that is what must hold up at the fine check.
  const auto certified = PathPostProcessor(si, seed).certify(*pdef->getSolutionPath()->as<og::PathGeometric>(),
                                                             ob::timedPlannerTerminationCondition(seconds));
  if (!certified.valid) return "not certified: " + certified.stage;
  return test::checkPathFinely(problem, si, certified.path, test::fineStep(problem, si));
}

unsigned countSolved(const Problem& problem, const std::string& name, unsigned seeds, double seconds,
                     const std::map<std::string, std::string>& params = {}) {
  unsigned solved = 0;
  for (unsigned seed = 1; seed <= seeds; ++seed) {
    const std::string result = solveAndCheck(problem, name, seed, seconds, params);
    if (result.empty())
      ++solved;
    else
      EXPECT_EQ(result, "unsolved") << name << " seed " << seed << " returned a path that fails the fine check";
  }
  return solved;
}

ProblemPtr builtin(const std::string& name) { return buildProblem(builtinScene(name)); }

std::string sharedFile(const std::string& relative) { return std::string(RMPD_SHARED_DIR) + "/" + relative; }

TEST(FaithfulPlanners, RmpdSolvesNarrow2dInMostSingleAttempts) {
  // Measured over seeds 1..20: 7/20 single attempts solve (every failure meets one colliding
  // displaced mid-point, which ends a faithful attempt).
  const auto problem = builtin("narrow2d");
  EXPECT_GE(countSolved(*problem, "rmpd", 20, 0.5), 4u);
}

TEST(FaithfulPlanners, CrmpdSolvesNarrow2dInSomeSingleAttempts) {
  // Measured over seeds 1..20: 4/20. Algorithm 2 returns its last mid-point, which after the final,
  // non-improving iteration is often back inside an obstacle; keep_best (returning the lowest-cost
  // state seen) raises this to 14/20.
  const auto problem = builtin("narrow2d");
  EXPECT_GE(countSolved(*problem, "crmpd", 20, 0.5), 2u);
  EXPECT_GE(countSolved(*problem, "crmpd", 20, 0.5, {{"keep_best", "1"}}), 10u);
}

TEST(CrmpdRrt, SolvesNarrow2d) {
  // Measured: 20/20 over seeds 1..20, median 0.4 ms.
  const auto problem = builtin("narrow2d");
  EXPECT_EQ(countSolved(*problem, "crmpd-rrt", 5, 2.0), 5u);
}

TEST(CrmpdRrt, SolvesTheRodWall) {
  const auto problem = test::rodWallProblem(true);
  EXPECT_EQ(countSolved(*problem, "crmpd-rrt", 3, 10.0), 3u);
}

TEST(CrmpdRrt, SolvesCorridor) {
  const auto problem = builtin("corridor");
  EXPECT_EQ(countSolved(*problem, "crmpd-rrt", 3, 10.0), 3u);
}

TEST(CrmpdRrt, SolvesWallhole) {
  const auto problem = builtin("wallhole");
  EXPECT_EQ(countSolved(*problem, "crmpd-rrt", 2, 20.0), 2u);
}

TEST(CrmpdRrt, SolvesTwistycool) {
  const std::string cfg = sharedFile("omplapp/3D/Twistycool.cfg");
  if (!std::filesystem::exists(cfg)) GTEST_SKIP() << cfg << " is absent (set RMPD_SHARED_DIR)";
  // Measured: 10/10 over seeds 1..10 with a 20 s limit, median 0.36 s (on a loaded machine).
  const auto problem = buildProblem(loadScene(cfg));
  EXPECT_EQ(countSolved(*problem, "crmpd-rrt", 3, 10.0), 3u);
}

}  // namespace
}  // namespace rmpd
