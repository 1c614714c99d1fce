#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include <Eigen/Geometry>
#include <cmath>

#include "common/tools/PathMetrics.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

ob::SpaceInformationPtr r2(double bound = 1e4) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  space->setBounds(-bound, bound);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setup();
  return si;
}

og::PathGeometric polyline(const ob::SpaceInformationPtr& si,
                           const std::vector<std::vector<double>>& points) {
  og::PathGeometric path(si);
  ob::ScopedState<> s(si);
  for (const auto& p : points) {
    s = p;
    path.append(s.get());
  }
  return path;
}

TEST(PathMetrics, LengthIsOmplsLength) {
  const auto path = polyline(r2(), {{0, 0}, {3, 4}, {3, 10}});
  EXPECT_DOUBLE_EQ(rmpd::pathLength(path), 11.0);
}

TEST(PathMetrics, StraightLineHasZeroQsmtWhateverItsVertices) {
  // Unevenly spaced vertices on one line, far from the origin: upsampling makes the steps equal.
  const auto path = polyline(r2(), {{100, -50}, {101, -49}, {101.5, -48.5}, {110, -40}, {130, -20}});
  EXPECT_NEAR(rmpd::smoothnessQsmt(path), 0.0, 1e-9);
  EXPECT_NEAR(rmpd::smoothnessQsmt(path, 3), 0.0, 1e-9);
}

// Hand computation for the L (0,0) -> (10,0) -> (10,10), length 20, M waypoints at spacing
// h = 20 / (M - 1).
//  M = 101, h = 0.2: the corner (10, 0) is waypoint 50. Every second difference is zero except at the
//    corner: theta_49 - 2 theta_50 + theta_51 = (9.8, 0) - 2 (10, 0) + (10, 0.2) = (-0.2, 0.2), norm
//    0.2 sqrt 2. q_smt = 0.2 sqrt 2 = 0.28284...
//  M = 100, h = 20/99: the corner lies half-way between waypoints 49 (10 - h/2, 0) and 50 (10, h/2).
//    At k = 49: (10 - 3h/2, 0) - 2 (10 - h/2, 0) + (10, h/2) = (-h/2, h/2); at k = 50:
//    (10 - h/2, 0) - 2 (10, h/2) + (10, 3h/2) = (-h/2, h/2). Each has norm h / sqrt 2, so
//    q_smt = h sqrt 2 = (20/99) sqrt 2 = 0.28570...
TEST(PathMetrics, LShapedPathMatchesHandComputation) {
  const auto path = polyline(r2(), {{0, 0}, {10, 0}, {10, 10}});
  EXPECT_NEAR(rmpd::smoothnessQsmt(path, 101), 0.2 * std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(rmpd::smoothnessQsmt(path, 100), 20.0 / 99.0 * std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(rmpd::smoothnessQsmt(path), 20.0 / 99.0 * std::sqrt(2.0), 1e-9);  // default M = 100
  // The boundary rows of the paper's A are left out, so moving the path does not change q_smt.
  const auto moved = polyline(r2(), {{1000, -500}, {1010, -500}, {1010, -490}});
  EXPECT_NEAR(rmpd::smoothnessQsmt(moved), rmpd::smoothnessQsmt(path), 1e-9);
}

TEST(PathMetrics, DegenerateInputs) {
  const auto si = r2();
  EXPECT_EQ(rmpd::smoothnessQsmt(polyline(si, {{1, 2}})), 0.0);
  EXPECT_EQ(rmpd::smoothnessQsmt(polyline(si, {{1, 2}, {1, 2}})), 0.0);
  EXPECT_EQ(rmpd::smoothnessQsmt(og::PathGeometric(si)), 0.0);
  EXPECT_THROW(rmpd::smoothnessQsmt(polyline(si, {{0, 0}, {1, 1}}), 2), std::invalid_argument);
}

ob::SpaceInformationPtr se2() {
  auto space = std::make_shared<ob::SE2StateSpace>();
  ob::RealVectorBounds bounds(2);
  bounds.setLow(-100);
  bounds.setHigh(100);
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setup();
  return si;
}

TEST(PathMetrics, Se2StraightMotionAcrossTheAngleWrapIsZero) {
  const auto si = se2();
  // Yaw from 3.0 to -3.0 the short way, through pi; intermediate vertices made by OMPL's interpolation.
  ob::ScopedState<ob::SE2StateSpace> a(si), b(si), c(si), d(si);
  a->setXY(0, 0);
  a->setYaw(3.0);
  b->setXY(10, -4);
  b->setYaw(-3.0);
  si->getStateSpace()->interpolate(a.get(), b.get(), 0.3, c.get());
  si->getStateSpace()->interpolate(a.get(), b.get(), 0.8, d.get());
  og::PathGeometric path(si);
  for (const ob::State* s : {a.get(), c.get(), d.get(), b.get()}) path.append(s);
  EXPECT_NEAR(rmpd::smoothnessQsmt(path), 0.0, 1e-9);
}

// Turn in place by 1 rad, then drive 1 forward. OMPL's SE(2) distance weighs rotation by 0.5: the
// legs are 0.5 and 1 long, 1.5 in all; with M = 31, h = 0.05 and the corner is waypoint 10. The
// increments in (x, y, 0.5 yaw) are (0, 0, h) before and (h, 0, 0) after, so the one non-zero second
// difference is (h, 0, -h): q_smt = h sqrt 2 = 0.05 sqrt 2.
TEST(PathMetrics, Se2TurnThenDriveMatchesHandComputation) {
  const auto si = se2();
  ob::ScopedState<ob::SE2StateSpace> a(si), b(si), c(si);
  a->setXY(0, 0);
  a->setYaw(0);
  b->setXY(0, 0);
  b->setYaw(1.0);
  c->setXY(1, 0);
  c->setYaw(1.0);
  og::PathGeometric path(si);
  for (const ob::State* s : {a.get(), b.get(), c.get()}) path.append(s);
  EXPECT_NEAR(rmpd::smoothnessQsmt(path, 31), 0.05 * std::sqrt(2.0), 1e-9);
}

ob::SpaceInformationPtr se3() {
  auto space = std::make_shared<ob::SE3StateSpace>();
  ob::RealVectorBounds bounds(3);
  bounds.setLow(-100);
  bounds.setHigh(100);
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setup();
  return si;
}

void setPose(ob::ScopedState<ob::SE3StateSpace>& s, Eigen::Vector3d t, Eigen::Quaterniond q) {
  s->setXYZ(t.x(), t.y(), t.z());
  q.normalize();
  s->rotation().x = q.x();
  s->rotation().y = q.y();
  s->rotation().z = q.z();
  s->rotation().w = q.w();
}

TEST(PathMetrics, Se3GeodesicIsZero) {
  const auto si = se3();
  ob::ScopedState<ob::SE3StateSpace> a(si), b(si), c(si), d(si);
  setPose(a, {0, 0, 0}, Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized())));
  setPose(b, {5, 2, 1}, Eigen::Quaterniond(Eigen::AngleAxisd(2.5, Eigen::Vector3d(-1, 0, 1).normalized())));
  si->getStateSpace()->interpolate(a.get(), b.get(), 0.25, c.get());
  si->getStateSpace()->interpolate(a.get(), b.get(), 0.6, d.get());
  og::PathGeometric path(si);
  for (const ob::State* s : {a.get(), c.get(), d.get(), b.get()}) path.append(s);
  EXPECT_NEAR(rmpd::smoothnessQsmt(path), 0.0, 1e-7);
}

// Rotate in place by 1 rad about z (OMPL's SO(3) distance: half the angle, 0.5), then translate 0.5
// along x: length 1, M = 101, h = 0.01, the corner is waypoint 50. Increments (translation | axis *
// angle / 2) are (0 0 0 | 0 0 h) then (h 0 0 | 0 0 0): q_smt = h sqrt 2 = 0.01 sqrt 2.
TEST(PathMetrics, Se3TurnThenDriveMatchesHandComputation) {
  const auto si = se3();
  ob::ScopedState<ob::SE3StateSpace> a(si), b(si), c(si);
  const Eigen::Quaterniond turned(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ()));
  setPose(a, {0, 0, 0}, Eigen::Quaterniond::Identity());
  setPose(b, {0, 0, 0}, turned);
  setPose(c, {0.5, 0, 0}, turned);
  og::PathGeometric path(si);
  for (const ob::State* s : {a.get(), b.get(), c.get()}) path.append(s);
  EXPECT_NEAR(path.length(), 1.0, 1e-12);
  EXPECT_NEAR(rmpd::smoothnessQsmt(path, 101), 0.01 * std::sqrt(2.0), 1e-9);
}

}  // namespace
