// pathClearance() against exact FCL distances sampled densely along the same path: no dense sample
// is closer than its proved lower bound, and its value is within the tolerance of the dense minimum,
// on one thread and on two.
#include <gtest/gtest.h>
#include <ompl/base/StateSampler.h>

#include <algorithm>
#include <limits>

#include "common/core/ClearanceOracle.h"
#include "common/core/Scene.h"
#include "common/problems/ProblemBuilder.h"
#include "common/problems/SceneLoader.h"
#include "common/tools/PathClearance.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

constexpr int kDenseSamples = 2000;  // a motion

/** The smallest exact distance over `samples` evenly spaced states of every motion of `path`. */
double denseMinimum(const og::PathGeometric& path, const rmpd::ClearanceOracle& oracle) {
  const auto& si = path.getSpaceInformation();
  ob::State* work = si->allocState();
  double smallest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
    for (int k = 0; k <= kDenseSamples; ++k) {
      si->getStateSpace()->interpolate(path.getState(i), path.getState(i + 1), static_cast<double>(k) / kDenseSamples,
                                       work);
      smallest = std::min(smallest, oracle.distanceUpTo(work, std::numeric_limits<double>::infinity()));
    }
  si->freeState(work);
  return smallest;
}

TEST(PathClearance, IsAttainedAndNoDenseSampleComesCloserThanItsLowerBound) {
  const auto problem = rmpd::buildProblem(rmpd::loadScene("wallhole"));
  const rmpd::ClearanceOracle* oracle = problem->scene()->clearanceOracle();
  ASSERT_NE(oracle, nullptr);
  const auto si = problem->makeSpaceInformation(11);
  auto sampler = si->allocStateSampler();
  ob::State* a = si->allocState();
  ob::State* b = si->allocState();
  int paths = 0;
  for (int attempt = 0; attempt < 200 && paths < 20; ++attempt) {
    // Short free paths of three states whose motions pass the planners' check: many pass close to a wall.
    og::PathGeometric path(si);
    do sampler->sampleUniform(a);
    while (!si->isValid(a));
    path.append(a);
    bool free = true;
    for (int k = 0; k < 2 && free; ++k) {
      sampler->sampleUniformNear(b, path.getState(path.getStateCount() - 1), 0.1 * si->getMaximumExtent());
      free = si->isValid(b) && si->checkMotion(path.getState(path.getStateCount() - 1), b);
      path.append(b);
    }
    if (!free) continue;
    ++paths;
    const double dense = denseMinimum(path, *oracle);
    // One thread, and the two motions shared out between two (the parallel runner's way).
    for (const unsigned threads : {1u, 2u}) {
      const auto clearance = rmpd::pathClearance(path, std::nullopt, rmpd::kPathClearanceMaxQueries, threads);
      ASSERT_TRUE(clearance.has_value());
      const double tolerance = std::max(1e-4 * oracle->lengthScale(), 0.01 * clearance->value);
      EXPECT_LE(clearance->lowerBound, dense + 1e-12)
          << "path " << paths << ", " << threads << " threads: a dense sample is closer than the bound";
      // The value is a distance the robot comes to, so at least the true minimum, and at most the
      // tolerance above it; the dense minimum lies in between too.
      EXPECT_LE(clearance->value - dense, tolerance + 1e-12)
          << "path " << paths << ", " << threads << " threads: not the smallest distance";
      EXPECT_LE(clearance->value - clearance->lowerBound, tolerance + 1e-12) << "path " << paths;
      EXPECT_GE(clearance->value, 0.0);
    }
  }
  si->freeState(a);
  si->freeState(b);
  EXPECT_GE(paths, 10) << "too few free paths to say anything";
}

TEST(PathClearance, IsEmptyWithoutDistanceQueries) {
  const auto problem = rmpd::buildProblem(rmpd::loadScene("narrow2d"));
  const auto si = problem->makeSpaceInformation(1);
  og::PathGeometric path(si);
  ob::State* s = si->allocState();
  si->allocStateSampler()->sampleUniform(s);
  path.append(s);
  si->freeState(s);
  EXPECT_FALSE(rmpd::pathClearance(path).has_value());
}

}  // namespace
