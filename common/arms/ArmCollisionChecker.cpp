#include "common/arms/ArmCollisionChecker.h"

#include <fcl/narrowphase/collision.h>

#include <algorithm>
#include <random>

namespace rmpd {

namespace {

bool touch(const ArmShape& a, const Eigen::Isometry3d& poseA, const fcl::CollisionGeometryd& b,
           const Eigen::Isometry3d& poseB) {
  const fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  const fcl::Transform3d tfA(poseA * a.origin);
  const fcl::Transform3d tfB(poseB);
  return fcl::collide(a.geometry.get(), tfA, &b, tfB, request, result) > 0;
}

/** The link whose frame a link is rigidly attached to, through fixed joints. */
int rigidBody(const ArmModel& arm, int link) {
  while (link > 0 && arm.links()[static_cast<std::size_t>(link)].joint < 0)
    link = arm.links()[static_cast<std::size_t>(link)].parent;
  return link;
}

}  // namespace

ArmCollisionChecker::ArmCollisionChecker(std::shared_ptr<const ArmModel> arm, const TriangleMesh& environment,
                                         Settings settings)
    : arm_(std::move(arm)) {
  if (!environment.triangles.empty()) environment_ = makeBvhModel(environment);
  chooseCheckedPairs(settings);
}

bool ArmCollisionChecker::isValid(const std::vector<double>& q) const {
  const std::vector<Eigen::Isometry3d> poses = arm_->linkPoses(q);
  for (std::size_t link = 0; link < poses.size(); ++link)
    if (linkTouchesEnvironment(poses, static_cast<int>(link))) return false;
  for (const auto& [a, b] : checkedPairs_)
    if (linksTouch(poses, a, b)) return false;
  return true;
}

bool ArmCollisionChecker::linkTouchesEnvironment(const std::vector<Eigen::Isometry3d>& poses, int link) const {
  if (!environment_) return false;
  for (const ArmShape& shape : arm_->links()[static_cast<std::size_t>(link)].shapes)
    if (touch(shape, poses[static_cast<std::size_t>(link)], *environment_, Eigen::Isometry3d::Identity())) return true;
  return false;
}

bool ArmCollisionChecker::linksTouch(const std::vector<Eigen::Isometry3d>& poses, int a, int b) const {
  const ArmLink& linkB = arm_->links()[static_cast<std::size_t>(b)];
  for (const ArmShape& shapeA : arm_->links()[static_cast<std::size_t>(a)].shapes)
    for (const ArmShape& shapeB : linkB.shapes)
      if (touch(shapeA, poses[static_cast<std::size_t>(a)], *shapeB.geometry, poses[static_cast<std::size_t>(b)] * shapeB.origin))
        return true;
  return false;
}

bool ArmCollisionChecker::adjacent(int a, int b) const {
  const int bodyA = rigidBody(*arm_, a);
  const int bodyB = rigidBody(*arm_, b);
  const auto parentBody = [this](int body) {
    const int parent = arm_->links()[static_cast<std::size_t>(body)].parent;
    return parent < 0 ? -1 : rigidBody(*arm_, parent);
  };
  return bodyA == bodyB || parentBody(bodyA) == bodyB || parentBody(bodyB) == bodyA;
}

void ArmCollisionChecker::chooseCheckedPairs(const Settings& settings) {
  const auto& links = arm_->links();
  const auto& joints = arm_->joints();
  std::vector<std::pair<int, int>> candidates;
  for (int a = 0; a < static_cast<int>(links.size()); ++a)
    for (int b = a + 1; b < static_cast<int>(links.size()); ++b)
      if (!links[static_cast<std::size_t>(a)].shapes.empty() && !links[static_cast<std::size_t>(b)].shapes.empty() &&
          !adjacent(a, b))
        candidates.emplace_back(a, b);

  std::vector<double> q(joints.size(), 0.0);
  for (std::size_t j = 0; j < joints.size(); ++j) q[j] = std::clamp(0.0, joints[j].lower, joints[j].upper);
  std::vector<Eigen::Isometry3d> poses = arm_->linkPoses(q);
  std::vector<bool> touchingAtZero(candidates.size());
  for (std::size_t p = 0; p < candidates.size(); ++p)
    touchingAtZero[p] = linksTouch(poses, candidates[p].first, candidates[p].second);

  std::mt19937_64 random(settings.seed);
  std::vector<unsigned> contacts(candidates.size(), 0);
  for (unsigned s = 0; s < settings.selfCollisionSamples; ++s) {
    for (std::size_t j = 0; j < joints.size(); ++j)
      q[j] = std::uniform_real_distribution<double>(joints[j].lower, joints[j].upper)(random);
    poses = arm_->linkPoses(q);
    for (std::size_t p = 0; p < candidates.size(); ++p)
      if (linksTouch(poses, candidates[p].first, candidates[p].second)) ++contacts[p];
  }
  for (std::size_t p = 0; p < candidates.size(); ++p)
    if (!touchingAtZero[p] && contacts[p] > 0 && contacts[p] < settings.selfCollisionSamples)
      checkedPairs_.push_back(candidates[p]);
}

}  // namespace rmpd
