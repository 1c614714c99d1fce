#pragma once

#include <Eigen/Geometry>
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
};

/** A rigid robot (one or more parts moving together) among static obstacles, in SE2 or SE3, for
 * the mesh problems (OMPL.app's and the built-in ones).
 *
 * isCollisionFree() is FCL's exact triangle-intersection test of the robot's and the environment's
 * OBBRSS BVHs, as in OMPL.app (a robot wholly inside a closed obstacle without touching its surface
 * therefore counts as free, as there).
 *
 * signedClearance() is constant-time: the environment's signed distance field (built once) read at
 * a fixed set of points on the robot's surface; f_clr = max over the points of -sdf(point), so it is
 * positive (an estimate of the penetration depth) when some point lies inside an obstacle and
 * otherwise minus the smallest distance from the robot to the obstacles.
 *
 * Thread safe: everything is built in the constructor and read-only afterwards; each FCL query uses
 * its own request, result and transforms on the shared const models (see FclModel.h). */
class MeshScene : public Scene {
 public:
  /** `robot` parts are in the robot frame, `environment` in the world frame. The translation bounds
   * (x y z for SE3, x y for SE2) only size the field: the robot's points can reach them plus the
   * robot's radius. Throws std::invalid_argument for R2, empty meshes or bad bounds. */
  MeshScene(SpaceKind space, const TriangleMesh& environment, const std::vector<TriangleMesh>& robot,
            const std::vector<double>& lowerBounds, const std::vector<double>& upperBounds,
            const MeshSceneOptions& options = {});

  bool isCollisionFree(const ompl::base::State* state) const override;
  double signedClearance(const ompl::base::State* state) const override;

  /** The same two queries for a pose of the robot frame in the world. A pose that is not finite
   * is in collision, with an infinite signed clearance. */
  bool isCollisionFree(const Eigen::Isometry3d& pose) const;
  double signedClearance(const Eigen::Isometry3d& pose) const;

  SpaceKind space() const { return space_; }
  const SignedDistanceField& field() const { return *field_; }
  /// The robot-frame points signedClearance() reads the field at.
  const std::vector<Eigen::Vector3d>& robotPoints() const { return points_; }
  /// The largest distance of a robot vertex from the robot frame's origin.
  double robotRadius() const { return radius_; }

 private:
  SpaceKind space_;
  std::shared_ptr<const BvhModel> environment_;
  std::shared_ptr<const BvhModel> robot_;
  std::unique_ptr<const SignedDistanceField> field_;
  std::vector<Eigen::Vector3d> points_;
  double radius_ = 0.0;
};

}  // namespace rmpd
