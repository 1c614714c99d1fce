#include "common/arms/ArmScene.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/distance.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "common/arms/ArmMeshes.h"
#include "common/arms/JointSpace.h"
#include "common/arms/PoseGoal.h"

namespace ob = ompl::base;

namespace rmpd {

namespace {

// The IK restarts of every pose goal start from this seed: one target, one goal set.
constexpr std::uint64_t kGoalSeed = 1;
// Pose targets whose goal states are kept (a few hundred bytes each).
constexpr std::size_t kMaxCachedTargets = 1024;

double shapeArea(const fcl::CollisionGeometryd& shape) {
  if (const auto* box = dynamic_cast<const fcl::Boxd*>(&shape)) {
    const auto& s = box->side;
    return 2.0 * (s.x() * s.y() + s.y() * s.z() + s.z() * s.x());
  }
  if (const auto* cylinder = dynamic_cast<const fcl::Cylinderd*>(&shape))
    return 2.0 * M_PI * cylinder->radius * (cylinder->lz + cylinder->radius);
  if (const auto* sphere = dynamic_cast<const fcl::Sphered*>(&shape)) return 4.0 * M_PI * sphere->radius * sphere->radius;
  return 0.0;  // a mesh: its vertices are its points
}

/** The farthest point of `shape` from its own origin. */
double shapeRadius(const fcl::CollisionGeometryd& shape) {
  if (const auto* box = dynamic_cast<const fcl::Boxd*>(&shape)) return 0.5 * box->side.norm();
  if (const auto* cylinder = dynamic_cast<const fcl::Cylinderd*>(&shape))
    return std::hypot(cylinder->radius, 0.5 * cylinder->lz);
  if (const auto* sphere = dynamic_cast<const fcl::Sphered*>(&shape)) return sphere->radius;
  if (const auto* mesh = dynamic_cast<const BvhModel*>(&shape)) {
    double radius = 0.0;
    for (int i = 0; i < mesh->num_vertices; ++i) radius = std::max(radius, mesh->vertices[i].norm());
    return radius;
  }
  throw std::invalid_argument("arm: a link shape of an unsupported kind");
}

/** Points over the surface of `shape`, about `spacing` apart, in the shape's frame. */
std::vector<Eigen::Vector3d> surfacePoints(const fcl::CollisionGeometryd& shape, double spacing) {
  std::vector<Eigen::Vector3d> points;
  const auto steps = [spacing](double length) { return std::max(1, static_cast<int>(std::ceil(length / spacing))); };
  if (const auto* box = dynamic_cast<const fcl::Boxd*>(&shape)) {
    const Eigen::Vector3d half = 0.5 * box->side;
    for (int axis = 0; axis < 3; ++axis) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const int nu = steps(box->side[u]), nv = steps(box->side[v]);
      for (int side = -1; side <= 1; side += 2)
        for (int i = 0; i <= nu; ++i)
          for (int j = 0; j <= nv; ++j) {
            Eigen::Vector3d p;
            p[axis] = side * half[axis];
            p[u] = -half[u] + box->side[u] * i / nu;
            p[v] = -half[v] + box->side[v] * j / nv;
            points.push_back(p);
          }
    }
  } else if (const auto* cylinder = dynamic_cast<const fcl::Cylinderd*>(&shape)) {
    const double r = cylinder->radius, h = cylinder->lz;
    const int around = std::max(6, steps(2.0 * M_PI * r));
    const int along = steps(h);
    for (int i = 0; i <= along; ++i)
      for (int k = 0; k < around; ++k) {
        const double a = 2.0 * M_PI * k / around;
        points.emplace_back(r * std::cos(a), r * std::sin(a), -0.5 * h + h * i / along);
      }
    for (int ring = 1; ring <= steps(r); ++ring) {  // the two caps, ring by ring inwards
      const double rr = r * (1.0 - static_cast<double>(ring) / steps(r));
      const int n = std::max(1, steps(2.0 * M_PI * rr));
      for (int k = 0; k < n; ++k) {
        const double a = 2.0 * M_PI * k / n;
        points.emplace_back(rr * std::cos(a), rr * std::sin(a), -0.5 * h);
        points.emplace_back(rr * std::cos(a), rr * std::sin(a), 0.5 * h);
      }
    }
  } else if (const auto* sphere = dynamic_cast<const fcl::Sphered*>(&shape)) {
    // A Fibonacci lattice: near-uniform points on the sphere.
    const int n = std::max(8, static_cast<int>(std::ceil(shapeArea(shape) / (spacing * spacing))));
    const double golden = M_PI * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < n; ++i) {
      const double z = 1.0 - 2.0 * (i + 0.5) / n;
      const double ring = std::sqrt(1.0 - z * z);
      points.emplace_back(sphere->radius * ring * std::cos(golden * i), sphere->radius * ring * std::sin(golden * i),
                          sphere->radius * z);
    }
  } else if (const auto* mesh = dynamic_cast<const BvhModel*>(&shape)) {
    for (int i = 0; i < mesh->num_vertices; ++i) points.push_back(mesh->vertices[i]);
  }
  return points;
}

/** FCL's exact distance between two shapes when below `cap`, else `cap`; 0 when they touch. FCL only
 * lowers the result's distance, and its BVH traversal prunes whatever lies beyond it. */
double distanceBelow(const fcl::CollisionGeometryd& a, const Eigen::Isometry3d& poseA, const fcl::CollisionGeometryd& b,
                     const Eigen::Isometry3d& poseB, double cap) {
  const fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  result.min_distance = cap;
  fcl::distance(&a, fcl::Transform3d(poseA.matrix()), &b, fcl::Transform3d(poseB.matrix()), request, result);
  return std::clamp(result.min_distance, 0.0, cap);
}

std::string goalKey(const PoseTarget& target) {
  std::string key(sizeof(double) * 16, '\0');
  std::memcpy(key.data(), target.pose.matrix().data(), key.size());
  for (double v : {target.positionTolerance, target.angleTolerance, target.approachAxis.x(), target.approachAxis.y(),
                   target.approachAxis.z(), target.approachRollFree ? 1.0 : 0.0})
    key.append(reinterpret_cast<const char*>(&v), sizeof v);
  return key;
}

}  // namespace

ArmScene::ArmScene(std::shared_ptr<const ArmModel> arm, const TriangleMesh& environment, const std::string& toolLink,
                   const ArmSceneOptions& options)
    : arm_(std::move(arm)), options_(options) {
  if (!arm_) throw std::invalid_argument("arm scene: no arm");
  if (arm_->dimension() == 0) throw std::invalid_argument("arm '" + arm_->name() + "' has no variable joints");
  environment.validate("arm scene environment");
  tool_ = arm_->linkIndex(toolLink);
  if (tool_ < 0) throw std::invalid_argument("arm '" + arm_->name() + "' has no link '" + toolLink + "' for a tool");
  checker_ = std::make_shared<ArmCollisionChecker>(arm_, environment, options.collision);
  ik_ = std::make_unique<ArmIk>(*arm_, tool_);
  space_ = makeJointSpace(*arm_);

  const auto& links = arm_->links();
  double area = 0.0;
  for (const ArmLink& link : links)
    for (const ArmShape& shape : link.shapes) area += shapeArea(*shape.geometry);
  const double spacing = std::sqrt(std::max(area, 1e-12) / static_cast<double>(std::max<std::size_t>(options.linkPoints, 1)));
  linkPoints_.resize(links.size());
  linkRadii_.assign(links.size(), 0.0);
  linkHulls_.resize(links.size());
  const std::vector<TriangleMesh> hulls = linkMeshes(*arm_);
  for (std::size_t l = 0; l < links.size(); ++l) {
    std::vector<Eigen::Vector3d> points;
    for (const ArmShape& shape : links[l].shapes) {
      linkRadii_[l] = std::max(linkRadii_[l], shape.origin.translation().norm() + shapeRadius(*shape.geometry));
      for (const Eigen::Vector3d& p : surfacePoints(*shape.geometry, spacing)) points.push_back(shape.origin * p);
    }
    linkPoints_[l] = PointCover(std::move(points));
    if (!hulls[l].empty()) linkHulls_[l] = makeBvhModel(hulls[l]);
  }
  computeSweepRadii();

  // The field covers where the links can be that the environment is near: its box, a margin round
  // it, within the arm's reach.
  const Eigen::Vector3d margin = Eigen::Vector3d::Constant(0.1 * reach_);
  const Eigen::Vector3d reach = Eigen::Vector3d::Constant(reach_);
  const Eigen::Vector3d lower = (environment.boundsMin() - margin).cwiseMax(-reach - margin);
  const Eigen::Vector3d upper = (environment.boundsMax() + margin).cwiseMin(reach + margin);
  if (!(lower.array() < upper.array()).all())
    throw std::invalid_argument("arm scene: the environment is out of the arm's reach");
  field_ = std::make_unique<SignedDistanceField>(environment, lower, upper, options.fieldNodes, 0.35 * spacing);
}

void ArmScene::computeSweepRadii() {
  const auto& links = arm_->links();
  const auto& joints = arm_->joints();
  sweepRadii_.assign(joints.size(), 0.0);
  for (std::size_t l = 0; l < links.size(); ++l) {
    if (links[l].shapes.empty()) continue;
    // From the link up to the root: how far its farthest point can be from each frame on the way.
    double distance = linkRadii_[l];
    for (int k = static_cast<int>(l); k >= 0; k = links[static_cast<std::size_t>(k)].parent) {
      const ArmLink& link = links[static_cast<std::size_t>(k)];
      double travel = 0.0;
      if (link.joint >= 0) {
        const ArmJoint& joint = joints[static_cast<std::size_t>(link.joint)];
        const bool prismatic = joint.type == ArmJointType::PRISMATIC;
        double& radius = sweepRadii_[static_cast<std::size_t>(link.joint)];
        radius = std::max(radius, prismatic ? 1.0 : distance);
        if (prismatic) travel = std::max(std::abs(joint.lower), std::abs(joint.upper));
      }
      distance += link.parentToJoint.translation().norm() + travel;
    }
  }
  reach_ = 0.0;
  for (std::size_t j = 0; j < joints.size(); ++j)
    if (joints[j].type != ArmJointType::PRISMATIC) reach_ = std::max(reach_, sweepRadii_[j]);
  if (!(reach_ > 0.0)) reach_ = 1.0;  // an arm of prismatic joints alone, or without shapes
}

std::vector<double> ArmScene::jointValuesOf(const ob::State* state) const { return jointValues(*space_, state); }

bool ArmScene::isCollisionFree(const ob::State* state) const { return checker_->isValid(jointValuesOf(state)); }

double ArmScene::signedClearance(const ob::State* state) const {
  return signedClearance(jointValuesOf(state));
}

double ArmScene::signedClearanceUpTo(const ob::State* state, double ceiling) const {
  return signedClearanceUpTo(jointValuesOf(state), ceiling);
}

double ArmScene::signedClearance(const std::vector<double>& q) const {
  return signedClearanceUpTo(q, std::numeric_limits<double>::infinity());
}

double ArmScene::signedClearanceUpTo(const std::vector<double>& q, double ceiling) const {
  const std::vector<Eigen::Isometry3d> poses = arm_->linkPoses(q);
  double worst = -std::numeric_limits<double>::infinity();
  for (std::size_t l = 0; l < poses.size() && !(worst > ceiling); ++l) {
    if (linkPoints_[l].empty()) continue;
    std::size_t first = 0;
    worst = std::max(worst, field_->largestPenetration(poses[l], linkPoints_[l], ceiling, first));
  }
  return worst;
}

ob::StateSpacePtr ArmScene::makeStateSpace() const { return makeJointSpace(*arm_); }

double ArmScene::distanceUpTo(const ob::State* state, double cap) const {
  return distanceUpTo(jointValuesOf(state), cap);
}

double ArmScene::distanceUpTo(const std::vector<double>& q, double cap) const {
  if (!(cap > 0.0)) return 0.0;
  const std::vector<Eigen::Isometry3d> poses = arm_->linkPoses(q);
  for (const auto& pose : poses)
    if (!pose.matrix().allFinite()) return 0.0;
  double d = cap;
  if (const BvhModel* environment = checker_->environment())
    for (std::size_t l = 0; l < linkHulls_.size() && d > 0.0; ++l)
      if (linkHulls_[l]) d = distanceBelow(*linkHulls_[l], poses[l], *environment, Eigen::Isometry3d::Identity(), d);
  for (const auto& [a, b] : checker_->checkedPairs()) {
    if (d <= 0.0) return 0.0;
    const auto ia = static_cast<std::size_t>(a), ib = static_cast<std::size_t>(b);
    d = 0.5 * distanceBelow(*linkHulls_[ia], poses[ia], *linkHulls_[ib], poses[ib], 2.0 * d);
  }
  return d;
}

double ArmScene::sweepBound(const ob::State* from, const ob::State* to) const {
  // Read in place, not through jointValues(): the safety certificates call this for every
  // certificate they weigh, and a vector's allocation would cost more than the sum.
  const auto* a = from->as<ob::CompoundState>();
  const auto* b = to->as<ob::CompoundState>();
  const auto& joints = arm_->joints();
  double bound = 0.0;
  for (std::size_t j = 0; j < joints.size(); ++j) {
    double delta = 0.0;
    if (joints[j].type == ArmJointType::CONTINUOUS) {
      // As the joint space interpolates an SO(2) component: the short way round.
      delta = std::remainder(b->as<ob::SO2StateSpace::StateType>(static_cast<unsigned>(j))->value -
                                 a->as<ob::SO2StateSpace::StateType>(static_cast<unsigned>(j))->value,
                             2.0 * M_PI);
    } else {
      delta = b->as<ob::RealVectorStateSpace::StateType>(static_cast<unsigned>(j))->values[0] -
              a->as<ob::RealVectorStateSpace::StateType>(static_cast<unsigned>(j))->values[0];
    }
    bound += std::abs(delta) * sweepRadii_[j];
  }
  return bound;
}

Eigen::Vector3d ArmScene::robotPoint(const ob::State* state) const {
  return arm_->linkPoses(jointValuesOf(state))[static_cast<std::size_t>(tool_)].translation();
}

std::vector<std::vector<double>> ArmScene::goalConfigurations(const PoseTarget& target) const {
  const std::string key = goalKey(target);
  const std::lock_guard<std::mutex> lock(goalsMutex_);
  const auto known = goals_.find(key);
  if (known != goals_.end()) return known->second;
  // Validated on a SpaceInformation of the scene's own, so that no planner's checks are counted.
  const auto si = makeArmSpaceInformation(checker_);
  const auto goal = rmpd::makePoseGoal(si, *ik_, target, options_.goalStates, kGoalSeed, options_.goalAttempts);
  std::vector<std::vector<double>> configurations;
  for (std::size_t i = 0; i < goal->getStateCount(); ++i)
    configurations.push_back(jointValues(*si->getStateSpace(), goal->getState(i)));
  // A server keeps a scene for as long as it lives, and every request may name a new pose: the
  // cache forgets all once it is full rather than grow without end.
  if (goals_.size() >= kMaxCachedTargets) goals_.clear();
  return goals_.emplace(key, std::move(configurations)).first->second;
}

ob::GoalPtr ArmScene::makePoseGoal(const ob::SpaceInformationPtr& si, const PoseTarget& target) const {
  auto goal = std::make_shared<ob::GoalStates>(si);
  ob::ScopedState<> state(si);
  for (const auto& q : goalConfigurations(target)) {
    setJointValues(*si->getStateSpace(), state.get(), q);
    goal->addState(state);
  }
  return goal;
}

}  // namespace rmpd
