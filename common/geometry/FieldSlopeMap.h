#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace rmpd {

/** How fast a trilinearly interpolated grid field can change, block by block: for each block of
 * kBlockCells^3 cells, an upper bound on the norm of the interpolant's gradient anywhere in it.
 *
 * Inside a cell the derivative of the trilinear interpolant along an axis is a weighted mean of the
 * differences along that axis's four cell edges, so its gradient's norm is at most
 * sqrt(sx^2 + sy^2 + sz^2), with s_a the largest edge difference along axis a over the cell's length.
 * The interpolant is continuous across cells, so over any segment it changes by at most the largest
 * such bound of the cells the segment crosses times the segment's length. The bound is of the
 * stored values, whatever they approximate: a distance field's skins and far field included.
 * Built once from the grid's values; read-only afterwards. */
class FieldSlopeMap {
 public:
  static constexpr int kBlockCells = 8;

  FieldSlopeMap() = default;
  /** `values` (node (x, y, z) at (z * dims.y() + y) * dims.x() + x, at least 2 nodes along each axis)
   * in units of `quantum`, the nodes `cell` apart. */
  FieldSlopeMap(const std::vector<std::int16_t>& values, const Eigen::Vector3i& dims, double quantum, double cell);

  /** An upper bound on the gradient's norm over the grid-coordinate box [lo, hi] (cells from the
   * origin) clamped to the grid; 1 more when the box reaches past the grid, where the field clamps
   * and adds the distance to its box (which changes by at most the distance moved). Infinity for a
   * box that is not finite. */
  double over(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) const;

 private:
  std::size_t blockIndex(int x, int y, int z) const {
    return (static_cast<std::size_t>(z) * blocks_.y() + static_cast<std::size_t>(y)) * blocks_.x() +
           static_cast<std::size_t>(x);
  }

  Eigen::Vector3i dims_ = Eigen::Vector3i::Zero();
  Eigen::Vector3i blocks_ = Eigen::Vector3i::Zero();
  std::vector<float> bounds_;
};

}  // namespace rmpd
