#pragma once

#include <Eigen/Geometry>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "common/arms/ArmCollisionChecker.h"
#include "common/arms/ArmIk.h"
#include "common/core/Scene.h"
#include "common/core/TriangleMesh.h"
#include "common/geometry/SignedDistanceField.h"

namespace rmpd {

/** Tuning of an ArmScene. */
struct ArmSceneOptions {
  /// Grid nodes of the environment's signed distance field (2 bytes each once built).
  std::size_t fieldNodes = 4'000'000;
  /// Points on the links' surfaces at which the field is read, about; the cost of signedClearance().
  std::size_t linkPoints = 600;
  /// IK solutions a pose goal holds at most, and the IK solves it may take to find them.
  unsigned goalStates = 8;
  unsigned goalAttempts = 60;
  ArmCollisionChecker::Settings collision;
};

/** An arm among static obstacles, planned in its joint space (SpaceKind::JOINTS): the Scene of the
 * arm problems.
 *
 * isCollisionFree() is ArmCollisionChecker's: every link against the environment and against the
 * links it can touch, with FCL's exact queries.
 *
 * signedClearance() is the cRMPD cost's f_clr: the environment's signed distance field read at
 * points over the links' surfaces, as MeshScene does for a rigid body (the largest penetration, or
 * minus the distance of the nearest point).
 *
 * It is its own ClearanceOracle, so motions are proved free, not sampled: distanceUpTo() is the
 * smallest of FCL's exact distances between each link and the environment and half of those between
 * the pairs of links that are checked against each other (each link of a pair moves by at most the
 * sweep bound, so their distance shrinks by at most twice it), each link measured as a mesh that
 * encloses its shapes (linkMeshes(): a cylinder's circumscribed prism), so never farther than the
 * shapes are, and cheaper: FCL's distance between two BVHs prunes by RSS bounds and tests triangle
 * pairs, its distance between a primitive and a BVH runs GJK per triangle; sweepBound() is the bound of
 * Schwarzer, Saha and Latombe (T-RO 2005) for a serial or tree-shaped arm: along a straight motion in
 * joint space no point moves farther than the sum over the joints of |dq_j| times the farthest any
 * point of the links it moves can be from its axis (for a prismatic joint, |dq_j| itself). That
 * farthest distance is taken over every configuration: the lengths of the joint offsets down the
 * chain (a prismatic joint on the way adding its longest travel) plus the link's shapes' radius.
 *
 * Pose goals are IK solutions (ArmIk, makePoseGoal()) found once per target with a fixed seed and
 * kept (the last 1024 targets at most), so every planner of every request plans to the same goal
 * set, and only the first pays.
 *
 * Thread safe: built in the constructor, read-only afterwards but for the goal cache (a mutex). */
class ArmScene : public Scene, public ClearanceOracle {
 public:
  /** `environment` is in the arm's root frame; `toolLink` the link goal poses place. Throws
   * std::invalid_argument for an empty environment, an arm without variable joints or a tool that is
   * not a link of it. */
  ArmScene(std::shared_ptr<const ArmModel> arm, const TriangleMesh& environment, const std::string& toolLink,
           const ArmSceneOptions& options = {});

  bool isCollisionFree(const ompl::base::State* state) const override;
  double signedClearance(const ompl::base::State* state) const override;
  /** Stops at the first link, and within it at the first point, found deeper than `ceiling`. */
  double signedClearanceUpTo(const ompl::base::State* state, double ceiling) const override;
  const ClearanceOracle* clearanceOracle() const override { return this; }
  ompl::base::StateSpacePtr makeStateSpace() const override;
  ompl::base::GoalPtr makePoseGoal(const ompl::base::SpaceInformationPtr& si, const PoseTarget& target) const override;

  double distanceUpTo(const ompl::base::State* state, double cap) const override;
  double sweepBound(const ompl::base::State* from, const ompl::base::State* to) const override;
  Eigen::Vector3d robotPoint(const ompl::base::State* state) const override;
  double lengthScale() const override { return reach_; }

  /** The same queries for joint values. */
  bool isCollisionFree(const std::vector<double>& q) const { return checker_->isValid(q); }
  double signedClearance(const std::vector<double>& q) const;
  double signedClearanceUpTo(const std::vector<double>& q, double ceiling) const;
  double distanceUpTo(const std::vector<double>& q, double cap) const;
  /** The bound on how far any point of the arm travels when joint j moves by |delta| (radians or
   * metres): the sweep bound is the sum over the joints of this times their move. */
  const std::vector<double>& jointSweepRadii() const { return sweepRadii_; }
  /** The joint values of IK solutions that put the tool at `target`, valid (no margin): what
   * makePoseGoal() gives every planner. Empty when IK found none. */
  std::vector<std::vector<double>> goalConfigurations(const PoseTarget& target) const;

  const ArmModel& arm() const { return *arm_; }
  const ArmCollisionChecker& collisionChecker() const { return *checker_; }
  const ArmIk& ik() const { return *ik_; }
  int toolLink() const { return tool_; }
  const SignedDistanceField& field() const { return *field_; }
  /// The points in each link's frame at which the field is read (empty for a link without shapes),
  /// grouped into balls (see PointCover).
  const std::vector<PointCover>& linkPoints() const { return linkPoints_; }

 private:
  std::vector<double> jointValuesOf(const ompl::base::State* state) const;
  void computeSweepRadii();

  std::shared_ptr<const ArmModel> arm_;
  std::shared_ptr<const ArmCollisionChecker> checker_;
  int tool_ = -1;
  std::unique_ptr<const ArmIk> ik_;
  std::unique_ptr<const SignedDistanceField> field_;
  std::vector<PointCover> linkPoints_;
  /// Per link: a mesh enclosing its shapes, in its frame, for distance queries; null without shapes.
  std::vector<std::shared_ptr<const BvhModel>> linkHulls_;
  std::vector<double> linkRadii_;   ///< per link: its shapes' farthest point from the link's origin
  std::vector<double> sweepRadii_;  ///< per joint
  double reach_ = 0.0;
  ompl::base::StateSpacePtr space_;  ///< a joint space to read states with (all have one layout)
  ArmSceneOptions options_;
  mutable std::mutex goalsMutex_;
  mutable std::map<std::string, std::vector<std::vector<double>>> goals_;  ///< by target, see goalKey()
};

}  // namespace rmpd
