#include "common/bitmap/BitmapScene.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <cmath>

#include "common/bitmap/DistanceTransform.h"
#include "common/bitmap/GridMotionValidator.h"

namespace rmpd {

// What signedClearance() returns, per cell c, with cs the cell size and all distances between cell
// centres:
//   free cell:     -(D_obs - 1/2) * cs, D_obs = distance to the nearest obstacle cell, where the cells
//                  just outside the grid count as obstacles (leaving the grid is a collision);
//   obstacle cell: +(D_free - 1/2) * cs, D_free = distance to the nearest free cell.
// Subtracting half a cell turns centre-to-centre distances into distances to the boundary between
// the two cells for axis-aligned neighbours (an obstacle next to a free cell gets +-cs/2), and keeps
// the magnitude at least cs/2, so the sign is exactly the collision status of the cell. The value is
// constant over a cell (no interpolation): bilinear interpolation would blur the sign at cell
// boundaries, and cRMPD samples with a sigma of many cells, where a piecewise-constant field is
// indistinguishable from a smooth one. Its error against the paper's exact point-to-set distance is
// below one cell diagonal.
// Points outside the grid: the distance to the grid's rectangle plus the clearance of the nearest
// cell when that is an obstacle (or plus cs/2 when it is free), so the value stays positive and
// grows away from the grid.

namespace {

using RealState = ompl::base::RealVectorStateSpace::StateType;

}  // namespace

BitmapScene::BitmapScene(OccupancyGrid grid) : grid_(std::move(grid)) {
  grid_.validate("bitmap scene");
  const int w = grid_.width;
  const int h = grid_.height;
  const std::vector<double> toObstacle = squaredDistanceTransform(grid_.occupied, w, h, 1);
  const std::vector<double> toFree = squaredDistanceTransform(grid_.occupied, w, h, 0);
  // A grid with no free cell at all: every obstacle cell gets the grid's size as its depth.
  const double noFree = static_cast<double>(w) + h;
  clearance_.resize(grid_.occupied.size());
  for (int iy = 0; iy < h; ++iy) {
    for (int ix = 0; ix < w; ++ix) {
      const std::size_t i = static_cast<std::size_t>(iy) * w + ix;
      double value = 0.0;
      if (grid_.occupied[i]) {
        const double d = std::isinf(toFree[i]) ? noFree : std::sqrt(toFree[i]);
        value = d - 0.5;
      } else {
        // The nearest outside cell: one step past the nearest edge.
        const int toBorder = std::min({ix + 1, w - ix, iy + 1, h - iy});
        const double d = std::min(std::sqrt(toObstacle[i]), static_cast<double>(toBorder));
        value = -(d - 0.5);
      }
      clearance_[i] = static_cast<float>(value * grid_.cellSize);
    }
  }
}

bool BitmapScene::cellOf(double x, double y, int& ix, int& iy) const {
  const double fx = std::floor((x - grid_.originX) / grid_.cellSize);
  const double fy = std::floor((y - grid_.originY) / grid_.cellSize);
  // The comparisons are false for NaN, so a non-finite point is outside.
  if (!(fx >= 0.0 && fx < grid_.width && fy >= 0.0 && fy < grid_.height)) return false;
  ix = static_cast<int>(fx);
  iy = static_cast<int>(fy);
  return true;
}

bool BitmapScene::isCollisionFreeAt(double x, double y) const {
  int ix = 0, iy = 0;
  return cellOf(x, y, ix, iy) && !grid_.isOccupied(ix, iy);
}

double BitmapScene::signedClearanceAt(double x, double y) const {
  int ix = 0, iy = 0;
  if (cellOf(x, y, ix, iy)) return cellClearance(ix, iy);
  const double cs = grid_.cellSize;
  if (!std::isfinite(x) || !std::isfinite(y)) return (grid_.width + grid_.height) * cs;
  const double minX = grid_.originX, maxX = grid_.originX + grid_.width * cs;
  const double minY = grid_.originY, maxY = grid_.originY + grid_.height * cs;
  const double dx = x < minX ? minX - x : (x >= maxX ? x - maxX : 0.0);
  const double dy = y < minY ? minY - y : (y >= maxY ? y - maxY : 0.0);
  const int nx =
      std::clamp(static_cast<int>(std::floor((std::clamp(x, minX, maxX) - minX) / cs)), 0, grid_.width - 1);
  const int ny =
      std::clamp(static_cast<int>(std::floor((std::clamp(y, minY, maxY) - minY) / cs)), 0, grid_.height - 1);
  const double nearest = cellClearance(nx, ny);
  return std::hypot(dx, dy) + (nearest > 0.0 ? nearest : 0.5 * cs);
}

bool BitmapScene::isCollisionFree(const ompl::base::State* state) const {
  const double* v = state->as<RealState>()->values;
  return isCollisionFreeAt(v[0], v[1]);
}

double BitmapScene::signedClearance(const ompl::base::State* state) const {
  const double* v = state->as<RealState>()->values;
  return signedClearanceAt(v[0], v[1]);
}

ompl::base::MotionValidatorPtr BitmapScene::makeMotionValidator(ompl::base::SpaceInformation* si) const {
  return std::make_shared<GridMotionValidator>(si, grid_.originX, grid_.originY, grid_.cellSize);
}

}  // namespace rmpd
