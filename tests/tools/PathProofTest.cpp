// The proof of motions on a mesh scene, end to end: the ContinuousMotionValidator against dense
// sampling, and post-processing's output against the validator itself and dense sampling. wallhole
// is built in: a crank-shaped robot through a small hole, where grazing motions are common.
#include <gtest/gtest.h>
#include <ompl/base/StateSampler.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include <cstdio>
#include <stdexcept>

#include "common/core/CertifiedMotions.h"
#include "common/core/ContinuousMotionValidator.h"
#include "common/core/CountingValidityChecker.h"
#include "common/problems/ProblemBuilder.h"
#include "common/problems/SceneLoader.h"
#include "common/tools/PathPostProcessor.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

constexpr int kDenseSamples = 400;

/** The smallest fraction along the motion at which a dense sample collides, or -1. */
double firstDenseCollision(const ob::SpaceInformation& si, const ob::State* a, const ob::State* b) {
  ob::State* work = si.allocState();
  double hit = -1.0;
  for (int k = 0; k <= kDenseSamples && hit < 0.0; ++k) {
    si.getStateSpace()->interpolate(a, b, static_cast<double>(k) / kDenseSamples, work);
    if (!si.isValid(work)) hit = static_cast<double>(k) / kDenseSamples;
  }
  si.freeState(work);
  return hit;
}

/** A valid state `a` and a valid state `b` near it (within 5 % of the space's extent). */
void sampleShortValidMotion(const ob::SpaceInformation& si, ob::StateSampler& sampler, ob::State* a, ob::State* b) {
  do sampler.sampleUniform(a);
  while (!si.isValid(a));
  do sampler.sampleUniformNear(b, a, 0.05 * si.getMaximumExtent());
  while (!si.isValid(b));
}

/** RRT-Connect's raw path for the problem's default query; empty when it found none. */
og::PathGeometric rrtConnectPath(const rmpd::Problem& problem, const ob::SpaceInformationPtr& si) {
  auto pdef = problem.makeProblemDefinition(si, *problem.defaultQuery());
  auto planner = std::make_shared<og::RRTConnect>(si);
  planner->setProblemDefinition(pdef);
  planner->setup();
  if (planner->solve(ob::timedPlannerTerminationCondition(120.0)) != ob::PlannerStatus::EXACT_SOLUTION)
    return og::PathGeometric(si);
  return *pdef->getSolutionPath()->as<og::PathGeometric>();
}

TEST(ContinuousMotionValidator, ProvesOnlyMotionsThatDenseSamplingFindsFree) {
  const auto problem = rmpd::buildProblem(rmpd::loadScene("wallhole"));
  const auto si = problem->makeSpaceInformation(3);
  const auto validator = rmpd::makeCertifyingMotionValidator(si.get());
  ASSERT_TRUE(std::dynamic_pointer_cast<rmpd::ContinuousMotionValidator>(validator));
  auto sampler = si->allocStateSampler();
  ob::State* a = si->allocState();
  ob::State* b = si->allocState();
  ob::State* last = si->allocState();
  int proved = 0, discreteOnly = 0;
  for (int i = 0; i < 600; ++i) {
    sampleShortValidMotion(*si, *sampler, a, b);
    const bool valid = validator->checkMotion(a, b);
    if (valid) {
      ++proved;
      EXPECT_LT(firstDenseCollision(*si, a, b), 0.0) << "motion " << i << " proved free but collides";
    } else if (si->checkMotion(a, b)) {
      ++discreteOnly;  // passed at the planning resolution, not proved: a graze or a real clip
    }
    // The last valid state of the advancement variant: everything before it is free.
    std::pair<ob::State*, double> lastValid{last, 0.0};
    const bool advanced = validator->checkMotion(a, b, lastValid);
    EXPECT_EQ(advanced, valid) << "the two variants disagree on motion " << i;
    if (!advanced) {
      const double hit = firstDenseCollision(*si, a, last);
      EXPECT_LT(hit, 0.0) << "motion " << i << ": the part before the last valid state collides at " << hit;
    }
  }
  for (auto* s : {a, b, last}) si->freeState(s);
  std::printf("[ continuous ] wallhole: %d of 600 short motions proved free, %d more passed only at the planning "
              "resolution\n",
              proved, discreteOnly);
  EXPECT_GT(proved, 100);
}

TEST(ContinuousMotionValidator, KeepsTheMarginOfTheValidityChecker) {
  const auto problem = rmpd::buildProblem(rmpd::loadScene("wallhole"));
  const double margin = 0.05;
  const auto si = problem->makeSpaceInformation(4, margin);
  const auto validator = rmpd::makeCertifyingMotionValidator(si.get());
  const auto* oracle = problem->scene()->clearanceOracle();
  auto sampler = si->allocStateSampler();
  ob::State* a = si->allocState();
  ob::State* b = si->allocState();
  ob::State* work = si->allocState();
  int proved = 0;
  for (int i = 0; i < 300; ++i) {
    sampleShortValidMotion(*si, *sampler, a, b);
    if (!validator->checkMotion(a, b)) continue;
    ++proved;
    for (int k = 0; k <= 100; ++k) {
      si->getStateSpace()->interpolate(a, b, k / 100.0, work);
      EXPECT_GT(oracle->distanceUpTo(work, 1.0), margin) << "motion " << i << " at " << k / 100.0;
    }
  }
  for (auto* s : {a, b, work}) si->freeState(s);
  EXPECT_GT(proved, 50);
}

TEST(PathPostProcessor, ProvesEveryMotionOfAMeshPath) {
  const auto problem = rmpd::buildProblem(rmpd::loadScene("wallhole"));
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const auto si = problem->makeSpaceInformation(seed);
    const auto raw = rrtConnectPath(*problem, si);
    ASSERT_GT(raw.getStateCount(), 1u);
    const auto result = rmpd::PathPostProcessor(si, seed).process(raw, ob::plannerNonTerminatingCondition());
    ASSERT_TRUE(result.valid) << result.stage;
    EXPECT_TRUE(result.proved);
    // The planning validator is back in place after post-processing.
    EXPECT_FALSE(std::dynamic_pointer_cast<rmpd::ContinuousMotionValidator>(si->getMotionValidator()));
    const auto proof = rmpd::makeCertifyingMotionValidator(si.get());
    for (std::size_t i = 0; i + 1 < result.path.getStateCount(); ++i) {
      EXPECT_TRUE(proof->checkMotion(result.path.getState(i), result.path.getState(i + 1))) << "motion " << i;
      EXPECT_LT(firstDenseCollision(*si, result.path.getState(i), result.path.getState(i + 1)), 0.0) << "motion " << i;
    }
  }
}

// The race's polish: a path post-processed on one instance's SpaceInformation, copied onto another's
// and improved there, keeps every motion proved; improve() refuses a path of another space, or none.
TEST(PathPostProcessor, ImprovesAProvedPathOnAnotherInstancesSpaceKeepingEveryMotionProved) {
  const auto problem = rmpd::buildProblem(rmpd::loadScene("wallhole"));
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const auto first = problem->makeSpaceInformation(seed);
    const auto raw = rrtConnectPath(*problem, first);
    ASSERT_GT(raw.getStateCount(), 1u);
    const auto processed =
        rmpd::PathPostProcessor(first, seed).process(raw, ob::plannerNonTerminatingCondition());
    ASSERT_TRUE(processed.valid) << processed.stage;

    const auto second = problem->makeSpaceInformation(seed + 100);
    og::PathGeometric copy(second);
    for (std::size_t i = 0; i < processed.path.getStateCount(); ++i) copy.append(processed.path.getState(i));
    const rmpd::PathPostProcessor polisher(second, seed + 100);
    EXPECT_THROW(polisher.improve(processed.path, ob::plannerNonTerminatingCondition()),
                 std::invalid_argument);
    EXPECT_THROW(polisher.improve(og::PathGeometric(second), ob::plannerNonTerminatingCondition()),
                 std::invalid_argument);
    const auto improved = polisher.improve(copy, ob::plannerNonTerminatingCondition());
    ASSERT_TRUE(improved.valid);
    EXPECT_TRUE(improved.proved);
    EXPECT_EQ(improved.path.getSpaceInformation(), second);
    const auto proof = rmpd::makeCertifyingMotionValidator(second.get());
    for (std::size_t i = 0; i + 1 < improved.path.getStateCount(); ++i) {
      EXPECT_TRUE(proof->checkMotion(improved.path.getState(i), improved.path.getState(i + 1)))
          << "motion " << i;
      EXPECT_LT(firstDenseCollision(*second, improved.path.getState(i), improved.path.getState(i + 1)), 0.0)
          << "motion " << i;
    }
    std::printf("[ improve ] wallhole seed %llu: length %.3f -> %.3f (%s)\n",
                static_cast<unsigned long long>(seed), processed.path.length(), improved.path.length(),
                improved.stage.c_str());
  }
}

TEST(ContinuousMotionValidator, RejectsUnprovedMotionsOnceItsStopConditionFires) {
  const auto problem = rmpd::buildProblem(rmpd::loadScene("wallhole"));
  const auto si = problem->makeSpaceInformation(3);
  const auto validator = std::dynamic_pointer_cast<rmpd::ContinuousMotionValidator>(
      rmpd::makeCertifyingMotionValidator(si.get()));
  ASSERT_TRUE(validator);
  bool stop = false;
  validator->setStopCondition([&stop] { return stop; });
  auto sampler = si->allocStateSampler();
  ob::State* a = si->allocState();
  ob::State* b = si->allocState();
  int proved = 0;
  for (int i = 0; i < 200; ++i) {
    sampleShortValidMotion(*si, *sampler, a, b);
    stop = false;
    if (!validator->checkMotion(a, b)) continue;
    ++proved;
    stop = true;
    const std::uint64_t queries = validator->queries();
    const std::uint64_t checks = rmpd::collisionChecks(*si);
    std::pair<ob::State*, double> lastValid{nullptr, 1.0};
    EXPECT_FALSE(validator->checkMotion(a, b)) << "motion " << i;
    EXPECT_FALSE(validator->checkMotion(a, b, lastValid)) << "motion " << i;
    EXPECT_EQ(lastValid.second, 0.0) << "nothing of it proved";
    EXPECT_EQ(validator->queries(), queries) << "no query once stopped";
    EXPECT_EQ(rmpd::collisionChecks(*si), checks) << "no screen either";
  }
  EXPECT_GT(proved, 20);
  si->freeState(a);
  si->freeState(b);
}

TEST(ContinuousMotionValidator, StopsAScreenUnderWayAtItsNextState) {
  // The stop condition fires after a few states of a long motion's screen: the screen ends there, the
  // motion is rejected, and the rest of its states are never checked (an arm's motion can have
  // thousands, and a post-processing's budget must not wait for them).
  const auto problem = rmpd::buildProblem(rmpd::loadScene("wallhole"));
  const auto si = problem->makeSpaceInformation(3);
  auto sampler = si->allocStateSampler();
  ob::State* a = si->allocState();
  ob::State* b = si->allocState();
  constexpr int kChecksBeforeStop = 3;
  int tested = 0;
  for (int i = 0; i < 500 && tested < 20; ++i) {
    sampleShortValidMotion(*si, *sampler, a, b);
    if (si->getStateSpace()->validSegmentCount(a, b) < 10 * kChecksBeforeStop) continue;
    const auto unstopped = rmpd::makeCertifyingMotionValidator(si.get());
    if (!unstopped->checkMotion(a, b)) continue;  // its screen would end early anyway
    ++tested;
    const auto validator = std::dynamic_pointer_cast<rmpd::ContinuousMotionValidator>(
        rmpd::makeCertifyingMotionValidator(si.get()));
    ASSERT_TRUE(validator);
    const std::uint64_t checks = rmpd::collisionChecks(*si);
    validator->setStopCondition([&si, checks] { return rmpd::collisionChecks(*si) >= checks + kChecksBeforeStop; });
    EXPECT_FALSE(validator->checkMotion(a, b)) << "motion " << i;
    EXPECT_EQ(rmpd::collisionChecks(*si), checks + kChecksBeforeStop) << "motion " << i;
    EXPECT_EQ(validator->queries(), 0u) << "no proof once stopped";
  }
  EXPECT_EQ(tested, 20);
  si->freeState(a);
  si->freeState(b);
}

TEST(PathPostProcessor, StopsProvingTheOperatorsMotionsAtTheBudget) {
  // Post-processing that may make only a few checks after the proof of the planner's path: the
  // budget fires in the middle of the shortcutting, and the operators end within a motion's screen of
  // it, with a valid, proved path. Without a budget, the same post-processing makes far more.
  const auto problem = rmpd::buildProblem(rmpd::loadScene("wallhole"));
  const auto si = problem->makeSpaceInformation(2);
  const auto raw = rrtConnectPath(*problem, si);
  ASSERT_GT(raw.getStateCount(), 1u);

  std::uint64_t provedAt = 0;
  const auto atProof = [&](const std::string& stage, const og::PathGeometric& /*path*/) {
    if (stage == rmpd::PathPostProcessor::kProvedStage) provedAt = rmpd::collisionChecks(*si);
  };
  const rmpd::PathPostProcessor processor(si, 2);
  const auto whole = processor.process(raw, ob::plannerNonTerminatingCondition(), atProof);
  ASSERT_TRUE(whole.valid);
  const std::uint64_t wholeAfterProof = rmpd::collisionChecks(*si) - provedAt;

  constexpr std::uint64_t kBudgetChecks = 20;
  const ob::PlannerTerminationCondition budget(
      [&] { return provedAt > 0 && rmpd::collisionChecks(*si) > provedAt + kBudgetChecks; });
  provedAt = 0;
  const auto cut = processor.process(raw, budget, atProof);
  ASSERT_TRUE(cut.valid) << cut.stage;
  EXPECT_TRUE(cut.proved);
  const std::uint64_t cutAfterProof = rmpd::collisionChecks(*si) - provedAt;
  std::printf("[ budget ] wallhole: %llu checks after the proof without a budget, %llu with a budget of %llu\n",
              static_cast<unsigned long long>(wholeAfterProof), static_cast<unsigned long long>(cutAfterProof),
              static_cast<unsigned long long>(kBudgetChecks));
  EXPECT_GT(wholeAfterProof, 10 * kBudgetChecks) << "the test needs a post-processing that outlasts the budget";
  // What a motion's screen at the planning resolution may still check once the budget has fired.
  EXPECT_LT(cutAfterProof, kBudgetChecks + 150) << "after " << wholeAfterProof << " without a budget";
  const auto proof = rmpd::makeCertifyingMotionValidator(si.get());
  for (std::size_t i = 0; i + 1 < cut.path.getStateCount(); ++i)
    EXPECT_TRUE(proof->checkMotion(cut.path.getState(i), cut.path.getState(i + 1))) << "motion " << i;
}

TEST(PathPostProcessor, GivesUpTheProofOfThePlannersPathAtTheBudget) {
  // A budget that fires a few checks into the proof of the planner's path: the proof fails as
  // "stopped" (the path is not proved, so not valid) within a motion's screen of it.
  const auto problem = rmpd::buildProblem(rmpd::loadScene("wallhole"));
  const auto si = problem->makeSpaceInformation(4);
  const auto raw = rrtConnectPath(*problem, si);
  ASSERT_GT(raw.getStateCount(), 1u);
  const rmpd::PathPostProcessor processor(si, 4);
  const std::uint64_t before = rmpd::collisionChecks(*si);
  ASSERT_TRUE(processor.certify(raw, ob::plannerNonTerminatingCondition()).valid);
  const std::uint64_t wholeProof = rmpd::collisionChecks(*si) - before;

  constexpr std::uint64_t kBudgetChecks = 5;
  const std::uint64_t start = rmpd::collisionChecks(*si);
  const ob::PlannerTerminationCondition budget([&] { return rmpd::collisionChecks(*si) > start + kBudgetChecks; });
  const auto stopped = processor.certify(raw, budget);
  EXPECT_FALSE(stopped.valid);
  EXPECT_EQ(stopped.stage, "stopped");
  EXPECT_GT(wholeProof, 10 * kBudgetChecks) << "the test needs a proof that outlasts the budget";
  EXPECT_LT(rmpd::collisionChecks(*si) - start, kBudgetChecks + 150) << "the whole proof took " << wholeProof;
}

TEST(PathPostProcessor, DoesNotPlanAroundAMotionThePlannerCheckRejects) {
  // Straight from the start to the goal through wallhole's wall: the proof fails, and so does the
  // planning-resolution check, so the path is reported invalid, not repaired by a detour.
  const auto problem = rmpd::buildProblem(rmpd::loadScene("wallhole"));
  const auto si = problem->makeSpaceInformation(5);
  const auto& query = *problem->defaultQuery();
  const og::PathGeometric straight(si, problem->toState(si, query.start).get(), problem->toState(si, query.goal).get());
  ASSERT_FALSE(si->checkMotion(straight.getState(0), straight.getState(1)));
  for (const auto& result : {rmpd::PathPostProcessor(si).certify(straight, ob::plannerNonTerminatingCondition()),
                             rmpd::PathPostProcessor(si).process(straight, ob::plannerNonTerminatingCondition())}) {
    EXPECT_FALSE(result.valid);
    EXPECT_EQ(result.stage, "invalid");
    EXPECT_NE(result.message.find("validity check"), std::string::npos) << result.message;
    EXPECT_EQ(result.path.getStateCount(), 2u);
  }
}

}  // namespace
