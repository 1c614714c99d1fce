#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <functional>

#include "common/bitmap/BitmapScene.h"
#include "common/bitmap/Narrow2dMap.h"

namespace {

constexpr double kCentre = rmpd::kNarrow2dSize / 2.0;

double diagonalU(double x, double y) {
  return ((x - kCentre) + (y - kCentre)) / M_SQRT2;
}
double diagonalV(double x, double y) {
  return ((y - kCentre) - (x - kCentre)) / M_SQRT2;
}

// Whether the start's cell reaches the goal's cell through 4-connected free cells that `allowed`
// accepts (a cell is given by its centre).
bool connected(const rmpd::OccupancyGrid& grid, const std::function<bool(double, double)>& allowed) {
  const int n = grid.width;
  std::vector<char> seen(grid.occupied.size(), 0);
  std::deque<int> queue;
  const int start = static_cast<int>(rmpd::kNarrow2dStart[1]) * n + static_cast<int>(rmpd::kNarrow2dStart[0]);
  const int goal = static_cast<int>(rmpd::kNarrow2dGoal[1]) * n + static_cast<int>(rmpd::kNarrow2dGoal[0]);
  queue.push_back(start);
  seen[start] = 1;
  while (!queue.empty()) {
    const int c = queue.front();
    queue.pop_front();
    if (c == goal) return true;
    const int x = c % n, y = c / n;
    const int next[4][2] = {{x + 1, y}, {x - 1, y}, {x, y + 1}, {x, y - 1}};
    for (const auto& p : next) {
      if (p[0] < 0 || p[1] < 0 || p[0] >= n || p[1] >= grid.height) continue;
      const int i = p[1] * n + p[0];
      if (seen[i] || grid.occupied[i] || !allowed(p[0] + 0.5, p[1] + 0.5)) continue;
      seen[i] = 1;
      queue.push_back(i);
    }
  }
  return false;
}

TEST(Narrow2dMap, IsDeterministicAndValid) {
  const rmpd::SceneDescription a = rmpd::makeNarrow2dScene();
  const rmpd::SceneDescription b = rmpd::makeNarrow2dScene();
  EXPECT_EQ(a.bitmap.occupied, b.bitmap.occupied);
  EXPECT_EQ(a.name, "narrow2d");
  EXPECT_EQ(a.space, rmpd::SpaceKind::R2);
  EXPECT_NO_THROW(a.validate());
  ASSERT_TRUE(a.defaultQuery.has_value());
  EXPECT_EQ(a.bitmap.width, rmpd::kNarrow2dSize);
  EXPECT_EQ(a.bitmap.height, rmpd::kNarrow2dSize);
}

TEST(Narrow2dMap, DefaultQueryIsValidAndTheStraightLineCollides) {
  const rmpd::SceneDescription desc = rmpd::makeNarrow2dScene();
  const rmpd::BitmapScene scene(desc.bitmap);
  const auto& q = *desc.defaultQuery;
  EXPECT_TRUE(scene.isCollisionFreeAt(q.start[0], q.start[1]));
  EXPECT_TRUE(scene.isCollisionFreeAt(q.goal[0], q.goal[1]));
  // Start near the bottom-left corner, goal near the top-right one.
  EXPECT_LT(q.start[0] + q.start[1], 0.2 * rmpd::kNarrow2dSize);
  EXPECT_GT(q.goal[0] + q.goal[1], 1.8 * rmpd::kNarrow2dSize);
  int colliding = 0;
  const int steps = 10000;
  for (int i = 0; i <= steps; ++i) {
    const double t = double(i) / steps;
    if (!scene.isCollisionFreeAt(q.start[0] + t * (q.goal[0] - q.start[0]),
                                 q.start[1] + t * (q.goal[1] - q.start[1])))
      ++colliding;
  }
  EXPECT_GT(colliding, 0);
}

TEST(Narrow2dMap, PassageCentreLineIsFreeAndThePassageIsNarrow) {
  const rmpd::SceneDescription desc = rmpd::makeNarrow2dScene();
  const rmpd::BitmapScene scene(desc.bitmap);
  const double uStart = diagonalU(rmpd::kNarrow2dStart[0], rmpd::kNarrow2dStart[1]);
  const double uGoal = diagonalU(rmpd::kNarrow2dGoal[0], rmpd::kNarrow2dGoal[1]);
  for (double u = uStart; u <= uGoal; u += 0.05) {
    const double v = rmpd::narrow2dPassageOffset(u);
    const double x = kCentre + (u - v) / M_SQRT2, y = kCentre + (u + v) / M_SQRT2;
    ASSERT_TRUE(scene.isCollisionFreeAt(x, y)) << "passage blocked at u = " << u;
  }
  // Inside the cluster, every free cell near the diagonal is in the passage: it is a few cells wide.
  const auto& grid = desc.bitmap;
  for (int iy = 0; iy < grid.height; ++iy)
    for (int ix = 0; ix < grid.width; ++ix) {
      const double u = diagonalU(ix + 0.5, iy + 0.5), v = diagonalV(ix + 0.5, iy + 0.5);
      if (std::abs(u) < 140 && std::abs(v) < 60 && !grid.isOccupied(ix, iy)) {
        ASSERT_LE(std::abs(v - rmpd::narrow2dPassageOffset(u)), rmpd::kNarrow2dPassageHalfWidth + 1e-9)
            << "free cell " << ix << "," << iy << " outside the passage";
      }
    }
}

TEST(Narrow2dMap, BothTheDiagonalPassageAndTheWayRoundConnect) {
  const rmpd::OccupancyGrid& grid = rmpd::makeNarrow2dScene().bitmap;
  // Through the passage alone: cells within 20 of the diagonal.
  EXPECT_TRUE(connected(grid, [](double x, double y) { return std::abs(diagonalV(x, y)) <= 20.0; }));
  // The long way round, with the passage closed.
  EXPECT_TRUE(connected(grid, [](double x, double y) {
    return std::abs(diagonalU(x, y)) >= 150.0 || std::abs(diagonalV(x, y)) > 20.0;
  }));
  // The open region near the bottom-right corner.
  const rmpd::BitmapScene scene(grid);
  EXPECT_LT(scene.signedClearanceAt(340.0, 60.0), -40.0);
}

}  // namespace
