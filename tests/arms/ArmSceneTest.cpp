// The arm scene's shortcuts against exact FCL: its distance never exceeds the exact distance of any
// link's shapes to the environment or of a checked pair of links (halved), and falls short of it by
// no more than its enclosing meshes are larger than the shapes; no point of the arm moves farther
// along a motion than its sweep bound. What the proof of an arm's motions rests on.
#include <gtest/gtest.h>

#include <fcl/narrowphase/distance.h>
#include <ompl/base/ScopedState.h>

#include <limits>
#include <random>

#include "common/arms/ArmScene.h"
#include "common/arms/JointSpace.h"
#include "common/arms/Ur5Arm.h"
#include "common/arms/UrdfLoader.h"
#include "common/geometry/BoxMesh.h"
#include "common/geometry/CylinderMesh.h"
#include "common/geometry/FclModel.h"

namespace rmpd {
namespace {

std::shared_ptr<const ArmModel> ur5() { return std::make_shared<const ArmModel>(armFromUrdf(ur5Urdf(), ".", "ur5")); }

/** A post in front of the arm and a thin rod across it: thick and thin obstacles. */
TriangleMesh obstacles() {
  TriangleMesh mesh = makeBox({0.45, -0.1, -0.5}, {0.55, 0.1, 0.6});
  mesh.append(makeCylinder({0.35, -0.6, 0.3}, {0.35, 0.6, 0.3}, 0.005));
  return mesh;
}

double exactDistance(const fcl::CollisionGeometryd& a, const Eigen::Isometry3d& poseA, const fcl::CollisionGeometryd& b,
                     const Eigen::Isometry3d& poseB) {
  const fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  fcl::distance(&a, fcl::Transform3d(poseA.matrix()), &b, fcl::Transform3d(poseB.matrix()), request, result);
  return std::max(0.0, result.min_distance);
}

/** The distance the arm scene is to bound, computed pair by pair with FCL and no cap. */
double exactArmDistance(const ArmScene& scene, const BvhModel& environment, const std::vector<double>& q) {
  const auto poses = scene.arm().linkPoses(q);
  const auto& links = scene.arm().links();
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t l = 0; l < links.size(); ++l)
    for (const ArmShape& shape : links[l].shapes)
      d = std::min(d, exactDistance(*shape.geometry, poses[l] * shape.origin, environment, Eigen::Isometry3d::Identity()));
  for (const auto& [a, b] : scene.collisionChecker().checkedPairs())
    for (const ArmShape& sa : links[static_cast<std::size_t>(a)].shapes)
      for (const ArmShape& sb : links[static_cast<std::size_t>(b)].shapes)
        d = std::min(d, 0.5 * exactDistance(*sa.geometry, poses[static_cast<std::size_t>(a)] * sa.origin, *sb.geometry,
                                            poses[static_cast<std::size_t>(b)] * sb.origin));
  return d;
}

std::vector<double> randomConfiguration(const ArmModel& arm, std::mt19937_64& random) {
  std::vector<double> q;
  for (const ArmJoint& joint : arm.joints()) q.push_back(std::uniform_real_distribution<double>(joint.lower, joint.upper)(random));
  return q;
}

TEST(ArmSceneTest, DistanceIsNeverMoreThanTheExactOneAndCloseToItBelowTheCap) {
  const ArmScene scene(ur5(), obstacles(), "ee_link");
  const auto environment = makeBvhModel(obstacles());
  std::mt19937_64 random(3);
  int close = 0;
  for (int i = 0; i < 300; ++i) {
    const auto q = randomConfiguration(scene.arm(), random);
    const double exact = exactArmDistance(scene, *environment, q);
    for (double cap : {0.02, 0.1, 1.0}) {
      const double bounded = scene.distanceUpTo(q, cap);
      EXPECT_LE(bounded, exact + 1e-6) << "configuration " << i << ", cap " << cap;
      // The 24-sided prisms round UR5's cylinders (radius 0.075 at most) stand 0.65 mm proud of them.
      EXPECT_GE(bounded, std::min(exact, cap) - 0.0007) << "configuration " << i << ", cap " << cap;
    }
    if (scene.distanceUpTo(q, 1.0) > 0.0) {
      EXPECT_TRUE(scene.isCollisionFree(q)) << "configuration " << i;
    }
    close += exact < 0.1 ? 1 : 0;
  }
  EXPECT_GT(close, 30) << "the test should look at configurations near the obstacles";
}

TEST(ArmSceneTest, NoPointOfTheArmTravelsFartherThanTheSweepBound) {
  const ArmScene scene(ur5(), obstacles(), "ee_link");
  const auto space = scene.makeStateSpace();
  ompl::base::ScopedState<> from(space), to(space);
  std::mt19937_64 random(5);
  const auto& links = scene.arm().links();
  for (int i = 0; i < 100; ++i) {
    const auto a = randomConfiguration(scene.arm(), random);
    auto b = a;
    // Short motions, as the proof bisects them, and long ones.
    const double scale = i % 2 == 0 ? 0.05 : 2.0;
    for (double& v : b) v += std::uniform_real_distribution<double>(-scale, scale)(random);
    setJointValues(*space, from.get(), a);
    setJointValues(*space, to.get(), b);
    const double bound = scene.sweepBound(from.get(), to.get());
    // The path length of every surface point and shape origin, on a fine polyline along the motion
    // as the space interpolates it (a polyline is never longer than the path).
    std::vector<std::vector<Eigen::Vector3d>> previous;
    std::vector<double> travelled;
    ompl::base::ScopedState<> state(space);
    for (int step = 0; step <= 200; ++step) {
      space->interpolate(from.get(), to.get(), step / 200.0, state.get());
      const auto poses = scene.arm().linkPoses(jointValues(*space, state.get()));
      std::vector<std::vector<Eigen::Vector3d>> points(links.size());
      for (std::size_t l = 0; l < links.size(); ++l)
        for (const auto& p : scene.linkPoints()[l].points()) points[l].push_back(poses[l] * p);
      if (step > 0) {
        std::size_t k = 0;
        for (std::size_t l = 0; l < links.size(); ++l)
          for (std::size_t p = 0; p < points[l].size(); ++p, ++k) travelled[k] += (points[l][p] - previous[l][p]).norm();
      } else {
        for (const auto& link : points) travelled.resize(travelled.size() + link.size(), 0.0);
      }
      previous = std::move(points);
    }
    for (double t : travelled) ASSERT_LE(t, bound + 1e-9) << "motion " << i;
  }
}

}  // namespace
}  // namespace rmpd
