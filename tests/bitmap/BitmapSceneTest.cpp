#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "common/bitmap/BitmapScene.h"
#include "common/bitmap/DistanceTransform.h"
#include "common/bitmap/Narrow2dMap.h"

namespace {

rmpd::OccupancyGrid randomGrid(int width, int height, double density, unsigned seed) {
  std::mt19937 rng(seed);
  std::bernoulli_distribution obstacle(density);
  rmpd::OccupancyGrid grid;
  grid.width = width;
  grid.height = height;
  grid.cellSize = 0.25;
  grid.originX = -3.0;
  grid.originY = 1.5;
  grid.occupied.resize(static_cast<std::size_t>(width) * height);
  for (auto& c : grid.occupied) c = obstacle(rng) ? 1 : 0;
  return grid;
}

// Brute force over all cell pairs of the definition in BitmapScene.cpp: distance between centres to
// the nearest cell of the other kind (cells just outside the grid count as obstacles), minus half a
// cell, in world units, positive on obstacles.
double bruteForceClearance(const rmpd::OccupancyGrid& grid, int ix, int iy) {
  const bool occupied = grid.isOccupied(ix, iy);
  double best = std::numeric_limits<double>::infinity();
  for (int y = -1; y <= grid.height; ++y)
    for (int x = -1; x <= grid.width; ++x) {
      const bool outside = x < 0 || y < 0 || x >= grid.width || y >= grid.height;
      if (outside && occupied) continue;  // outside cells are obstacles, never the nearest free cell
      const bool other = outside ? true : grid.isOccupied(x, y) != occupied;
      if (other) best = std::min(best, std::hypot(x - ix, y - iy));
    }
  if (std::isinf(best)) best = grid.width + grid.height;
  return (occupied ? 1.0 : -1.0) * (best - 0.5) * grid.cellSize;
}

TEST(DistanceTransform, MatchesBruteForceOnRandomGrids) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const rmpd::OccupancyGrid grid = randomGrid(37, 23, 0.15 + 0.2 * seed, seed);
    const std::vector<double> d2 = rmpd::squaredDistanceTransform(grid.occupied, grid.width, grid.height, 1);
    for (int iy = 0; iy < grid.height; ++iy)
      for (int ix = 0; ix < grid.width; ++ix) {
        double best = std::numeric_limits<double>::infinity();
        for (int y = 0; y < grid.height; ++y)
          for (int x = 0; x < grid.width; ++x)
            if (grid.isOccupied(x, y))
              best = std::min(best, double((x - ix) * (x - ix) + (y - iy) * (y - iy)));
        ASSERT_EQ(d2[static_cast<std::size_t>(iy) * grid.width + ix], best) << "cell " << ix << "," << iy;
      }
  }
}

TEST(DistanceTransform, NoSitesIsInfinite) {
  const std::vector<std::uint8_t> none(12, 0);
  for (double d : rmpd::squaredDistanceTransform(none, 4, 3, 1)) EXPECT_TRUE(std::isinf(d));
}

TEST(BitmapScene, ClearanceIsExactAgainstBruteForce) {
  for (unsigned seed : {7u, 8u}) {
    const rmpd::OccupancyGrid grid = randomGrid(31, 19, 0.3, seed);
    const rmpd::BitmapScene scene(grid);
    for (int iy = 0; iy < grid.height; ++iy)
      for (int ix = 0; ix < grid.width; ++ix)
        ASSERT_NEAR(scene.cellClearance(ix, iy), bruteForceClearance(grid, ix, iy), 1e-5)
            << "cell " << ix << "," << iy;
  }
}

TEST(BitmapScene, EmptyAndFullGrids) {
  rmpd::OccupancyGrid grid;
  grid.width = 9;
  grid.height = 5;
  grid.occupied.assign(45, 0);
  const rmpd::BitmapScene empty(grid);
  // Free everywhere: the grid's edge is the nearest obstacle.
  EXPECT_DOUBLE_EQ(empty.signedClearanceAt(4.5, 2.5), -2.5);
  EXPECT_DOUBLE_EQ(empty.signedClearanceAt(0.2, 2.5), -0.5);
  grid.occupied.assign(45, 1);
  const rmpd::BitmapScene full(grid);
  EXPECT_GT(full.signedClearanceAt(4.5, 2.5), 0.0);
  EXPECT_FALSE(full.isCollisionFreeAt(4.5, 2.5));
}

TEST(BitmapScene, OutsideTheGridCollidesWithPositiveClearance) {
  const rmpd::BitmapScene scene(randomGrid(10, 10, 0.0, 1));  // all free; extent [-3, -0.5] x [1.5, 4]
  EXPECT_TRUE(scene.isCollisionFreeAt(-3.0, 1.5));
  EXPECT_FALSE(scene.isCollisionFreeAt(-0.5, 2.0));  // the upper edge belongs to the next, outside cell
  EXPECT_GT(scene.signedClearanceAt(-0.5, 2.0), 0.0);
  EXPECT_FALSE(scene.isCollisionFreeAt(-3.01, 2.0));
  EXPECT_NEAR(scene.signedClearanceAt(-4.0, 2.0), 1.0 + 0.125, 1e-12);
  EXPECT_GT(scene.signedClearanceAt(-4.0, 2.0), scene.signedClearanceAt(-3.5, 2.0));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(scene.isCollisionFreeAt(nan, 2.0));
  EXPECT_GT(scene.signedClearanceAt(nan, 2.0), 0.0);
  EXPECT_FALSE(scene.isCollisionFreeAt(std::numeric_limits<double>::infinity(), 2.0));
  EXPECT_GT(scene.signedClearanceAt(1e300, -1e300), 0.0);
}

TEST(BitmapScene, MalformedGridIsRejected) {
  rmpd::OccupancyGrid grid;
  grid.width = 3;
  grid.height = 3;
  grid.occupied.assign(8, 0);
  EXPECT_THROW(rmpd::BitmapScene{grid}, std::invalid_argument);
}

// The clearance sign must be the collision status, on every point: checked on uniformly random
// points over the grid and a margin around it, through OMPL states as the planners query it.
TEST(BitmapScene, SignAgreesWithCollisionOnNarrow2d) {
  const rmpd::BitmapScene scene(rmpd::makeNarrow2dScene().bitmap);
  auto space = std::make_shared<ompl::base::RealVectorStateSpace>(2);
  ompl::base::ScopedState<ompl::base::RealVectorStateSpace> state(space);
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> coordinate(-20.0, rmpd::kNarrow2dSize + 20.0);
  const int samples = 200000;
  int agree = 0, colliding = 0;
  for (int i = 0; i < samples; ++i) {
    state[0] = coordinate(rng);
    state[1] = coordinate(rng);
    const bool free = scene.isCollisionFree(state.get());
    const double clearance = scene.signedClearance(state.get());
    if (free == (clearance < 0.0)) ++agree;
    if (!free) ++colliding;
  }
  const double agreement = 100.0 * agree / samples;
  std::printf("narrow2d clearance sign agreement: %.4f%% of %d random points (%.1f%% colliding)\n", agreement,
              samples, 100.0 * colliding / samples);
  EXPECT_EQ(agree, samples);
}

}  // namespace
