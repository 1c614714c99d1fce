// CollisionWitnesses: a remembered pair of crossing triangles proves a collision only while the two
// still cross; the most recent pairs are kept, and a pair found crossing again moves to the front.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "common/geometry/BoxMesh.h"
#include "common/geometry/CollisionWitnesses.h"
#include "common/geometry/FclModel.h"

namespace {

using V = Eigen::Vector3d;

/// A robot of one triangle in the x-y plane about the origin.
std::shared_ptr<const rmpd::BvhModel> oneTriangle() {
  rmpd::TriangleMesh mesh;
  mesh.vertices = {{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}};
  mesh.triangles = {{0, 1, 2}};
  return rmpd::makeBvhModel(mesh);
}

fcl::Transform3d at(const V& translation) {
  fcl::Transform3d pose = fcl::Transform3d::Identity();
  pose.translation() = translation;
  return pose;
}

/// A wall whose face x = 0.5 cuts through the robot's triangle at the origin (triangles 0-11), and a
/// box far from it (12-23).
std::shared_ptr<const rmpd::BvhModel> wallAndFarBox() {
  rmpd::TriangleMesh mesh = rmpd::makeBox(V(0.5, -5, -5), V(0.6, 5, 5));
  mesh.append(rmpd::makeBox(V(10, -1, -1), V(11, 1, 1)));
  return rmpd::makeBvhModel(mesh);
}

/// A wall triangle that crosses the robot's at the origin, found by remembering each in turn.
int crossingWallTriangle(const rmpd::BvhModel& robot, const rmpd::BvhModel& environment) {
  for (int t = 0; t < 12; ++t) {
    rmpd::CollisionWitnesses one;
    one.remember(0, t);
    if (one.anyCrosses(robot, environment, at(V::Zero()))) return t;
  }
  return -1;
}

TEST(CollisionWitnessesTest, ARememberedPairProvesACollisionOnlyWhileItsTrianglesCross) {
  const auto robot = oneTriangle();
  const auto environment = wallAndFarBox();
  rmpd::CollisionWitnesses witnesses;
  EXPECT_FALSE(witnesses.anyCrosses(*robot, *environment, at(V::Zero())));  // nothing remembered yet
  const int crossing = crossingWallTriangle(*robot, *environment);
  ASSERT_GE(crossing, 0) << "some face of the wall crosses the triangle";
  witnesses.remember(0, crossing);
  EXPECT_TRUE(witnesses.anyCrosses(*robot, *environment, at(V(0.05, 0.02, 0.0))));  // still across it
  EXPECT_FALSE(witnesses.anyCrosses(*robot, *environment, at(V(-3, 0, 0))));        // clear of the wall
  for (int t = 12; t < 24; ++t) {  // no far triangle crosses the robot's
    rmpd::CollisionWitnesses far;
    far.remember(0, t);
    EXPECT_FALSE(far.anyCrosses(*robot, *environment, at(V::Zero()))) << t;
  }
}

TEST(CollisionWitnessesTest, KeepsTheMostRecentPairsAndMovesAPairFoundAgainToTheFront) {
  const auto robot = oneTriangle();
  const auto environment = wallAndFarBox();
  const int crossing = crossingWallTriangle(*robot, *environment);
  ASSERT_GE(crossing, 0);
  const auto capacity = static_cast<int>(rmpd::CollisionWitnesses::kCapacity);

  rmpd::CollisionWitnesses dropped;
  dropped.remember(0, crossing);
  for (int k = 0; k < capacity; ++k) dropped.remember(0, 12 + k);
  EXPECT_EQ(dropped.size(), rmpd::CollisionWitnesses::kCapacity);
  EXPECT_FALSE(dropped.anyCrosses(*robot, *environment, at(V::Zero()))) << "the oldest pair is dropped";

  rmpd::CollisionWitnesses kept;
  kept.remember(0, crossing);
  for (int k = 0; k < capacity - 1; ++k) kept.remember(0, 12 + k);
  EXPECT_TRUE(kept.anyCrosses(*robot, *environment, at(V::Zero()))) << "the oldest of a full set is kept";
  for (int k = 0; k < capacity - 1; ++k) kept.remember(0, 12 + k);
  EXPECT_TRUE(kept.anyCrosses(*robot, *environment, at(V::Zero()))) << "found again, it moved to the front";
}

TEST(CollisionWitnessesTest, SkipsPairsOutOfRangeOfTheModels) {
  const auto robot = oneTriangle();
  const auto environment = wallAndFarBox();
  rmpd::CollisionWitnesses witnesses;
  witnesses.remember(7, 0);   // a robot triangle that does not exist
  witnesses.remember(0, 99);  // nor this environment triangle
  witnesses.remember(-1, -1);
  EXPECT_FALSE(witnesses.anyCrosses(*robot, *environment, at(V::Zero())));
}

}  // namespace
