#include "common/geometry/MeshScene.h"

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/detail/primitive_shape_algorithm/triangle_distance.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "common/geometry/CollisionWitnesses.h"
#include "common/geometry/ConvexHull.h"
#include "common/geometry/RigidPose.h"
#include "common/geometry/SurfaceCoverage.h"
#include "common/geometry/SurfaceSampler.h"

namespace rmpd {

namespace {

TriangleMesh mergeParts(const std::vector<TriangleMesh>& parts) {
  TriangleMesh all;
  for (const auto& p : parts) all.append(p);
  return all;
}

/** Where the calling thread's last queries of one scene ended, for the next ones to start from: poses
 * queried in turn are mostly near each other. Keyed by the scene's address only, so a later scene at
 * the same address may start from indices of the old one; each use checks them (a worse start, never
 * a wrong answer). */
struct ThreadStart {
  const MeshScene* scene = nullptr;
  bool hasClosestPair = false;  ///< distanceUpTo(): the closest pair of triangles it found last
  std::size_t closestRobotTriangle = 0;
  std::size_t closestEnvironmentTriangle = 0;
  std::size_t deepestPoint = 0;  ///< signedClearanceUpTo(): the deepest point it read last
  std::size_t shortPoint = 0;    ///< fieldProvesClearance(): the point that fell short last
  CollisionWitnesses witnesses;  ///< isCollisionFree(): the pairs FCL last found crossing
};

// hullDistanceUpTo()'s GJK stops once a step gains less than its tolerance, so its distance lies
// above the true one by a small multiple of it (the ClearanceOracle test measures how much:
// docs/certified-motions.md). Both are in units of the robot's radius, so that they mean the same in
// metres and in centimetres; the guard taken off is a hundred times the tolerance, and a fiftieth of
// the grazing slack post-processing rejects motions at.
constexpr double kHullGjkTolerance = 1e-6;
constexpr double kHullGuard = 1e-4;

ThreadStart& threadStart(const MeshScene* scene) {
  thread_local ThreadStart start;
  if (start.scene != scene) {
    start = ThreadStart();
    start.scene = scene;
  }
  return start;
}

}  // namespace

MeshScene::MeshScene(SpaceKind space, const TriangleMesh& environment, const std::vector<TriangleMesh>& robot,
                     const std::vector<double>& lowerBounds, const std::vector<double>& upperBounds,
                     const MeshSceneOptions& options)
    : space_(space) {
  if (space == SpaceKind::R2) throw std::invalid_argument("MeshScene needs SE2 or SE3, not R2");
  environment.validate("environment");
  if (robot.empty()) throw std::invalid_argument("MeshScene: the robot has no parts");
  for (std::size_t i = 0; i < robot.size(); ++i) robot[i].validate("robot part " + std::to_string(i));
  const std::size_t dim = translationDimension(space);
  if (lowerBounds.size() != dim || upperBounds.size() != dim)
    throw std::invalid_argument("MeshScene: bounds need " + std::to_string(dim) + " values");
  for (std::size_t i = 0; i < dim; ++i)
    if (!(lowerBounds[i] < upperBounds[i])) throw std::invalid_argument("MeshScene: empty bounds");

  // All parts move together, so one BVH of their union answers the same collision query.
  const TriangleMesh body = mergeParts(robot);
  environment_ = makeBvhModel(environment);
  robot_ = makeBvhModel(body);
  if (auto hull = makeConvexHull(body.vertices);
      hull &&
      body.triangles.size() >= options.hullTrianglesPerFace * static_cast<std::size_t>(hull->getFaceCount()))
    hull_ = std::move(hull);

  const Eigen::Vector3d robotLo = body.boundsMin();
  const Eigen::Vector3d robotHi = body.boundsMax();
  robotBoxCenter_ = 0.5 * (robotLo + robotHi);
  robotBoxHalf_ = 0.5 * (robotHi - robotLo);
  for (const auto& v : body.vertices) {
    radius_ = std::max(radius_, v.norm());
    planarRadius_ = std::max(planarRadius_, v.head<2>().norm());
  }

  // The field covers every place a robot point can reach, cut down to the environment's box plus a
  // margin (beyond it all is free space, and the query's clamping adds the distance to the box).
  Eigen::Vector3d reachLo;
  Eigen::Vector3d reachHi;
  if (space == SpaceKind::SE3) {
    for (int a = 0; a < 3; ++a) {
      reachLo[a] = lowerBounds[a] - radius_;
      reachHi[a] = upperBounds[a] + radius_;
    }
  } else {
    // Planar: a yaw keeps z, so only the horizontal radius widens x and y.
    for (int a = 0; a < 2; ++a) {
      reachLo[a] = lowerBounds[a] - planarRadius_;
      reachHi[a] = upperBounds[a] + planarRadius_;
    }
    reachLo.z() = robotLo.z();
    reachHi.z() = robotHi.z();
  }
  const Eigen::Vector3d envLo = environment.boundsMin();
  const Eigen::Vector3d envHi = environment.boundsMax();
  const double margin = 0.02 * std::max((envHi - envLo).maxCoeff(), (reachHi - reachLo).maxCoeff()) + 1e-6;
  const Eigen::Vector3d pad = Eigen::Vector3d::Constant(margin);
  Eigen::Vector3d lo = reachLo.cwiseMax(envLo - pad);
  Eigen::Vector3d hi = reachHi.cwiseMin(envHi + pad);
  for (int a = 0; a < 3; ++a) {
    if (lo[a] >= hi[a]) {
      // The environment is out of the robot's reach along this axis: cover the reach alone.
      lo[a] = reachLo[a];
      hi[a] = reachHi[a];
    }
    if (hi[a] - lo[a] < 2.0 * margin) {  // flat scenes: keep some nodes on either side
      lo[a] -= margin;
      hi[a] += margin;
    }
  }
  SurfaceSamples samples = sampleSurface(body, options.robotPoints);
  // A 64th of the spacing: the radius is overestimated by at most that, at a small part of the field's cost.
  coverageRadius_ =
      surfaceCoverageRadius(body, samples.points, std::max(samples.spacing, 1e-9 * radius_) / 64.0);
  cover_ = PointCover(std::move(samples.points));
  // A sheet's skin in proportion to the points' spacing: a robot surface that crosses a sheet has
  // points on both sides, the nearest of them within about a spacing of the sheet.
  field_ = std::make_unique<const SignedDistanceField>(environment, lo, hi, options.fieldNodes,
                                                       options.sheetSkin * samples.spacing);
  for (int a = 0; a < 3; ++a)
    fieldHoldsEnvironmentAlong_[a] = envLo[a] >= field_->origin()[a] && envHi[a] <= field_->upperCorner()[a];
}

bool MeshScene::isCollisionFree(const ompl::base::State* state) const {
  return isCollisionFree(poseFromState(space_, state));
}

double MeshScene::signedClearance(const ompl::base::State* state) const {
  return signedClearance(poseFromState(space_, state));
}

double MeshScene::signedClearanceUpTo(const ompl::base::State* state, double ceiling) const {
  return signedClearanceUpTo(poseFromState(space_, state), ceiling);
}

bool MeshScene::isCollisionFree(const Eigen::Isometry3d& pose) const {
  if (!pose.matrix().allFinite()) return false;
  if (fieldProvesClearance(pose, 0.0)) return true;
  CollisionWitnesses& witnesses = threadStart(this).witnesses;
  const fcl::Transform3d robotPose(pose.matrix());
  if (witnesses.anyCrosses(*robot_, *environment_, robotPose)) return false;
  fcl::CollisionResultd result;
  if (!fclCollides(robotPose, result)) return true;
  if (result.numContacts() > 0) {
    const auto& contact = result.getContact(0);
    witnesses.remember(contact.b1, contact.b2);
  }
  return false;
}

bool MeshScene::fieldProvesClearance(const Eigen::Isometry3d& pose, double clearance) const {
  if (!pose.matrix().allFinite()) return false;
  // A contact lies on the environment and on the robot: along each axis within the one or the other's
  // box (the robot's, posed: the box about its box's posed center).
  const Eigen::Vector3d center = pose * robotBoxCenter_;
  const Eigen::Vector3d half = pose.linear().cwiseAbs() * robotBoxHalf_;
  for (int a = 0; a < 3; ++a)
    if (!fieldHoldsEnvironmentAlong_[a] &&
        !(center[a] - half[a] >= field_->origin()[a] && center[a] + half[a] <= field_->upperCorner()[a]))
      return false;
  return field_->provesClearance(pose, cover_, coverageRadius_, clearance, threadStart(this).shortPoint);
}

bool MeshScene::isCollisionFreeByFcl(const Eigen::Isometry3d& pose) const {
  if (!pose.matrix().allFinite()) return false;  // no such pose; FCL is not to see it
  fcl::CollisionResultd result;
  return !fclCollides(fcl::Transform3d(pose.matrix()), result);
}

bool MeshScene::fclCollides(const fcl::Transform3d& robotPose, fcl::CollisionResultd& result) const {
  const fcl::CollisionRequestd request;  // one contact is enough to know; it names the two triangles
  return fcl::collide(robot_.get(), robotPose, environment_.get(), fcl::Transform3d::Identity(), request,
                      result) > 0;
}

double MeshScene::distanceUpTo(const ompl::base::State* state, double cap) const {
  return distanceUpTo(poseFromState(space_, state), cap);
}

double MeshScene::distanceLowerBound(const ompl::base::State* state, double cap) const {
  // Without a hull, distanceUpTo() has the field's proof first itself: nothing to ask twice.
  if (!hull_) return 0.0;
  const Eigen::Isometry3d pose = poseFromState(space_, state);
  if (!pose.matrix().allFinite() || !(cap > 0.0)) return 0.0;
  if (std::isfinite(cap) && fieldProvesClearance(pose, cap)) return cap;
  return hullDistanceUpTo(pose, cap);
}

double MeshScene::hullDistanceUpTo(const Eigen::Isometry3d& pose, double cap) const {
  if (!hull_ || !pose.matrix().allFinite() || !(cap > 0.0)) return 0.0;
  fcl::DistanceRequestd request;
  request.distance_tolerance = kHullGjkTolerance * radius_;
  fcl::DistanceResultd result;
  result.min_distance = cap;  // as in distanceUpTo(): FCL prunes whatever lies beyond it
  fcl::distance(hull_.get(), fcl::Transform3d(pose.matrix()), environment_.get(),
                fcl::Transform3d::Identity(), request, result);
  if (result.min_distance >= cap) return cap;
  // GJK approaches the distance from above: take the guard off.
  return std::clamp(result.min_distance - kHullGuard * radius_, 0.0, cap);
}

double MeshScene::sweepBound(const ompl::base::State* from, const ompl::base::State* to) const {
  return rigidSweepBound(space_, from, to, space_ == SpaceKind::SE2 ? planarRadius_ : radius_);
}

Eigen::Vector3d MeshScene::robotPoint(const ompl::base::State* state) const {
  return poseFromState(space_, state).translation();
}

double MeshScene::distanceUpTo(const Eigen::Isometry3d& pose, double cap) const {
  if (!pose.matrix().allFinite() || !(cap > 0.0)) return 0.0;
  if (std::isfinite(cap) && fieldProvesClearance(pose, cap)) return cap;
  // The closest pair of this thread's last query that found one: a true distance of one pair.
  ThreadStart& last = threadStart(this);
  const double start =
      last.hasClosestPair
          ? std::min(cap, triangleDistance(pose, last.closestRobotTriangle, last.closestEnvironmentTriangle))
          : cap;

  const fcl::DistanceRequestd request;  // exact: no relative or absolute error allowed
  fcl::DistanceResultd result;
  result.min_distance = start;  // FCL only lowers it, and prunes whatever lies beyond it
  fcl::distance(robot_.get(), fcl::Transform3d(pose.matrix()), environment_.get(), fcl::Transform3d::Identity(),
                request, result);
  if (result.min_distance < start && result.b1 >= 0 && result.b2 >= 0) {
    last.hasClosestPair = true;
    last.closestRobotTriangle = static_cast<std::size_t>(result.b1);
    last.closestEnvironmentTriangle = static_cast<std::size_t>(result.b2);
  }
  return std::clamp(result.min_distance, 0.0, cap);
}

double MeshScene::triangleDistance(const Eigen::Isometry3d& pose, std::size_t robotTriangle,
                                   std::size_t environmentTriangle) const {
  if (robotTriangle >= static_cast<std::size_t>(robot_->num_tris) ||
      environmentTriangle >= static_cast<std::size_t>(environment_->num_tris))
    return std::numeric_limits<double>::infinity();
  const fcl::Triangle& r = robot_->tri_indices[robotTriangle];
  const fcl::Triangle& e = environment_->tri_indices[environmentTriangle];
  const fcl::Vector3d robot[3] = {pose * robot_->vertices[r[0]], pose * robot_->vertices[r[1]],
                                  pose * robot_->vertices[r[2]]};
  const fcl::Vector3d environment[3] = {environment_->vertices[e[0]], environment_->vertices[e[1]],
                                        environment_->vertices[e[2]]};
  fcl::Vector3d onRobot;
  fcl::Vector3d onEnvironment;
  return fcl::detail::TriangleDistanced::triDistance(robot, environment, onRobot, onEnvironment);
}

double MeshScene::signedClearance(const Eigen::Isometry3d& pose) const {
  if (!pose.matrix().allFinite()) return std::numeric_limits<double>::infinity();
  std::size_t first = 0;
  return field_->largestPenetration(pose, cover_, std::numeric_limits<double>::infinity(), first);
}

double MeshScene::signedClearanceUpTo(const Eigen::Isometry3d& pose, double ceiling) const {
  if (!pose.matrix().allFinite()) return std::numeric_limits<double>::infinity();
  return field_->largestPenetration(pose, cover_, ceiling, threadStart(this).deepestPoint);
}

}  // namespace rmpd
