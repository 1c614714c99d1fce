#pragma once

#include <vector>

#include "common/core/OccupancyGrid.h"
#include "common/core/Scene.h"

namespace rmpd {

/** A point robot in R^2 on an occupancy bitmap. States are OMPL RealVectorStateSpace states (x, y)
 * in world units.
 *
 * Collision is exact on the pixel grid: a point collides when the cell containing it is occupied or
 * when it lies outside the grid. signedClearance() is read from a table computed once in the
 * constructor from two exact Euclidean distance transforms (of the obstacle cells and of the free
 * cells), so it runs in constant time; see the .cpp for what the value is exactly.
 *
 * Immutable after construction, hence thread safe. */
class BitmapScene : public Scene {
 public:
  /** Throws std::invalid_argument when the grid is malformed (see OccupancyGrid::validate()). */
  explicit BitmapScene(OccupancyGrid grid);

  bool isCollisionFree(const ompl::base::State* state) const override;
  double signedClearance(const ompl::base::State* state) const override;
  /** A GridMotionValidator: motions are checked exactly, cell by cell. */
  ompl::base::MotionValidatorPtr makeMotionValidator(ompl::base::SpaceInformation* si) const override;

  /** The same two queries at a world point. */
  bool isCollisionFreeAt(double x, double y) const;
  double signedClearanceAt(double x, double y) const;

  /** The signed clearance of cell (ix, iy), in world units (positive on obstacles). */
  double cellClearance(int ix, int iy) const {
    return clearance_[static_cast<std::size_t>(iy) * grid_.width + ix];
  }

  const OccupancyGrid& grid() const { return grid_; }

 private:
  /** The cell containing (x, y); false when the point is outside the grid or not finite. */
  bool cellOf(double x, double y, int& ix, int& iy) const;

  OccupancyGrid grid_;
  std::vector<float> clearance_;  ///< per cell, world units, > 0 on obstacles and < 0 on free cells
};

}  // namespace rmpd
