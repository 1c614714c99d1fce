#include "common/bitmap/Narrow2dMap.h"

#include <cmath>
#include <vector>

namespace rmpd {

namespace {

// Map geometry in diagonal coordinates around the centre C = (200, 200):
//   u = ((x - 200) + (y - 200)) / sqrt 2   along the start-goal diagonal,
//   v = ((y - 200) - (x - 200)) / sqrt 2   across it, positive towards the top-left corner.
// The start and goal sit at u = -/+254.6, v = 0.
constexpr double kCentre = kNarrow2dSize / 2.0;
constexpr double kClusterHalfLength = 150.0;  // the cluster spans u in [-150, 150]
constexpr double kCoreHalfWidth = 75.0;       // solid core |v| <= 75 on both sides of the passage
constexpr double kPassageAmplitude = 8.0;     // > the half width: the straight line collides
constexpr double kPassagePeriod = 150.0;      // two full waves over the cluster's length

struct Disc {
  double u, v, r;
};

// Lobes on the core's outer edges, so that the cluster reads as a cluster of obstacles rather than
// one slab and the free space beside it is not a straight corridor.
constexpr Disc kLobes[] = {
    {-110, -75, 30}, {-30, -80, 38}, {60, -72, 32}, {125, -78, 25},  // bottom-right side
    {-120, 78, 35},  {-45, 85, 42},  {40, 80, 36},  {115, 82, 30},   // top-left side
};

struct Box {
  double x0, y0, x1, y1;
};

// Clutter in the top-left: separate blocks with gaps of 10-20 cells, passable but awkward, so the
// bottom-right is the one open region.
constexpr Box kClutter[] = {
    {10, 225, 70, 250}, {40, 275, 95, 300},   {0, 320, 55, 345},    {75, 320, 105, 370},
    {20, 370, 60, 400}, {120, 345, 160, 385}, {170, 360, 215, 380},
};

bool inCluster(double u, double v) {
  if (std::abs(u) <= kClusterHalfLength && std::abs(v) <= kCoreHalfWidth) return true;
  for (const Disc& d : kLobes)
    if ((u - d.u) * (u - d.u) + (v - d.v) * (v - d.v) <= d.r * d.r) return true;
  return false;
}

bool inClutter(double x, double y) {
  for (const Box& b : kClutter)
    if (x >= b.x0 && x < b.x1 && y >= b.y0 && y < b.y1) return true;
  return false;
}

}  // namespace

double narrow2dPassageOffset(double u) {
  if (std::abs(u) >= kClusterHalfLength) return 0.0;
  return kPassageAmplitude * std::sin(2.0 * M_PI * u / kPassagePeriod);
}

SceneDescription makeNarrow2dScene() {
  SceneDescription scene;
  scene.name = "narrow2d";
  scene.space = SpaceKind::R2;
  OccupancyGrid& grid = scene.bitmap;
  grid.width = kNarrow2dSize;
  grid.height = kNarrow2dSize;
  grid.cellSize = 1.0;
  grid.occupied.assign(static_cast<std::size_t>(kNarrow2dSize) * kNarrow2dSize, 0);
  for (int iy = 0; iy < kNarrow2dSize; ++iy) {
    for (int ix = 0; ix < kNarrow2dSize; ++ix) {
      // Cells are classified by their centres.
      const double x = ix + 0.5, y = iy + 0.5;
      const double u = ((x - kCentre) + (y - kCentre)) / M_SQRT2;
      const double v = ((y - kCentre) - (x - kCentre)) / M_SQRT2;
      const bool passage = std::abs(v - narrow2dPassageOffset(u)) <= kNarrow2dPassageHalfWidth;
      const bool obstacle = (inCluster(u, v) && !passage) || inClutter(x, y);
      grid.occupied[static_cast<std::size_t>(iy) * kNarrow2dSize + ix] = obstacle ? 1 : 0;
    }
  }
  scene.lowerBounds = {0.0, 0.0};
  scene.upperBounds = {static_cast<double>(kNarrow2dSize), static_cast<double>(kNarrow2dSize)};
  scene.defaultQuery = Query{{kNarrow2dStart[0], kNarrow2dStart[1]}, {kNarrow2dGoal[0], kNarrow2dGoal[1]}};
  return scene;
}

}  // namespace rmpd
