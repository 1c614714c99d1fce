#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/core/TriangleMesh.h"
#include "common/geometry/FieldSlopeMap.h"
#include "common/geometry/PointCover.h"

namespace rmpd {

/** A signed distance field of a triangle mesh on a regular voxel grid: negative inside the
 * obstacles, positive outside, its magnitude the Euclidean distance to the nearest triangle.
 * Queries interpolate trilinearly: constant time, whatever the mesh's size. Read-only after
 * construction, so one field may be queried from any number of threads.
 *
 * How it is built (and why not plain voxelization + EDT):
 *  1. Narrow band, exact: every grid node within 5 cells of a triangle gets its exact distance to the
 *     nearest triangle. With exact values at the 8 corners of every cell that the surface touches,
 *     trilinear interpolation reproduces a planar surface exactly (up to the 16-bit storage, a 64th
 *     of a cell), so the zero level set — the sign that collision agreement depends on — is not
 *     blurred by a voxel's width.
 *  2. Inside/outside: ray casting along the grid lines finds exactly where triangles cross them.
 *     That cuts the grid into regions no surface separates, and gives each node the crossing parity
 *     of its lines along x, y and z (lines crossing an odd number of times in all abstain: an open
 *     sheet or a hole spoils them). A region's label is the vote of all its nodes' lines; a region
 *     reaching the grid's border is open space unless that vote is overwhelming, and then only its
 *     nodes that two lines agree on are inside (a hole in a wall joins the wall's inside to the open
 *     space). A flood fill from the border alone would call the air of a closed room "inside", and
 *     single-ray parity breaks on the open and doubled surfaces of real models (see labelNodes()).
 *  3. Sheets: an open surface (a floor plane) or a solid thinner than the cells has "outside" on both
 *     sides, and no sign can say that a robot crosses it, which FCL counts as a collision. Near such
 *     surfaces the field is lowered by `sheetHalfThickness`, turning the sheet into a thin slab.
 *     Pick it in proportion to the spacing of the points the field is read at (see MeshScene).
 *  4. Far field: Felzenszwalb & Huttenlocher's exact Euclidean distance transform ("Distance
 *     Transforms of Sampled Functions", 2012) of the band nodes, carrying the nearest band node
 *     along; a far node gets its distance to that node plus that node's exact distance. */
class SignedDistanceField {
 public:
  /** Builds the field of `mesh` over the box [lower, upper] with a cubic cell chosen so that the grid
   * has at most `maxNodes` nodes. The box should reach past the mesh (by a few cells) wherever
   * outside points are to be classified; outside the box, queries clamp and add the distance to the
   * box. `sheetHalfThickness` (capped at 1.5 cells) is the skin given to sheets, 0 for none.
   * Throws std::invalid_argument on an empty mesh or box. */
  SignedDistanceField(const TriangleMesh& mesh, const Eigen::Vector3d& lower, const Eigen::Vector3d& upper,
                      std::size_t maxNodes, double sheetHalfThickness = 0.0);

  /** The interpolated signed distance at `p` (positive outside); NaN when `p` is not finite. */
  double distance(const Eigen::Vector3d& p) const;

  /** max over `points` of -distance(pose * point): how deep the deepest of them is inside an
   * obstacle, or minus the distance of the nearest to the obstacles. One pass, with the pose folded
   * into the grid transform; -infinity for no points. Points that land on no finite position
   * are skipped. */
  double largestPenetration(const Eigen::Isometry3d& pose, const std::vector<Eigen::Vector3d>& points) const;

  /** The same, but it may stop as soon as some point is deeper than `ceiling`: the exact answer when
   * that is at most `ceiling`, otherwise the depth of a point deeper than `ceiling` (so never above
   * the exact answer). It reads points[deepest] first (any index; one out of range reads none first)
   * and leaves in `deepest` the index of the deepest point it read, so that a caller querying nearby
   * poses in turn meets a deep point at once. */
  double largestPenetration(const Eigen::Isometry3d& pose, const std::vector<Eigen::Vector3d>& points,
                            double ceiling, std::size_t& deepest) const;

  /** largestPenetration(pose, cover.points(), ceiling, deepest) with fewer reads, under its contract
   * (the exact value whenever that is at most `ceiling`; above it, the point found first may differ):
   * after points()[deepest] and the balls' centers, a ball's other points are read only when its
   * center's depth plus the most the field can change over the ball's radius (slopeBound) exceeds the
   * deepest depth read so far, balls in the order of that bound, deepest first. `deepest` indexes
   * cover.points(); `pose` must be rigid, as a robot's is (the balls' radii are measured in its frame). */
  double largestPenetration(const Eigen::Isometry3d& pose, const PointCover& cover, double ceiling,
                            std::size_t& deepest) const;

  /** How much distance(p) can exceed the distance from a point p of the grid to the nearest point of the
   * mesh's surface inside the grid, in world units (2.63 cells): the far field's overestimate (at most a
   * cell's diagonal, see the definition), the interpolation between nodes (at most half a cell's diagonal,
   * as the distance is 1-Lipschitz), the 16-bit rounding and the float storage of the steps. Nothing
   * raises it further: inside, sheets and the skin only lower the field. */
  double readingError() const { return readingError_; }
  /** The bound that holds for the reading at `p` (in world coordinates): readingError(), or less, about
   * a third of it, when every corner of the cell it interpolates holds less than the narrow band's
   * width (those corners hold exact distances, or far values below the distance). Near the walls,
   * where the proof matters, the readings are that much tighter. */
  double readingErrorAt(const Eigen::Vector3d& p) const;

  /** True only when every point within `spread` of a point of `cover`, posed, is more than `clearance`
   * from the mesh's surface inside the grid, as the readings prove (readingError()): a ball's center
   * alone when its reading clears the ball's radius as well, else each of the ball's points. A point
   * beyond the grid is read at the grid's nearest point. False as soon as a reading it needs falls
   * short. Reads points()[hint] first (any index; one out of range reads none first) and leaves `hint`
   * at the point that fell short, so that a caller asking about nearby poses in turn meets it at once.
   * `pose` must be rigid. */
  bool provesClearance(const Eigen::Isometry3d& pose, const PointCover& cover, double spread,
                       double clearance, std::size_t& hint) const;

  /** An upper bound on |distance(a) - distance(b)| / |a - b| for any a and b within `radius` of
   * `center` (a finite point): the steepest the interpolated field gets there (FieldSlopeMap). */
  double slopeBound(const Eigen::Vector3d& center, double radius) const;

  double cellSize() const { return cell_; }
  const Eigen::Vector3d& origin() const { return origin_; }
  /// The grid's last node: with origin(), the box the field's readings bound distances in.
  Eigen::Vector3d upperCorner() const {
    return origin_ + cell_ * (dims_.array() - 1).cast<double>().matrix();
  }
  const Eigen::Vector3i& dimensions() const { return dims_; }
  std::size_t nodeCount() const { return values_.size(); }
  std::size_t memoryBytes() const { return values_.size() * sizeof(values_[0]); }
  /** Wall-clock seconds the construction took. */
  double buildSeconds() const { return buildSeconds_; }

 private:
  /// The interpolated value at `g`, in grid coordinates (cells from the origin).
  double atGrid(const Eigen::Vector3d& g) const;
  /// The interpolated value at `g` (finite, in grid coordinates) clamped to the grid; the squared
  /// distance (in cells) from `g` to the grid's box in `outside2`.
  double interpolateClamped(const Eigen::Vector3d& g, double& outside2) const;
  /// The same, with the bound on the reading's overstatement (readingErrorAt()) in `error`.
  double interpolateClamped(const Eigen::Vector3d& g, double& outside2, double& error) const;
  /// The first corner of the cell that holds `g` clamped to the grid (the squared distance to the box
  /// in `outside2`, as above), and the fractions of the way across the cell in `f`.
  const std::int16_t* clampedCell(const Eigen::Vector3d& g, double& outside2, double (&f)[3]) const;
  /// The trilinear interpolation in the cell whose first corner is `c`, in world units.
  double trilinear(const std::int16_t* c, const double (&f)[3]) const;
  /// slopeBound() about `g`, in grid coordinates, for a world `radius`.
  double slopeAroundGrid(const Eigen::Vector3d& g, double radius) const;

  std::size_t index(int x, int y, int z) const {
    return (static_cast<std::size_t>(z) * dims_.y() + static_cast<std::size_t>(y)) * dims_.x() +
           static_cast<std::size_t>(x);
  }

  Eigen::Vector3d origin_;
  double cell_ = 1.0;
  Eigen::Vector3i dims_ = Eigen::Vector3i::Zero();
  /// Node values in units of quantum_ (cell / 64): 16 bits per node halve the memory that queries
  /// stream through, which bounds their speed, at an error far below the cell size. Values beyond
  /// +-32767 quanta (512 cells) are clamped; they are far from any surface.
  std::vector<std::int16_t> values_;
  double quantum_ = 1.0;
  /// Node values below this (in quanta) overstate the distance by no more than their rounding.
  std::int16_t exactBelow_ = 0;
  /// The overstatement of a reading whose eight corners are all below exactBelow_: the interpolation's
  /// and the rounding's alone.
  double nearSurfaceError_ = 0.0;
  double readingError_ = 0.0;  ///< readingError(): the far field's overstatement as well
  FieldSlopeMap slopes_;
  double buildSeconds_ = 0.0;
};

}  // namespace rmpd
