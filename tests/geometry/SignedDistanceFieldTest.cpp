#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "common/geometry/BoxMesh.h"
#include "common/geometry/PointCover.h"
#include "common/geometry/SignedDistanceField.h"
#include "common/geometry/SurfaceSampler.h"
#include "common/geometry/TriangleDistance.h"

namespace {

using rmpd::SignedDistanceField;
using rmpd::TriangleMesh;
using V = Eigen::Vector3d;

TriangleMesh unitCube() {
  return rmpd::makeBox(V(0, 0, 0), V(1, 1, 1));
}

TriangleMesh reversed(const TriangleMesh& mesh) {
  TriangleMesh r = mesh;
  for (auto& t : r.triangles) std::swap(t[1], t[2]);
  return r;
}

/// A pose about `center`, up to `spread` off it along each axis, turned by up to 3 rad.
Eigen::Isometry3d randomPose(std::mt19937& rng, const V& center, const V& spread) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = center + spread.cwiseProduct(V(unit(rng), unit(rng), unit(rng)));
  pose.linear() = Eigen::AngleAxisd(3.0 * unit(rng), V(unit(rng), unit(rng), 1.0).normalized()).toRotationMatrix();
  return pose;
}

/// largestPenetration's contract under a ceiling: exact up to it; above it, past the ceiling and no
/// larger than the exact value. Counts in `cut` the answers that stopped below the exact one.
void expectCeilingContract(double bounded, double exact, double ceiling, int trial, int& cut) {
  if (exact <= ceiling) {
    EXPECT_EQ(bounded, exact) << trial;
    return;
  }
  EXPECT_GT(bounded, ceiling) << trial;
  EXPECT_LE(bounded, exact) << trial;
  cut += bounded < exact ? 1 : 0;
}

TEST(SignedDistanceFieldTest, CubeInsideNegativeOutsidePositive) {
  const SignedDistanceField f(unitCube(), V(-1, -1, -1), V(2, 2, 2), 200000);
  const double h = f.cellSize();
  EXPECT_NEAR(f.distance(V(0.5, 0.5, 0.5)), -0.5, 2 * h);
  // Near a face the band is exact and a plane interpolates exactly, up to the 16-bit storage
  // (a 64th of a cell).
  const double q = h / 64;
  EXPECT_NEAR(f.distance(V(0.5, 0.4, 1.02)), 0.02, q);
  EXPECT_NEAR(f.distance(V(0.5, 0.4, 0.98)), -0.02, q);
  EXPECT_NEAR(f.distance(V(0.3, -0.05, 0.6)), 0.05, q);
  // Far outside, in the grid and beyond it (clamped, plus the distance to the grid's box).
  EXPECT_NEAR(f.distance(V(0.5, 0.5, 1.9)), 0.9, 2 * h);
  EXPECT_NEAR(f.distance(V(0.5, 0.5, 5.0)), 4.0, 3 * h);
  EXPECT_GT(f.buildSeconds(), 0.0);
  EXPECT_EQ(f.memoryBytes(), f.nodeCount() * 2);
  EXPECT_LE(f.nodeCount(), 200000u);
}

TEST(SignedDistanceFieldTest, DoubleSidedFacesCountOnce) {
  // SketchUp exports every face twice, once per side.
  TriangleMesh cube = unitCube();
  cube.append(reversed(unitCube()));
  const SignedDistanceField f(cube, V(-1, -1, -1), V(2, 2, 2), 200000);
  EXPECT_LT(f.distance(V(0.5, 0.5, 0.5)), -0.4);
  EXPECT_NEAR(f.distance(V(0.5, 0.4, 1.02)), 0.02, f.cellSize() / 64);
}

TEST(SignedDistanceFieldTest, TouchingSolidsWithASharedFaceAreBothInside) {
  // Two double-sided cubes sharing the face x = 1: the shared face comes four times.
  TriangleMesh two = unitCube();
  two.append(reversed(unitCube()));
  const TriangleMesh right = rmpd::makeBox(V(1, 0, 0), V(2, 1, 1));
  two.append(right);
  two.append(reversed(right));
  const SignedDistanceField f(two, V(-1, -1, -1), V(3, 2, 2), 300000);
  EXPECT_LT(f.distance(V(0.5, 0.5, 0.5)), -0.3);
  EXPECT_LT(f.distance(V(1.5, 0.5, 0.5)), -0.3);
  EXPECT_GT(f.distance(V(2.5, 0.5, 0.5)), 0.3);
}

TEST(SignedDistanceFieldTest, AirOfAClosedRoomIsOutside) {
  // Six slabs 0.2 thick around the air [0, 2]^3: a flood fill from the border would call it inside.
  TriangleMesh room;
  const double t = 0.2;
  room.append(rmpd::makeBox(V(-t, -t, -t), V(2 + t, 2 + t, 0)));
  room.append(rmpd::makeBox(V(-t, -t, 2), V(2 + t, 2 + t, 2 + t)));
  room.append(rmpd::makeBox(V(-t, -t, 0), V(0, 2 + t, 2)));
  room.append(rmpd::makeBox(V(2, -t, 0), V(2 + t, 2 + t, 2)));
  room.append(rmpd::makeBox(V(0, -t, 0), V(2, 0, 2)));
  room.append(rmpd::makeBox(V(0, 2, 0), V(2, 2 + t, 2)));
  const SignedDistanceField f(room, V(-1, -1, -1), V(3, 3, 3), 400000);
  const double h = f.cellSize();
  EXPECT_NEAR(f.distance(V(1, 1, 1)), 1.0, 2 * h);
  EXPECT_NEAR(f.distance(V(1, 1, 0.1)), 0.1, h / 64);
  EXPECT_LT(f.distance(V(1, 1, -0.1)), -0.05);
  EXPECT_LT(f.distance(V(-0.1, 1, 1)), -0.05);
  EXPECT_GT(f.distance(V(-0.5, 1, 1)), 0.2);
}

TEST(SignedDistanceFieldTest, OpenSheetGetsASkin) {
  // A single square, no volume: outside on both sides. With a skin it reads as a thin slab.
  TriangleMesh sheet;
  sheet.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  sheet.triangles = {{0, 1, 2}, {0, 2, 3}};
  const SignedDistanceField bare(sheet, V(-1, -1, -1), V(2, 2, 1), 200000);
  const double h = bare.cellSize();
  const double skin = 0.8 * h;
  const SignedDistanceField skinned(sheet, V(-1, -1, -1), V(2, 2, 1), 200000, skin);
  const V onSheet(0.43, 0.57, 0.0);
  EXPECT_GE(bare.distance(onSheet), 0.0);
  EXPECT_LT(skinned.distance(onSheet), 0.0);
  EXPECT_GT(skinned.distance(V(0.43, 0.57, 0.5)), 0.5 - skin - 1e-3);
  EXPECT_GT(skinned.distance(V(0.43, 0.57, -0.5)), 0.5 - skin - 1e-3);
  // A closed solid gets no skin.
  const SignedDistanceField cube(unitCube(), V(-1, -1, -1), V(2, 2, 2), 200000, 0.8 * h);
  EXPECT_NEAR(cube.distance(V(0.5, 0.4, 1.02)), 0.02, cube.cellSize() / 64);
}

TEST(SignedDistanceFieldTest, LargestPenetrationIsTheWorstPoint) {
  const SignedDistanceField f(unitCube(), V(-1, -1, -1), V(2, 2, 2), 100000);
  const std::vector<V> points = {{0, 0, 0}, {0.3, 0, 0}, {0, 0.5, 0}};
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = V(0.2, 0.3, 0.5);
  pose.linear() = Eigen::AngleAxisd(0.7, V(0, 0, 1)).toRotationMatrix();
  double expected = -1e9;
  for (const auto& p : points) expected = std::max(expected, -f.distance(pose * p));
  EXPECT_NEAR(f.largestPenetration(pose, points), expected, 1e-9);
  EXPECT_GT(expected, 0.0);  // all three points are inside the cube
}

TEST(SignedDistanceFieldTest, LargestPenetrationWithACeilingIsExactUpToItAndABoundAboveIt) {
  const SignedDistanceField f(unitCube(), V(-1, -1, -1), V(2, 2, 2), 100000);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<V> points;
  for (int i = 0; i < 200; ++i) points.push_back(0.4 * V(unit(rng), unit(rng), unit(rng)));
  int cut = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Eigen::Isometry3d pose = randomPose(rng, V(0.5, 0.5, 0.5), V(0.9, 0.9, 0.9));
    const double exact = f.largestPenetration(pose, points);
    const double ceiling = exact + 0.2 * unit(rng);
    std::size_t deepest = static_cast<std::size_t>(trial) % (points.size() + 3);  // some out of range
    const double bounded = f.largestPenetration(pose, points, ceiling, deepest);
    expectCeilingContract(bounded, exact, ceiling, trial, cut);
    ASSERT_LT(deepest, points.size());
    EXPECT_NEAR(-f.distance(pose * points[deepest]), bounded, 1e-9) << "deepest names the point that gave it";
  }
  EXPECT_GT(cut, 100) << "some queries must actually stop early";
}

/// A cube and a skinned open sheet beside it: the sheet's skin makes the field steeper than a distance.
SignedDistanceField cubeAndSheet() {
  TriangleMesh mesh = unitCube();
  TriangleMesh sheet;
  sheet.vertices = {{1.5, 0, 0}, {2.5, 0, 0}, {2.5, 1, 0.3}, {1.5, 1, 0.3}};
  sheet.triangles = {{0, 1, 2}, {0, 2, 3}};
  mesh.append(sheet);
  return SignedDistanceField(mesh, V(-1, -1, -1), V(3.5, 2, 2), 150000, 0.05);
}

TEST(SignedDistanceFieldTest, SlopeBoundHoldsBetweenAnyTwoPointsOfTheBall) {
  const SignedDistanceField f = cubeAndSheet();
  const double h = f.cellSize();
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  double steepest = 0.0;
  for (int trial = 0; trial < 20000; ++trial) {
    // Centres in the grid and beyond it (where the field clamps), balls up to 20 cells across.
    const V center = V(1.25, 0.5, 0.5) + V(2.6 * unit(rng), 1.8 * unit(rng), 1.8 * unit(rng));
    const double radius = 10.0 * h * (0.5 + 0.5 * unit(rng));
    const double bound = f.slopeBound(center, radius);
    const auto inBall = [&] {
      V offset;
      do offset = V(unit(rng), unit(rng), unit(rng));
      while (offset.norm() > 1.0);
      return V(center + radius * offset);
    };
    const V a = inBall();
    const V b = trial % 2 == 0 ? inBall() : V(a + 0.05 * h * V(unit(rng), unit(rng), unit(rng)));
    const double slope = std::abs(f.distance(a) - f.distance(b)) / (a - b).norm();
    ASSERT_LE(slope, bound * (1 + 1e-9)) << "trial " << trial;
    steepest = std::max(steepest, slope);
  }
  EXPECT_GT(steepest, 1.0) << "the skin and the interpolation make the field steeper than 1 somewhere";
  EXPECT_LT(f.slopeBound(V(0.5, 0.5, 1.6), 2 * h), 2.0) << "above the cube, a distance's slope (up to sqrt 3)";
}

TEST(SignedDistanceFieldTest, ReadingACoverGivesTheValueOfReadingEveryPoint) {
  const SignedDistanceField f = cubeAndSheet();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<V> points;
  for (int i = 0; i < 400; ++i) points.push_back(V(0.6 * unit(rng), 0.2 * unit(rng), 0.1 * unit(rng)));
  const rmpd::PointCover cover(points, 16);
  std::size_t deepest = 0;
  int cut = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const Eigen::Isometry3d pose = randomPose(rng, V(1.25, 0.5, 0.5), V(2.0, 1.0, 1.0));
    const double exact = f.largestPenetration(pose, points);
    ASSERT_EQ(f.largestPenetration(pose, cover, std::numeric_limits<double>::infinity(), deepest), exact) << trial;
    ASSERT_NEAR(-f.distance(pose * cover.points()[deepest]), exact, 1e-9) << "deepest names the point that gave it";
    const double ceiling = exact + 0.2 * unit(rng);
    deepest = static_cast<std::size_t>(trial) % (points.size() + 3);  // some out of range
    const double bounded = f.largestPenetration(pose, cover, ceiling, deepest);
    expectCeilingContract(bounded, exact, ceiling, trial, cut);
  }
  EXPECT_GT(cut, 100) << "some queries must actually stop early";
}

/// The distance from `p` to the nearest triangle of `mesh`, by brute force.
double exactDistance(const TriangleMesh& mesh, const V& p) {
  double nearest = std::numeric_limits<double>::infinity();
  for (const auto& t : mesh.triangles)
    nearest = std::min(
        nearest, rmpd::distanceToTriangle(p, mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]));
  return nearest;
}

/// Disjoint random boxes in [0, 10]^3, at least 0.2 apart: their corners and their mesh.
struct BoxSoup {
  std::vector<std::pair<V, V>> boxes;
  TriangleMesh mesh;
};

BoxSoup boxSoup(std::mt19937& rng, std::size_t count) {
  std::uniform_real_distribution<double> pos(0.0, 9.0), size(0.3, 1.0);
  BoxSoup soup;
  while (soup.boxes.size() < count) {
    const V lo(pos(rng), pos(rng), pos(rng));
    const V hi = lo + V(size(rng), size(rng), size(rng));
    bool clear = true;
    for (const auto& [a, b] : soup.boxes)
      if ((lo.array() < b.array() + 0.2).all() && (hi.array() + 0.2 > a.array()).all()) clear = false;
    if (!clear) continue;
    soup.boxes.emplace_back(lo, hi);
    soup.mesh.append(rmpd::makeBox(lo, hi));
  }
  return soup;
}

TEST(SignedDistanceFieldTest, ReadingNeverExceedsTheDistanceByMoreThanItsErrorBound) {
  std::mt19937 rng(17);
  TriangleMesh sheet;  // an open square: outside on both sides, given a skin
  sheet.vertices = {{0, 0, 5}, {10, 0, 5.3}, {10, 10, 5}, {0, 10, 4.6}};
  sheet.triangles = {{0, 1, 2}, {0, 2, 3}};
  TriangleMesh room;  // a closed room's air reads outside
  room.append(rmpd::makeBox(V(1, 1, 1), V(9, 9, 1.3)));
  room.append(rmpd::makeBox(V(1, 1, 8.7), V(9, 9, 9)));
  room.append(rmpd::makeBox(V(1, 1, 1.3), V(1.3, 9, 8.7)));
  room.append(rmpd::makeBox(V(8.7, 1, 1.3), V(9, 9, 8.7)));
  const std::vector<TriangleMesh> meshes = {boxSoup(rng, 12).mesh, sheet, room};
  std::uniform_real_distribution<double> any(-1.0, 11.0);
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    const SignedDistanceField f(meshes[m], V(-1, -1, -1), V(11, 11, 11), 300000, m == 1 ? 0.1 : 0.0);
    double worstExcess = -std::numeric_limits<double>::infinity();
    double worstNearExcess = worstExcess;  // where the tighter bound holds
    double tighter = f.readingError();
    int near = 0;
    for (int i = 0; i < 20000; ++i) {
      const V p(any(rng), any(rng), any(rng));
      const double excess = f.distance(p) - exactDistance(meshes[m], p);
      worstExcess = std::max(worstExcess, excess);
      ASSERT_LE(excess, f.readingError()) << "mesh " << m << " at " << p.transpose();
      const double bound = f.readingErrorAt(p);
      ASSERT_LE(bound, f.readingError());
      ASSERT_LE(excess, bound) << "mesh " << m << " at " << p.transpose();
      if (bound < f.readingError()) {
        ++near;
        tighter = bound;
        worstNearExcess = std::max(worstNearExcess, excess);
      }
    }
    EXPECT_GT(worstExcess, 0.0) << "mesh " << m << ": the field should overstate somewhere";
    EXPECT_GT(near, 1000) << "mesh " << m << ": the tighter bound should hold near the surface";
    std::printf(
        "mesh %zu: worst overstatement %.3f cells (bound %.3f); %d points under the tighter bound "
        "(%.3f cells), worst there %.3f cells\n",
        m, worstExcess / f.cellSize(), f.readingError() / f.cellSize(), near, tighter / f.cellSize(),
        worstNearExcess / f.cellSize());
  }
}

TEST(SignedDistanceFieldTest, ProvesClearanceOnlyWhereEveryPointNearTheCoverIsThatFar) {
  std::mt19937 rng(23);
  const TriangleMesh obstacles = boxSoup(rng, 12).mesh;
  const SignedDistanceField f(obstacles, V(-1, -1, -1), V(11, 11, 11), 300000);
  TriangleMesh robot = rmpd::makeBox(V(-0.6, -0.1, -0.1), V(0.6, 0.1, 0.1));
  robot.append(rmpd::makeBox(V(-0.1, 0.1, -0.1), V(0.1, 0.5, 0.1)));
  const rmpd::PointCover cover(rmpd::sampleSurface(robot, 200).points);
  const double spread = 0.05;
  std::uniform_real_distribution<double> unit(-1.0, 1.0), clearanceOf(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::size_t hint = 0;
  int proved = 0, refused = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const Eigen::Isometry3d pose = randomPose(rng, V(5, 5, 5), V(6, 6, 6));
    const double clearance = trial % 2 == 0 ? 0.0 : clearanceOf(rng);
    if (!f.provesClearance(pose, cover, spread, clearance, hint)) {
      ++refused;
      continue;
    }
    ++proved;
    for (const V& p : cover.points()) {
      const V offset(gauss(rng), gauss(rng), gauss(rng));
      const V x = pose * p + spread * std::abs(unit(rng)) * offset.normalized();
      ASSERT_GT(exactDistance(obstacles, x), clearance) << "trial " << trial;
    }
  }
  EXPECT_GT(proved, 400);
  EXPECT_GT(refused, 200);
  // Nothing is proved of a pose that is not finite, nor for a negative clearance.
  Eigen::Isometry3d broken = Eigen::Isometry3d::Identity();
  broken.translation().x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(f.provesClearance(broken, cover, spread, 0.0, hint));
  EXPECT_FALSE(f.provesClearance(Eigen::Isometry3d::Identity(), cover, spread, -1.0, hint));
}

TEST(SignedDistanceFieldTest, RejectsBadInput) {
  EXPECT_THROW(SignedDistanceField(TriangleMesh{}, V(0, 0, 0), V(1, 1, 1), 1000), std::invalid_argument);
  EXPECT_THROW(SignedDistanceField(unitCube(), V(0, 0, 0), V(0, 1, 1), 1000), std::invalid_argument);
  EXPECT_THROW(SignedDistanceField(unitCube(), V(0, 0, 0), V(1, 1, 1), 5), std::invalid_argument);
}

TEST(SignedDistanceFieldTest, SignMatchesARandomBoxSoup) {
  // Disjoint random boxes; points well away from the surfaces must have the right sign.
  std::mt19937 rng(7);
  const auto [boxes, mesh] = boxSoup(rng, 12);
  const SignedDistanceField f(mesh, V(-1, -1, -1), V(11, 11, 11), 500000);
  std::uniform_real_distribution<double> any(-0.5, 10.5);
  int checked = 0;
  for (int i = 0; i < 20000; ++i) {
    const V p(any(rng), any(rng), any(rng));
    double nearest = 1e9;
    bool inside = false;
    for (const auto& [a, b] : boxes) {
      const V outside = (a - p).cwiseMax(p - b).cwiseMax(V::Zero());
      const double d = outside.norm() > 0 ? outside.norm() : -(p - a).cwiseMin(b - p).minCoeff();
      if (d < 0) inside = true;
      nearest = std::min(nearest, std::abs(d));
    }
    if (nearest < 2 * f.cellSize()) continue;
    ++checked;
    EXPECT_EQ(f.distance(p) < 0, inside) << "at " << p.transpose();
  }
  EXPECT_GT(checked, 10000);
}

}  // namespace
