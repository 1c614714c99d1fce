#pragma once

#include <fcl/geometry/shape/convex.h>
#include <fcl/narrowphase/collision_result.h>

#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <memory>
#include <vector>

#include "common/core/Scene.h"
#include "common/core/SpaceKind.h"
#include "common/core/TriangleMesh.h"
#include "common/geometry/FclModel.h"
#include "common/geometry/SignedDistanceField.h"

namespace rmpd {

/** Tuning of a MeshScene's signed clearance. */
struct MeshSceneOptions {
  /// Grid nodes of the environment's signed distance field (2 bytes each once built).
  std::size_t fieldNodes = 4'000'000;
  /// Points on the robot's surface at which the field is read; the cost of signedClearance().
  std::size_t robotPoints = 1000;
  /// The skin of sheets in the field (see SignedDistanceField), as a fraction of the spacing of the
  /// robot's points. Thicker skins catch more robots crossing a sheet but call more near-misses
  /// collisions; 0.35 balances the two on Apartment (most of whose walls are hollow or open).
  double sheetSkin = 0.35;
  /// The robot's convex hull bounds its distance from below (hullDistanceUpTo()) when the robot has at
  /// least this many triangles per face of the hull: the hull's query costs a convex-triangle test per
  /// environment triangle near it, several times a triangle pair's, so it pays only for a robot of
  /// many more triangles than its hull has faces (docs/certified-motions.md). 0: always.
  std::size_t hullTrianglesPerFace = 10;
};

/** A rigid robot (one or more parts moving together) among static obstacles, in SE2 or SE3, for
 * the mesh problems (OMPL.app's and the built-in ones).
 *
 * isCollisionFree() is FCL's exact triangle-intersection test of the robot's and the environment's
 * OBBRSS BVHs, as in OMPL.app (a robot wholly inside a closed obstacle without touching its surface
 * therefore counts as free, as there). Two shortcuts give FCL's answer sooner: the signed distance
 * field proves most poses away from the walls free (fieldProvesClearance()), at the cost of a few
 * dozen field reads; and a pair of triangles the calling thread's last colliding poses crossed with
 * (CollisionWitnesses) proves many a colliding pose so with one triangle test.
 *
 * signedClearance() is constant-time: the environment's signed distance field (built once) read at
 * a fixed set of points on the robot's surface; f_clr = max over the points of -sdf(point), so it is
 * positive (an estimate of the penetration depth) when some point lies inside an obstacle and
 * otherwise minus the smallest distance from the robot to the obstacles. The points are read ball by
 * ball (PointCover), skipping the balls that cannot hold the one that decides it.
 *
 * It is also its own ClearanceOracle: distanceUpTo() is FCL's exact distance between the same two
 * BVHs, cut off at the cap (see there; the cap itself when the field proves that much),
 * distanceLowerBound() the field's proof or the distance of the robot's convex hull (for a robot of many
 * triangles; see hullDistanceUpTo()), and sweepBound() the largest distance a robot vertex can
 * travel along a motion as OMPL interpolates SE2 and SE3 (see RigidPose.h).
 *
 * Thread safe: everything is built in the constructor and read-only afterwards; each FCL query uses
 * its own request, result and transforms on the shared const models (see FclModel.h). */
class MeshScene : public Scene, public ClearanceOracle {
 public:
  /** `robot` parts are in the robot frame, `environment` in the world frame. The translation bounds
   * (x y z for SE3, x y for SE2) only size the field: the robot's points can reach them plus the
   * robot's radius. Throws std::invalid_argument for R2, empty meshes or bad bounds. */
  MeshScene(SpaceKind space, const TriangleMesh& environment, const std::vector<TriangleMesh>& robot,
            const std::vector<double>& lowerBounds, const std::vector<double>& upperBounds,
            const MeshSceneOptions& options = {});

  bool isCollisionFree(const ompl::base::State* state) const override;
  double signedClearance(const ompl::base::State* state) const override;
  /** Starts with the point that was deepest at the calling thread's last query of this scene, then
   * reads a covering few, then only what can matter (see PointCover). */
  double signedClearanceUpTo(const ompl::base::State* state, double ceiling) const override;
  const ClearanceOracle* clearanceOracle() const override { return this; }

  double distanceUpTo(const ompl::base::State* state, double cap) const override;
  /** The field's proof of `cap` (fieldProvesClearance()), else hullDistanceUpTo(). */
  double distanceLowerBound(const ompl::base::State* state, double cap) const override;
  double sweepBound(const ompl::base::State* from, const ompl::base::State* to) const override;
  Eigen::Vector3d robotPoint(const ompl::base::State* state) const override;
  double lengthScale() const override { return radius_; }

  /** The same two queries for a pose of the robot frame in the world. A pose that is not finite
   * is in collision, with an infinite signed clearance. */
  bool isCollisionFree(const Eigen::Isometry3d& pose) const;
  double signedClearance(const Eigen::Isometry3d& pose) const;
  double signedClearanceUpTo(const Eigen::Isometry3d& pose, double ceiling) const;
  /** The exact distance between the robot's and the environment's triangles when below `cap`, else
   * `cap`; 0 when they touch or cross, and for a pose that is not finite. FCL's BVH distance
   * traversal skips every pair of bounding volumes farther apart than the smallest distance found so
   * far; starting that distance at `cap` instead of infinity makes it skip everything beyond the
   * cap, so a small cap costs about what a collision check costs. It starts lower still when it can:
   * at the distance, at this pose, of the pair of triangles that was closest in the calling thread's
   * last query of this scene (a true distance of one pair, so never below the answer; consecutive
   * queries of a proof are at nearby poses, whose closest pair is usually the same or next to it). */
  double distanceUpTo(const Eigen::Isometry3d& pose, double cap) const;

  /** The distance from the convex hull of the robot's vertices, a solid, to the environment's triangles
   * when below `cap`, else `cap`, less a guard for GJK's tolerance: a lower bound on distanceUpTo(), since
   * every robot triangle lies inside the hull (makeConvexHull()). It looks at one convex shape against the
   * environment's BVH, several times cheaper than the robot's thousands of triangles, and near a wall
   * the two distances agree wherever the robot's outer surface is nearest it. 0 without a hull in use
   * (hasHull()). */
  double hullDistanceUpTo(const Eigen::Isometry3d& pose, double cap) const;
  /// Whether the robot has a convex hull in use: one with a volume and several times fewer faces
  /// than the robot has triangles (hullDistanceUpTo() is 0 without).
  bool hasHull() const { return hull_ != nullptr; }

  /** FCL's check alone, without the field's proof: what isCollisionFree() must agree with. */
  bool isCollisionFreeByFcl(const Eigen::Isometry3d& pose) const;
  /** True only when the field proves the robot at `pose` more than `clearance` from the environment:
   * every point of the robot's surface lies within coverageRadius() of one of its points, so the
   * field's readings there, less their error bound and that radius, bound the distance
   * (SignedDistanceField::provesClearance). The field's box must hold every contact: along each axis,
   * it holds the environment's extent or that of the robot's bounding box at `pose`. */
  bool fieldProvesClearance(const Eigen::Isometry3d& pose, double clearance) const;
  /// The largest distance of a point of the robot's surface from the nearest of robotPoints().
  double coverageRadius() const { return coverageRadius_; }

  SpaceKind space() const { return space_; }
  const SignedDistanceField& field() const { return *field_; }
  /// The robot-frame points signedClearance() reads the field at, a covering few first (see PointCover).
  const std::vector<Eigen::Vector3d>& robotPoints() const { return cover_.points(); }
  /// The largest distance of a robot vertex from the robot frame's origin.
  double robotRadius() const { return radius_; }
  /// The largest distance of a robot vertex from the robot frame's z axis (what a yaw turns).
  double robotPlanarRadius() const { return planarRadius_; }

 private:
  /** FCL's collision query of the two BVHs; `result` names the crossing pair of triangles, if any. */
  bool fclCollides(const fcl::Transform3d& robotPose, fcl::CollisionResultd& result) const;
  /** The distance at `pose` between robot triangle `robotTriangle` and environment triangle
   * `environmentTriangle`; infinity when either index is out of range. */
  double triangleDistance(const Eigen::Isometry3d& pose, std::size_t robotTriangle,
                          std::size_t environmentTriangle) const;

  SpaceKind space_;
  std::shared_ptr<const BvhModel> environment_;
  std::shared_ptr<const BvhModel> robot_;
  std::shared_ptr<const fcl::Convexd> hull_;  ///< of the robot's vertices, robot frame; nullptr if flat
  std::unique_ptr<const SignedDistanceField> field_;
  PointCover cover_;
  double radius_ = 0.0;
  double planarRadius_ = 0.0;
  double coverageRadius_ = 0.0;
  Eigen::Vector3d robotBoxCenter_ = Eigen::Vector3d::Zero();  ///< the robot's box in its frame
  Eigen::Vector3d robotBoxHalf_ = Eigen::Vector3d::Zero();
  /// Per axis, whether the field's box holds the environment's extent along it.
  std::array<bool, 3> fieldHoldsEnvironmentAlong_{};
};

}  // namespace rmpd
