#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/util/RandomNumbers.h>

#include <memory>

#include "common/bitmap/BitmapScene.h"
#include "common/core/CountingValidityChecker.h"
#include "common/core/Problem.h"

namespace ob = ompl::base;

namespace {

// A 40 x 40 grid of cell size 0.5 with random obstacle cells (about one in five).
std::shared_ptr<rmpd::Problem> randomGridProblem(std::uint_fast32_t seed) {
  rmpd::OccupancyGrid grid;
  grid.width = 40;
  grid.height = 40;
  grid.cellSize = 0.5;
  grid.originX = -3.0;
  grid.originY = 2.0;
  ompl::RNG rng(seed);
  for (int i = 0; i < grid.width * grid.height; ++i) grid.occupied.push_back(rng.uniform01() < 0.2 ? 1 : 0);
  auto scene = std::make_shared<rmpd::BitmapScene>(grid);
  return std::make_shared<rmpd::Problem>("grid", rmpd::SpaceKind::R2, std::vector<double>{-3.0, 2.0},
                                         std::vector<double>{17.0, 22.0}, scene, std::nullopt, 0.5 * 0.5 / 20.0);
}

// The reference: the segment sampled every 1/2000 of a cell.
bool denselyFree(const rmpd::Scene& scene, const ob::SpaceInformationPtr& si, const ob::State* a, const ob::State* b) {
  const double cells = si->distance(a, b) / 0.5;
  const int n = std::max(1, static_cast<int>(cells * 2000.0));
  ob::ScopedState<> work(si);
  for (int j = 0; j <= n; ++j) {
    si->getStateSpace()->interpolate(a, b, static_cast<double>(j) / n, work.get());
    if (!si->satisfiesBounds(work.get()) || !scene.isCollisionFree(work.get())) return false;
  }
  return true;
}

TEST(GridMotionValidator, AgreesWithADenseCheckAndNeverMissesACollision) {
  auto problem = randomGridProblem(7);
  auto si = problem->makeSpaceInformation(1);
  auto sampler = si->allocStateSampler();
  ob::ScopedState<> a(si), b(si), last(si);
  int checked = 0, disagreements = 0;
  for (int i = 0; i < 4000; ++i) {
    sampler->sampleUniform(a.get());
    sampler->sampleUniformNear(b.get(), a.get(), 4.0);
    si->enforceBounds(b.get());
    if (!si->isValid(a.get())) continue;
    ++checked;
    const bool exact = si->checkMotion(a.get(), b.get());
    const bool dense = denselyFree(*problem->scene(), si, a.get(), b.get());
    // A collision the dense check sees is a collision the exact traversal must see.
    if (!dense) {
      EXPECT_FALSE(exact);
    }
    if (exact != dense) ++disagreements;  // only clips thinner than 1/2000 of a cell
    std::pair<ob::State*, double> lastValid{last.get(), 0.0};
    EXPECT_EQ(si->checkMotion(a.get(), b.get(), lastValid), exact);
    if (!exact) {
      EXPECT_TRUE(denselyFree(*problem->scene(), si, a.get(), last.get()));
    }
  }
  EXPECT_GT(checked, 1000);
  EXPECT_LE(disagreements, checked / 100);
}

TEST(GridMotionValidator, CountsItsCellChecks) {
  auto problem = randomGridProblem(3);
  auto si = problem->makeSpaceInformation(1);
  ob::ScopedState<> a(si), b(si);
  a[0] = -2.9;
  a[1] = 2.1;
  b[0] = -2.9;
  b[1] = 2.1;
  const auto before = rmpd::collisionChecks(*si);
  si->checkMotion(a.get(), b.get());  // within one cell: nothing to check beyond s1's cell
  EXPECT_EQ(rmpd::collisionChecks(*si), before);
}

}  // namespace
