#include "tests/benchmarks/ContinuousRecheck.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/distance.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

#include "common/arms/ArmScene.h"
#include "common/arms/JointSpace.h"
#include "common/arms/SceneArm.h"
#include "common/geometry/RigidPose.h"

namespace ob = ompl::base;

namespace rmpd::bench {

namespace {

using Model = fcl::BVHModel<fcl::OBBRSSd>;
constexpr int kMaxDepth = 20;

std::shared_ptr<Model> buildModel(const std::vector<TriangleMesh>& parts) {
  auto model = std::make_shared<Model>();
  model->beginModel();
  for (const auto& part : parts) {
    std::vector<fcl::Vector3d> points(part.vertices.begin(), part.vertices.end());
    std::vector<fcl::Triangle> triangles;
    for (const auto& t : part.triangles)
      triangles.emplace_back(static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]),
                             static_cast<std::size_t>(t[2]));
    model->addSubModel(points, triangles);
  }
  model->endModel();
  model->computeLocalAABB();
  return model;
}

}  // namespace

struct ContinuousRecheck::Models {
  std::shared_ptr<Model> robot;
  std::shared_ptr<Model> environment;
  double radius = 0.0;  ///< the largest vertex distance from the frame's origin (SE3) or z axis (SE2)
  SpaceKind space = SpaceKind::SE3;
  // An arm (JOINTS): its own model read from the URDF, the link pairs of its self-collision matrix
  // (the robot's description, as an SRDF is MoveIt's), and per joint the farthest a point of the
  // links it moves can be from its axis.
  std::shared_ptr<const ArmModel> arm;
  std::vector<std::pair<int, int>> selfPairs;
  std::vector<double> jointReach;
};

namespace {

/** Per joint, an upper bound on the distance from its axis of any point of the links it moves, over
 * every configuration: the joint offsets down the chain to each such link (a prismatic joint's
 * longest travel added) plus FCL's bounding sphere of each of its shapes. For a prismatic joint,
 * 1 (a point moves as far as the joint). */
std::vector<double> jointReach(const ArmModel& arm) {
  std::vector<double> reach(arm.joints().size(), 0.0);
  const auto& links = arm.links();
  for (std::size_t l = 0; l < links.size(); ++l) {
    double radius = 0.0;
    for (const ArmShape& shape : links[l].shapes)
      radius = std::max(radius, (shape.origin * shape.geometry->aabb_center).norm() + shape.geometry->aabb_radius);
    for (int k = static_cast<int>(l); k >= 0; k = links[static_cast<std::size_t>(k)].parent) {
      const ArmLink& link = links[static_cast<std::size_t>(k)];
      if (link.joint >= 0) {
        const ArmJoint& joint = arm.joints()[static_cast<std::size_t>(link.joint)];
        const bool prismatic = joint.type == ArmJointType::PRISMATIC;
        reach[static_cast<std::size_t>(link.joint)] = std::max(reach[static_cast<std::size_t>(link.joint)], prismatic ? 1.0 : radius);
        if (prismatic) radius += std::max(std::abs(joint.lower), std::abs(joint.upper));
      }
      radius += link.parentToJoint.translation().norm();
    }
  }
  return reach;
}

double exactDistance(const fcl::CollisionGeometryd& a, const Eigen::Isometry3d& poseA, const fcl::CollisionGeometryd& b,
                     const Eigen::Isometry3d& poseB) {
  fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  fcl::distance(&a, fcl::Transform3d(poseA.matrix()), &b, fcl::Transform3d(poseB.matrix()), request, result);
  return result.min_distance;
}

}  // namespace

ContinuousRecheck::ContinuousRecheck(const SceneDescription& scene, ProblemPtr problem)
    : problem_(std::move(problem)), models_(std::make_unique<Models>()) {
  models_->space = scene.space;
  if (scene.space == SpaceKind::R2) return;
  if (scene.space == SpaceKind::JOINTS) {
    models_->arm = std::make_shared<const ArmModel>(sceneArm(scene, "re-check arm"));
    models_->environment = buildModel({scene.environment});
    models_->jointReach = jointReach(*models_->arm);
    if (const auto* arm = dynamic_cast<const ArmScene*>(problem_->scene().get()))
      models_->selfPairs = arm->collisionChecker().checkedPairs();
    return;
  }
  models_->robot = buildModel(scene.robot);
  models_->environment = buildModel({scene.environment});
  for (const auto& part : scene.robot)
    for (const auto& v : part.vertices)
      models_->radius = std::max(models_->radius, scene.space == SpaceKind::SE2 ? v.head<2>().norm() : v.norm());
}

ContinuousRecheck::~ContinuousRecheck() = default;

ContinuousRecheck::Outcome ContinuousRecheck::check(const std::vector<std::vector<double>>& path) const {
  Outcome outcome;
  if (models_->space == SpaceKind::R2) return outcome;
  outcome.checked = true;
  outcome.minDistance = std::numeric_limits<double>::infinity();
  const auto si = problem_->makeSpaceInformation();
  const auto& space = si->getStateSpace();

  const auto distanceAt = [&](const ob::State* state) {
    ++outcome.queries;
    if (models_->arm) {
      // Every link against the environment, and half the distance of every pair of the matrix (both
      // of its links move by at most the travel bound).
      const auto poses = models_->arm->linkPoses(jointValues(*space, state));
      const auto& links = models_->arm->links();
      double d = std::numeric_limits<double>::infinity();
      for (std::size_t l = 0; l < links.size(); ++l)
        for (const ArmShape& shape : links[l].shapes)
          d = std::min(d, exactDistance(*shape.geometry, poses[l] * shape.origin, *models_->environment,
                                        Eigen::Isometry3d::Identity()));
      for (const auto& [a, b] : models_->selfPairs)
        for (const ArmShape& sa : links[static_cast<std::size_t>(a)].shapes)
          for (const ArmShape& sb : links[static_cast<std::size_t>(b)].shapes)
            d = std::min(d, 0.5 * exactDistance(*sa.geometry, poses[static_cast<std::size_t>(a)] * sa.origin,
                                                *sb.geometry, poses[static_cast<std::size_t>(b)] * sb.origin));
      outcome.minDistance = std::min(outcome.minDistance, d);
      return d;
    }
    const Eigen::Isometry3d pose = poseFromState(models_->space, state);
    fcl::DistanceRequestd request;
    fcl::DistanceResultd result;
    fcl::distance(models_->robot.get(), fcl::Transform3d(pose.matrix()), models_->environment.get(),
                  fcl::Transform3d::Identity(), request, result);
    outcome.minDistance = std::min(outcome.minDistance, result.min_distance);
    return result.min_distance;
  };
  // The farthest any vertex moves between two poses: computed from the vertices themselves, so that
  // it depends on nothing the validators use. Linear in the fraction for OMPL's interpolation.
  const auto travel = [&](const ob::State* a, const ob::State* b) {
    if (models_->arm) {
      // Interpolated as the joint space does: a continuous joint the short way round.
      const auto qa = jointValues(*space, a);
      const auto qb = jointValues(*space, b);
      double sum = 0.0;
      for (std::size_t j = 0; j < qa.size(); ++j) {
        const bool wraps = models_->arm->joints()[j].type == ArmJointType::CONTINUOUS;
        sum += std::abs(wraps ? std::remainder(qb[j] - qa[j], 2.0 * M_PI) : qb[j] - qa[j]) * models_->jointReach[j];
      }
      return sum * (1.0 + 1e-9);
    }
    const Eigen::Isometry3d pa = poseFromState(models_->space, a);
    const Eigen::Isometry3d pb = poseFromState(models_->space, b);
    const double angle = Eigen::AngleAxisd(pa.linear().transpose() * pb.linear()).angle();
    return ((pb.translation() - pa.translation()).norm() + models_->radius * angle) * (1.0 + 1e-9);
  };

  std::vector<ob::ScopedState<>> states;
  for (const auto& values : path) states.push_back(problem_->toState(si, values));
  ob::State* work = si->allocState();
  for (std::size_t i = 0; i + 1 < states.size() && !outcome.failure; ++i) {
    const ob::State* a = states[i].get();
    const ob::State* b = states[i + 1].get();
    if (!si->satisfiesBounds(a) || !si->satisfiesBounds(b)) {
      outcome.failure = Failure{i, 0.0, "state out of bounds"};
      break;
    }
    const double sweep = travel(a, b);
    struct Stretch {
      double a, b, da, db;
      int depth;
    };
    std::deque<Stretch> todo{{0.0, 1.0, distanceAt(a), distanceAt(b), 0}};
    while (!todo.empty()) {
      const Stretch s = todo.front();
      todo.pop_front();
      if (s.da <= 0.0 || s.db <= 0.0) {
        outcome.failure = Failure{i, s.da <= 0.0 ? s.a : s.b, "collision"};
        break;
      }
      if ((s.b - s.a) * sweep < s.da + s.db) continue;
      if (s.depth >= kMaxDepth) {
        outcome.failure = Failure{i, s.a, "not provable at 2^-20 of the motion"};
        break;
      }
      const double middle = 0.5 * (s.a + s.b);
      space->interpolate(a, b, middle, work);
      const double dm = distanceAt(work);
      todo.push_back({s.a, middle, s.da, dm, s.depth + 1});
      todo.push_back({middle, s.b, dm, s.db, s.depth + 1});
    }
  }
  si->freeState(work);
  return outcome;
}

}  // namespace rmpd::bench
