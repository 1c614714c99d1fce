#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <memory>
#include <thread>
#include <vector>

#include "common/core/Problem.h"
#include "common/geometry/BoxMesh.h"
#include "common/geometry/MeshScene.h"
#include "common/geometry/RigidPose.h"

namespace {

using rmpd::MeshScene;
using rmpd::SpaceKind;
using rmpd::TriangleMesh;
using V = Eigen::Vector3d;

Eigen::Isometry3d at(double x, double y, double z, double yaw = 0.0, const V& axis = V::UnitZ()) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = V(x, y, z);
  pose.linear() = Eigen::AngleAxisd(yaw, axis.normalized()).toRotationMatrix();
  return pose;
}

/// A wall x in [4, 6] (y, z in [-10, 10]) and a 1 x 1 x 1 cube robot centred on its frame.
MeshScene wallAndCube() {
  const TriangleMesh wall = rmpd::makeBox(V(4, -10, -10), V(6, 10, 10));
  const TriangleMesh cube = rmpd::makeBox(V(-0.5, -0.5, -0.5), V(0.5, 0.5, 0.5));
  return MeshScene(SpaceKind::SE3, wall, {cube}, {-10, -10, -10}, {10, 10, 10});
}

TEST(MeshSceneTest, RobotInAWallCollides) {
  const MeshScene scene = wallAndCube();
  // Half in the wall's face.
  EXPECT_FALSE(scene.isCollisionFree(at(4.0, 0, 0)));
  EXPECT_GT(scene.signedClearance(at(4.0, 0, 0)), 0.0);
  EXPECT_NEAR(scene.signedClearance(at(4.0, 0, 0)), 0.5, 0.1);  // the penetration depth
  // Turned by 45 degrees, its corner reaches 0.707 from its centre: at 3.4 it is in.
  EXPECT_FALSE(scene.isCollisionFree(at(3.4, 0, 0, M_PI / 4)));
  EXPECT_TRUE(scene.isCollisionFree(at(3.4, 0, 0)));
  // Free, 1.0 from the wall: the clearance is minus that distance.
  EXPECT_TRUE(scene.isCollisionFree(at(2.5, 0, 0)));
  EXPECT_NEAR(scene.signedClearance(at(2.5, 0, 0)), -1.0, 0.1);
  // Across the far face, near the wall's edge.
  EXPECT_FALSE(scene.isCollisionFree(at(6.2, 9.0, -3.0)));
  EXPECT_GT(scene.signedClearance(at(6.2, 9.0, -3.0)), 0.0);
}

TEST(MeshSceneTest, RobotWhollyInsideASolidTouchesNoSurface) {
  // FCL (and so OMPL.app) only sees intersecting triangles: a robot wholly inside a thick solid is
  // "collision free". The signed clearance still says it is 0.5 deep. The built-in scenes avoid
  // solids a robot fits into for this reason.
  const MeshScene scene = wallAndCube();
  EXPECT_TRUE(scene.isCollisionFree(at(5.0, 0, 0)));
  // The cube's surface points midway along x are 1.0 from both faces of the wall.
  EXPECT_NEAR(scene.signedClearance(at(5.0, 0, 0)), 1.0, 0.1);
}

TEST(MeshSceneTest, SeveralPartsMoveTogether) {
  const TriangleMesh wall = rmpd::makeBox(V(4, -10, -10), V(6, 10, 10));
  const TriangleMesh near = rmpd::makeBox(V(-0.5, -0.5, -0.5), V(0.5, 0.5, 0.5));
  const TriangleMesh far = rmpd::makeBox(V(2.5, -0.5, -0.5), V(3.5, 0.5, 0.5));  // 3 ahead of the frame
  const MeshScene scene(SpaceKind::SE3, wall, {near, far}, {-10, -10, -10}, {10, 10, 10});
  EXPECT_FALSE(scene.isCollisionFree(at(1.0, 0, 0)));  // the far part is in the wall
  EXPECT_GT(scene.signedClearance(at(1.0, 0, 0)), 0.0);
  EXPECT_TRUE(scene.isCollisionFree(at(1.0, 0, 0, M_PI)));  // turned round, it points away
  EXPECT_LT(scene.signedClearance(at(1.0, 0, 0, M_PI)), 0.0);
}

TEST(MeshSceneTest, Se2RobotMovesInThePlaneAndTurnsAboutZ) {
  // A planar scene (extruded in z): a wall x in [-0.1, 0.1] with a gap |y| < 0.3, and a bar 2 long
  // and 0.2 wide along the robot's x axis.
  TriangleMesh env = rmpd::makeBox(V(-0.1, -5, -1), V(0.1, -0.3, 1));
  env.append(rmpd::makeBox(V(-0.1, 0.3, -1), V(0.1, 5, 1)));
  const TriangleMesh bar = rmpd::makeBox(V(-1, -0.1, -0.1), V(1, 0.1, 0.1));
  auto scene = std::make_shared<MeshScene>(SpaceKind::SE2, env, std::vector<TriangleMesh>{bar},
                                           std::vector<double>{-5, -5}, std::vector<double>{5, 5});
  const rmpd::Problem problem("planar", SpaceKind::SE2, {-5, -5}, {5, 5}, scene, std::nullopt, 0.01);
  const auto si = problem.makeSpaceInformation(3);
  auto state = [&](double x, double y, double yaw) { return problem.toState(si, {x, y, yaw}); };

  EXPECT_TRUE(si->isValid(state(0, 0, 0).get()));          // along x, through the gap
  EXPECT_FALSE(si->isValid(state(0, 0, M_PI / 2).get()));  // across the gap: hits the wall
  EXPECT_TRUE(si->isValid(state(3, 0, M_PI / 2).get()));   // away from the wall
  EXPECT_FALSE(si->isValid(state(0, 1.0, 0).get()));       // in the wall beside the gap
  EXPECT_LT(scene->signedClearance(state(0, 0, 0).get()), 0.0);
  EXPECT_GT(scene->signedClearance(state(0, 0, M_PI / 2).get()), 0.0);
  // The pose of an SE2 state: in z = 0, yawed about z.
  const Eigen::Isometry3d pose = rmpd::poseFromState(SpaceKind::SE2, state(1, 2, M_PI / 2).get());
  EXPECT_NEAR((pose * V(1, 0, 0) - V(1, 3, 0)).norm(), 0.0, 1e-12);
  // Motions: sliding through the gap along x is free, turning in it is not.
  EXPECT_TRUE(si->checkMotion(state(-3, 0, 0).get(), state(3, 0, 0).get()));
  EXPECT_FALSE(si->checkMotion(state(0, 0, 0).get(), state(0, 0, M_PI / 2).get()));
}

TEST(MeshSceneTest, NonFinitePoseIsInCollision) {
  const MeshScene scene = wallAndCube();
  Eigen::Isometry3d pose = at(0, 0, 0);
  pose.translation().x() = std::nan("");
  EXPECT_FALSE(scene.isCollisionFree(pose));
  EXPECT_EQ(scene.signedClearance(pose), std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(scene.field().distance(V(0, std::nan(""), 0))));
}

TEST(MeshSceneTest, RejectsBadInput) {
  const TriangleMesh cube = rmpd::makeBox(V(0, 0, 0), V(1, 1, 1));
  EXPECT_THROW(MeshScene(SpaceKind::R2, cube, {cube}, {0, 0}, {1, 1}), std::invalid_argument);
  EXPECT_THROW(MeshScene(SpaceKind::SE3, cube, {}, {0, 0, 0}, {1, 1, 1}), std::invalid_argument);
  EXPECT_THROW(MeshScene(SpaceKind::SE3, TriangleMesh{}, {cube}, {0, 0, 0}, {1, 1, 1}),
               std::invalid_argument);
  EXPECT_THROW(MeshScene(SpaceKind::SE3, cube, {cube}, {0, 0}, {1, 1}), std::invalid_argument);
  EXPECT_THROW(MeshScene(SpaceKind::SE3, cube, {cube}, {0, 0, 2}, {1, 1, 1}), std::invalid_argument);
}

TEST(MeshSceneTest, ConcurrentQueriesAgreeWithSequentialOnes) {
  // Many boxes and a twisted robot, queried from four threads at once: FCL's collide() on the shared
  // const BVHs, and the shared field, must give exactly the sequential answers.
  TriangleMesh env;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      env.append(rmpd::makeBox(V(i * 3, j * 3, 0), V(i * 3 + 1.5, j * 3 + 1, 2 + (i + j) % 3)));
  TriangleMesh robot = rmpd::makeBox(V(-1, -0.2, -0.2), V(1, 0.2, 0.2));
  robot.append(rmpd::makeBox(V(0.8, -0.2, -0.2), V(1.2, 1.5, 0.2)));
  auto scene = std::make_shared<MeshScene>(SpaceKind::SE3, env, std::vector<TriangleMesh>{robot},
                                           std::vector<double>{0, 0, 0}, std::vector<double>{18, 18, 4});
  const rmpd::Problem problem("boxes", SpaceKind::SE3, {0, 0, 0}, {18, 18, 4}, scene, std::nullopt, 0.01);
  const auto si = problem.makeSpaceInformation(11);
  auto sampler = si->allocStateSampler();
  std::vector<ompl::base::ScopedState<>> states;
  for (int i = 0; i < 4000; ++i) {
    states.emplace_back(si);
    sampler->sampleUniform(states.back().get());
  }
  std::vector<char> free(states.size());
  std::vector<double> clearance(states.size());
  for (std::size_t i = 0; i < states.size(); ++i) {
    free[i] = scene->isCollisionFree(states[i].get());
    clearance[i] = scene->signedClearance(states[i].get());
  }
  std::size_t collisions = 0;
  for (char f : free) collisions += f ? 0 : 1;
  ASSERT_GT(collisions, 200u);
  ASSERT_LT(collisions, states.size() - 200u);

  std::vector<std::size_t> mismatches(4, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      // Each thread walks the states in its own order, so that they overlap in time.
      for (std::size_t n = 0; n < states.size(); ++n) {
        const std::size_t i = (n * (2 * t + 1) + 977 * t) % states.size();
        if (static_cast<char>(scene->isCollisionFree(states[i].get())) != free[i]) ++mismatches[t];
        if (scene->signedClearance(states[i].get()) != clearance[i]) ++mismatches[t];
      }
    });
  }
  for (auto& th : threads) th.join();
  for (int t = 0; t < 4; ++t) EXPECT_EQ(mismatches[t], 0u) << "thread " << t;
}

}  // namespace
