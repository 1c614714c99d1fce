#include <gtest/gtest.h>

#include <limits>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <vector>

#include "common/planners/PlannerRegistry.h"
#include "common/tools/ParallelPlanner.h"
#include "tests/tools/TestProblems.h"

namespace ob = ompl::base;

namespace {

using Clock = std::chrono::steady_clock;

const rmpd::Problem& narrow2d() {
  static const auto problem = rmpd::test::makeNarrow2dProblem();
  return *problem;
}

/** 100 x 100, free but for a closed square ring around (80, 80): the goal there is valid but
 * unreachable, so planners run until they are stopped. */
std::shared_ptr<rmpd::Problem> enclosedGoalProblem() {
  rmpd::OccupancyGrid grid;
  grid.width = grid.height = 100;
  grid.occupied.assign(100 * 100, 0);
  for (int y = 70; y < 90; ++y)
    for (int x = 70; x < 90; ++x)
      if (x < 72 || x >= 88 || y < 72 || y >= 88) grid.occupied[static_cast<std::size_t>(y) * 100 + x] = 1;
  return rmpd::test::makeBitmapProblem("enclosed", grid, rmpd::Query{{10, 10}, {80, 80}});
}

rmpd::PlanOptions options(const std::string& planner, unsigned instances, std::uint64_t seed) {
  rmpd::PlanOptions o;
  o.planner = planner;
  o.instances = instances;
  o.seed = seed;
  o.timeLimit = 10.0;
  // Every instance finishes: results reproducible from the seed (the race has its own test).
  o.raceGrace = std::numeric_limits<double>::infinity();
  return o;
}

void expectValidSolution(const rmpd::Problem& problem, const rmpd::PlanOutcome& outcome) {
  ASSERT_EQ(outcome.status, ob::PlannerStatus::EXACT_SOLUTION) << outcome.message;
  ASSERT_GE(outcome.path.size(), 2u);
  EXPECT_EQ(outcome.path.front(), problem.defaultQuery()->start);
  EXPECT_EQ(outcome.path.back(), problem.defaultQuery()->goal);
  EXPECT_TRUE(rmpd::test::fineCheck(problem, outcome.path, rmpd::test::kCellsPerCheck / 10.0));
}

TEST(ParallelPlanner, ReturnsTheBestOfItsInstances) {
  for (auto objective : {rmpd::Objective::LENGTH, rmpd::Objective::SMOOTHNESS}) {
    auto o = options("rrtconnect", 4, 11);
    o.objective = objective;
    const rmpd::PlanOutcome outcome = rmpd::planParallel(narrow2d(), *narrow2d().defaultQuery(), o);
    expectValidSolution(narrow2d(), outcome);
    ASSERT_EQ(outcome.instanceOutcomes.size(), 4u);
    EXPECT_EQ(outcome.instancesRun, 4u);
    ASSERT_GE(outcome.bestInstance, 0);
    const auto& best = outcome.instanceOutcomes[static_cast<std::size_t>(outcome.bestInstance)];
    EXPECT_EQ(outcome.path, best.path);
    EXPECT_EQ(outcome.length, best.length);
    EXPECT_EQ(outcome.qsmt, best.qsmt);
    std::uint64_t checks = 0;
    unsigned solved = 0;
    for (const auto& instance : outcome.instanceOutcomes) {
      checks += instance.collisionChecks;
      EXPECT_GT(instance.collisionChecks, 0u);
      if (!instance.solved) continue;
      ++solved;
      EXPECT_TRUE(rmpd::test::fineCheck(narrow2d(), instance.path, rmpd::test::kCellsPerCheck / 10.0));
      if (objective == rmpd::Objective::LENGTH)
        EXPECT_LE(outcome.length, instance.length);
      else
        EXPECT_LE(outcome.qsmt, instance.qsmt);
    }
    EXPECT_EQ(outcome.collisionChecks, checks);
    EXPECT_EQ(outcome.instancesSolved, solved);
    EXPECT_EQ(solved, 4u);
    // Independent instances: different seeds, different paths.
    EXPECT_NE(outcome.instanceOutcomes[0].seed, outcome.instanceOutcomes[1].seed);
    EXPECT_NE(outcome.instanceOutcomes[0].path, outcome.instanceOutcomes[1].path);
  }
}

// Samplers, planner RNG and post-processor are all seeded from the request's seed, so the whole
// outcome repeats, thread timing notwithstanding.
TEST(ParallelPlanner, SameSeedSameResult) {
  for (const std::string planner : {"rrtconnect", "rmpd", "crmpd"}) {
    if (!rmpd::isKnownPlanner(planner)) continue;
    const auto o = options(planner, 3, 42);
    const rmpd::PlanOutcome a = rmpd::planParallel(narrow2d(), *narrow2d().defaultQuery(), o);
    const rmpd::PlanOutcome b = rmpd::planParallel(narrow2d(), *narrow2d().defaultQuery(), o);
    EXPECT_EQ(a.status, b.status) << planner;
    EXPECT_EQ(a.path, b.path) << planner;
    EXPECT_EQ(a.collisionChecks, b.collisionChecks) << planner;
    ASSERT_EQ(a.instanceOutcomes.size(), b.instanceOutcomes.size());
    for (std::size_t i = 0; i < a.instanceOutcomes.size(); ++i) {
      EXPECT_EQ(a.instanceOutcomes[i].status, b.instanceOutcomes[i].status) << planner << " instance " << i;
      EXPECT_EQ(a.instanceOutcomes[i].path, b.instanceOutcomes[i].path) << planner << " instance " << i;
    }
    std::printf("%s x3 seed 42: %s, length %.1f, %llu checks\n", planner.c_str(), a.message.c_str(), a.length,
                static_cast<unsigned long long>(a.collisionChecks));
    if (planner == "rrtconnect") {
      const rmpd::PlanOutcome c =
          rmpd::planParallel(narrow2d(), *narrow2d().defaultQuery(), options(planner, 3, 43));
      EXPECT_NE(a.path, c.path);
    }
  }
}

TEST(ParallelPlanner, WithoutPostProcessingReturnsTheValidRawPath) {
  auto o = options("rrtconnect", 2, 3);
  o.postProcess = false;
  const rmpd::PlanOutcome outcome = rmpd::planParallel(narrow2d(), *narrow2d().defaultQuery(), o);
  expectValidSolution(narrow2d(), outcome);
  for (const auto& instance : outcome.instanceOutcomes) EXPECT_EQ(instance.stage, "raw");
}

TEST(ParallelPlanner, InvalidStartAndGoalStatuses) {
  const auto o = options("rrtconnect", 2, 1);
  struct Case {
    rmpd::Query query;
    ob::PlannerStatus::StatusType status;
    const char* text;
  };
  // (150, 250) and (250, 150) lie in the cluster's core, 70 cells off the diagonal.
  const Case cases[] = {
      {{{150, 250}, {380, 380}}, ob::PlannerStatus::INVALID_START, "start is in collision"},
      {{{-5, 20}, {380, 380}}, ob::PlannerStatus::INVALID_START, "start is out of bounds: x = -5 is outside [0, "},
      {{{20, 20}, {250, 150}}, ob::PlannerStatus::INVALID_GOAL, "goal is in collision"},
      {{{20, 20}, {380, 420}}, ob::PlannerStatus::INVALID_GOAL, "goal is out of bounds: y = 420"},
  };
  for (const auto& c : cases) {
    const rmpd::PlanOutcome outcome = rmpd::planParallel(narrow2d(), c.query, o);
    EXPECT_EQ(outcome.status, c.status) << outcome.message;
    EXPECT_NE(outcome.message.find(c.text), std::string::npos) << outcome.message;
    EXPECT_TRUE(outcome.path.empty());
  }
}

TEST(ParallelPlanner, BadOptionsThrowNamingTheProblem) {
  const auto& query = *narrow2d().defaultQuery();
  auto expectThrow = [&](const rmpd::PlanOptions& o, const rmpd::Query& q, const std::string& text) {
    try {
      rmpd::planParallel(narrow2d(), q, o);
      ADD_FAILURE() << "no error, expected one mentioning '" << text << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
  };
  expectThrow(options("no-such-planner", 1, 0), query, "no-such-planner");
  expectThrow(options("rrtconnect", 0, 0), query, "instances");
  expectThrow(options("rrtconnect", 1000, 0), query, "instances");
  auto o = options("rrtconnect", 1, 0);
  o.timeLimit = 0.0;
  expectThrow(o, query, "time limit");
  o = options("rrtconnect", 1, 0);
  o.params = {{"no_such_param", "1"}};
  expectThrow(o, query, "no_such_param");
  o.params = {{"range", "not-a-number"}};
  expectThrow(o, query, "range");
  expectThrow(options("rrtconnect", 1, 0), rmpd::Query{{1, 2, 3}, {4, 5}}, "start");
}

TEST(ParallelPlanner, PlannerParametersAreApplied) {
  auto o = options("rrtconnect", 1, 9);
  o.params = {{"range", "5"}};
  o.postProcess = false;
  const rmpd::PlanOutcome outcome = rmpd::planParallel(narrow2d(), *narrow2d().defaultQuery(), o);
  ASSERT_EQ(outcome.status, ob::PlannerStatus::EXACT_SOLUTION) << outcome.message;
  for (std::size_t i = 0; i + 1 < outcome.path.size(); ++i)
    EXPECT_LE(
        std::hypot(outcome.path[i + 1][0] - outcome.path[i][0], outcome.path[i + 1][1] - outcome.path[i][1]),
        5.0 + 1e-9);
}

TEST(ParallelPlanner, UnreachableGoalTimesOut) {
  const auto problem = enclosedGoalProblem();
  auto o = options("rrtconnect", 2, 1);
  o.timeLimit = 0.3;
  const rmpd::PlanOutcome outcome = rmpd::planParallel(*problem, *problem->defaultQuery(), o);
  EXPECT_EQ(outcome.status, ob::PlannerStatus::TIMEOUT) << outcome.message;
  EXPECT_EQ(outcome.instancesSolved, 0u);
  EXPECT_GT(outcome.collisionChecks, 0u);
}

TEST(ParallelPlanner, CancelStopsEveryInstanceWithAbort) {
  const auto problem = enclosedGoalProblem();
  auto o = options("rrtconnect", 2, 1);
  o.timeLimit = 120.0;
  const auto start = Clock::now();
  const ob::PlannerTerminationCondition cancel(
      [start] { return Clock::now() - start > std::chrono::milliseconds(300); });
  const rmpd::PlanOutcome outcome = rmpd::planParallel(*problem, *problem->defaultQuery(), o, cancel);
  EXPECT_EQ(outcome.status, ob::PlannerStatus::ABORT) << outcome.message;
  EXPECT_EQ(outcome.instancesSolved, 0u);
  // Not a timing assertion as such: without the cancel this would run for 96 s.
  EXPECT_LT(outcome.planningTime, 30.0);
}

/** 100 x 100 with a wall 30 cells thick across the middle, pierced by a tunnel one cell high: how
 * long RRT-Connect takes to thread it varies a lot from seed to seed. */
std::shared_ptr<rmpd::Problem> tunnelProblem() {
  rmpd::OccupancyGrid grid;
  grid.width = grid.height = 100;
  grid.occupied.assign(100 * 100, 0);
  for (int y = 0; y < 100; ++y)
    for (int x = 35; x < 65; ++x)
      if (y != 80) grid.occupied[static_cast<std::size_t>(y) * 100 + x] = 1;
  return rmpd::test::makeBitmapProblem("tunnel", grid, rmpd::Query{{10, 20}, {90, 20}});
}

std::uint64_t planningChecks(const rmpd::InstanceOutcome& o) {
  return o.collisionChecks - o.postProcessingChecks;
}

// RRT-Connect's search is a function of its seed, so an instance stopped early has done a strict
// prefix of its unstopped run: fewer checks. With seed 4 the instances' unstopped runs differ ~17x in
// checks (and ~300x in time), so in "first solution wins" mode the slow one must be stopped.
TEST(ParallelPlanner, FirstSolutionWinsStopsTheOthers) {
  const auto problem = tunnelProblem();
  auto o = options("rrtconnect", 4, 4);
  o.timeLimit = 60.0;
  const rmpd::PlanOutcome all = rmpd::planParallel(*problem, *problem->defaultQuery(), o);
  ASSERT_EQ(all.instancesSolved, 4u) << all.message;
  std::size_t slowest = 0, fastest = 0;
  for (std::size_t i = 0; i < all.instanceOutcomes.size(); ++i) {
    if (planningChecks(all.instanceOutcomes[i]) > planningChecks(all.instanceOutcomes[slowest])) slowest = i;
    if (planningChecks(all.instanceOutcomes[i]) < planningChecks(all.instanceOutcomes[fastest])) fastest = i;
  }
  ASSERT_GT(planningChecks(all.instanceOutcomes[slowest]), 10 * planningChecks(all.instanceOutcomes[fastest]))
      << "the seed no longer gives instances of very different difficulty";

  o.raceGrace = 0.0;
  const rmpd::PlanOutcome first = rmpd::planParallel(*problem, *problem->defaultQuery(), o);
  expectValidSolution(*problem, first);
  EXPECT_LT(first.instancesSolved, 4u) << first.message;
  const auto& stopped = first.instanceOutcomes[slowest];
  EXPECT_FALSE(stopped.solved);
  // Stopped by the runner: RRT-Connect reports a timeout, or its best approximate path.
  EXPECT_TRUE(stopped.status == ob::PlannerStatus::TIMEOUT ||
              stopped.status == ob::PlannerStatus::APPROXIMATE_SOLUTION)
      << ob::PlannerStatus(stopped.status).asString();
  EXPECT_LT(planningChecks(stopped), planningChecks(all.instanceOutcomes[slowest]));
  EXPECT_TRUE(stopped.stoppedByRace);
  EXPECT_NE(first.message.find("stopped by the race"), std::string::npos) << first.message;
  for (const auto& instance : first.instanceOutcomes) EXPECT_NE(instance.status, ob::PlannerStatus::CRASH);
}

// With a grace, the instances done before it is over post-process the leading path again: on the
// narrow map some polish wins within a few seeds, and every path is valid and the best is returned.
TEST(ParallelPlanner, InstancesDoneWithinTheGracePolishTheLeadingPath) {
  unsigned polishedAnswers = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    auto o = options("crmpd-rrt", 2, seed);
    o.raceGrace = 1.0;
    const rmpd::PlanOutcome outcome = rmpd::planParallel(narrow2d(), *narrow2d().defaultQuery(), o);
    expectValidSolution(narrow2d(), outcome);
    ASSERT_GE(outcome.bestInstance, 0);
    for (std::size_t i = 0; i < outcome.instanceOutcomes.size(); ++i) {
      const auto& instance = outcome.instanceOutcomes[i];
      if (instance.path.empty()) continue;
      EXPECT_TRUE(rmpd::test::fineCheck(narrow2d(), instance.path, rmpd::test::kCellsPerCheck / 10.0));
      EXPECT_LE(outcome.length, instance.length);
      if (instance.polishedFrom < 0) continue;
      EXPECT_LT(instance.polishedFrom, 2);
      EXPECT_NE(instance.stage, "proved") << "a polish is kept only when it changed the path";
    }
    const auto& best = outcome.instanceOutcomes[static_cast<std::size_t>(outcome.bestInstance)];
    if (best.polishedFrom < 0) continue;
    ++polishedAnswers;
    EXPECT_NE(outcome.message.find("polished from instance " + std::to_string(best.polishedFrom)),
              std::string::npos)
        << outcome.message;
    EXPECT_NE(outcome.message.find("polished the leading path"), std::string::npos) << outcome.message;
  }
  EXPECT_GT(polishedAnswers, 0u);
}

// Neither one instance, nor a race without a grace, nor one where every instance finishes polishes.
TEST(ParallelPlanner, NoPolishWithOneInstanceOrWithoutAFiniteGrace) {
  auto single = options("crmpd-rrt", 1, 3);
  single.raceGrace = 1.0;
  auto noGrace = options("crmpd-rrt", 2, 3);
  noGrace.raceGrace = 0.0;
  const auto everyInstance = options("crmpd-rrt", 2, 3);  // an infinite grace
  for (const auto& o : {single, noGrace, everyInstance}) {
    const rmpd::PlanOutcome outcome = rmpd::planParallel(narrow2d(), *narrow2d().defaultQuery(), o);
    expectValidSolution(narrow2d(), outcome);
    for (const auto& instance : outcome.instanceOutcomes)
      EXPECT_EQ(instance.polishedFrom, -1) << outcome.message;
  }
}

// Plain RRT reports APPROXIMATE_SOLUTION when it runs out of time: not a solution.
TEST(ParallelPlanner, ApproximateSolutionsDoNotCount) {
  const auto problem = enclosedGoalProblem();
  auto o = options("rrt", 2, 1);
  o.timeLimit = 0.3;
  const rmpd::PlanOutcome outcome = rmpd::planParallel(*problem, *problem->defaultQuery(), o);
  EXPECT_EQ(outcome.status, ob::PlannerStatus::TIMEOUT) << outcome.message;
  EXPECT_TRUE(outcome.path.empty());
  for (const auto& instance : outcome.instanceOutcomes) {
    EXPECT_EQ(instance.status, ob::PlannerStatus::APPROXIMATE_SOLUTION);
    EXPECT_FALSE(instance.solved);
  }
}

/** The narrow2d bitmap whose collision check throws after a number of calls: a planner that crashes. */
class ThrowingScene : public rmpd::Scene {
 public:
  explicit ThrowingScene(rmpd::OccupancyGrid grid) : inner_(std::move(grid)) {}
  bool isCollisionFree(const ob::State* state) const override {
    if (calls_.fetch_add(1) > 2000) throw std::runtime_error("boom: the scene failed");
    return inner_.isCollisionFree(state);
  }
  double signedClearance(const ob::State* state) const override { return inner_.signedClearance(state); }

 private:
  rmpd::BitmapScene inner_;
  mutable std::atomic<int> calls_{0};
};

TEST(ParallelPlanner, AThrowingPlannerIsReportedAsCrash) {
  const rmpd::SceneDescription desc = rmpd::makeNarrow2dScene();
  const rmpd::Problem problem("throwing", rmpd::SpaceKind::R2, {0, 0}, {400, 400},
                              std::make_shared<ThrowingScene>(desc.bitmap), desc.defaultQuery,
                              narrow2d().resolution());
  const rmpd::PlanOutcome outcome =
      rmpd::planParallel(problem, *desc.defaultQuery, options("rrtconnect", 2, 1));
  EXPECT_EQ(outcome.status, ob::PlannerStatus::CRASH) << outcome.message;
  EXPECT_NE(outcome.message.find("boom"), std::string::npos) << outcome.message;
}

// The observer hears every instance: a first solution, its stages, its end; the paths it is given
// are valid, each shorter than the one before; the last event counts every solved instance.
TEST(ParallelPlanner, TheObserverHearsEachInstanceAndOnlyImprovingPaths) {
  std::vector<rmpd::PlanEvent> events;
  rmpd::PlanOptions o = options("crmpd-rrt", 3, 17);
  o.observer = [&events](const rmpd::PlanEvent& e) { events.push_back(e); };  // one call at a time
  const rmpd::PlanOutcome outcome = rmpd::planParallel(narrow2d(), *narrow2d().defaultQuery(), o);
  expectValidSolution(narrow2d(), outcome);
  ASSERT_FALSE(events.empty());
  std::vector<int> firsts(3, 0), ends(3, 0);
  double lastLength = std::numeric_limits<double>::infinity();
  double lastElapsed = 0.0;
  for (const auto& e : events) {
    ASSERT_LT(e.instance, 3u);
    EXPECT_EQ(e.instances, 3u);
    EXPECT_GE(e.elapsed, lastElapsed);
    lastElapsed = e.elapsed;
    if (e.kind == rmpd::PlanEvent::Kind::FIRST_SOLUTION) ++firsts[e.instance];
    if (e.kind == rmpd::PlanEvent::Kind::INSTANCE_FINISHED || e.kind == rmpd::PlanEvent::Kind::INSTANCE_FAILED)
      ++ends[e.instance];
    if (e.kind == rmpd::PlanEvent::Kind::STAGE_DONE) {
      EXPECT_FALSE(e.stage.empty());
    }
    if (e.path.empty()) continue;
    EXPECT_EQ(e.kind, rmpd::PlanEvent::Kind::STAGE_DONE);
    EXPECT_LT(e.length, lastLength);
    lastLength = e.length;
    EXPECT_TRUE(rmpd::test::fineCheck(narrow2d(), e.path, rmpd::test::kCellsPerCheck / 10.0));
  }
  for (unsigned i = 0; i < 3; ++i) {
    EXPECT_EQ(firsts[i], 1) << "instance " << i;
    EXPECT_EQ(ends[i], 1) << "instance " << i;
  }
  EXPECT_EQ(events.back().instancesSolved, outcome.instancesSolved);
  // The best path streamed is the one returned: every instance finished (no race grace), and
  // smoothing does not lengthen a path in the plane.
  EXPECT_NEAR(lastLength, outcome.length, 1e-9 * outcome.length);
}

// An observer that throws loses its events, not the plan.
TEST(ParallelPlanner, AThrowingObserverDoesNotStopThePlan) {
  rmpd::PlanOptions o = options("crmpd-rrt", 2, 5);
  o.observer = [](const rmpd::PlanEvent&) { throw std::runtime_error("observer failed"); };
  expectValidSolution(narrow2d(), rmpd::planParallel(narrow2d(), *narrow2d().defaultQuery(), o));
}

}  // namespace
