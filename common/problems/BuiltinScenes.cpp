#include "common/problems/BuiltinScenes.h"

#include <Eigen/Geometry>
#include <cmath>

#include "common/geometry/BoxMesh.h"

namespace rmpd {

namespace {

/// Neighbouring boxes overlap by this much, so that no two faces coincide: coincident faces would
/// make the crossing parity behind the signed distance field ambiguous. It is far below any cell.
constexpr double kOverlap = 1e-3;

void addBox(TriangleMesh& mesh, double x0, double y0, double z0, double x1, double y1, double z1) {
  mesh.append(makeBox(Eigen::Vector3d(x0, y0, z0), Eigen::Vector3d(x1, y1, z1)));
}

std::vector<double> pose(double x, double y, double z, const Eigen::Quaterniond& q) {
  return {x, y, z, q.x(), q.y(), q.z(), q.w()};
}

}  // namespace

SceneDescription makeWallholeScene() {
  // Bounds 100 x 60 x 60; the wall is the plane x in [48, 52] with an 8 x 8 hole centred at
  // y = z = 30. It reaches past the bounds by more than the robot's radius, so there is no way round.
  constexpr double wallX0 = 48.0, wallX1 = 52.0;
  constexpr double holeLo = 26.0, holeHi = 34.0;
  constexpr double far = 40.0;  // how far the wall reaches past the bounds
  SceneDescription scene;
  scene.name = "wallhole";
  scene.space = SpaceKind::SE3;
  TriangleMesh& env = scene.environment;
  addBox(env, wallX0, -far, -far, wallX1, holeLo + kOverlap, 60.0 + far);               // y below the hole
  addBox(env, wallX0, holeHi - kOverlap, -far, wallX1, 60.0 + far, 60.0 + far);         // y above the hole
  addBox(env, wallX0, holeLo, -far, wallX1, holeHi, holeLo + kOverlap);                 // under the hole
  addBox(env, wallX0, holeLo, holeHi - kOverlap, wallX1, holeHi, 60.0 + far);           // over the hole

  // The crank, in the x-y plane, cross-section 2.5 x 2.5: a long link along x, a short one along y,
  // a long one along x again; the frame's origin at the middle of the short link.
  constexpr double w = 1.25;  // half the cross-section
  TriangleMesh robot;
  addBox(robot, -14.0 - w, -4.0 - w, -w, w, -4.0 + w, w);   // first long link, ends at (0, -4)
  addBox(robot, -w, -4.0 - w + kOverlap, -w, w, 4.0 + w - kOverlap, w);  // short link along y
  addBox(robot, -w, 4.0 - w, -w, 14.0 + w, 4.0 + w, w);     // second long link, from (0, 4)
  scene.robot.push_back(std::move(robot));

  scene.lowerBounds = {0.0, 0.0, 0.0};
  scene.upperBounds = {100.0, 60.0, 60.0};
  const Eigen::Quaterniond identity = Eigen::Quaterniond::Identity();
  scene.defaultQuery = Query{pose(20.0, 30.0, 30.0, identity), pose(80.0, 30.0, 30.0, identity)};
  return scene;
}

SceneDescription makeCorridorScene() {
  // A room 60 x 50 (x, y), 16 high, and a corridor 6 wide leaving its far wall at x in [27, 33] and
  // running 60 along y. Floor and ceiling slabs cover both. The walls are 2 thick, thinner than the
  // bar: as FCL only sees surfaces that touch, a bar wholly inside a solid block would be "free".
  constexpr double h = 16.0, t = 2.0, slab = 4.0;
  constexpr double roomY = 50.0, endY = 110.0;
  constexpr double c0 = 27.0, c1 = 33.0;
  SceneDescription scene;
  scene.name = "corridor";
  scene.space = SpaceKind::SE3;
  TriangleMesh& env = scene.environment;
  addBox(env, -t, -t, -slab, 60.0 + t, endY + t, 0.0 + kOverlap);  // floor
  addBox(env, -t, -t, h - kOverlap, 60.0 + t, endY + t, h + slab);  // ceiling
  addBox(env, -t, -t, 0.0, 0.0 + kOverlap, roomY + t, h);           // room wall at x = 0
  addBox(env, 60.0 - kOverlap, -t, 0.0, 60.0 + t, roomY + t, h);    // room wall at x = 60
  addBox(env, 0.0, -t, 0.0, 60.0, 0.0 + kOverlap, h);               // room wall at y = 0
  addBox(env, 0.0, roomY, 0.0, c0 - t + kOverlap, roomY + t, h);         // far wall, left of the corridor
  addBox(env, c1 + t - kOverlap, roomY, 0.0, 60.0, roomY + t, h);        // far wall, right of it
  addBox(env, c0 - t, roomY - kOverlap, 0.0, c0, endY + t, h);           // corridor wall, x < 27
  addBox(env, c1, roomY - kOverlap, 0.0, c1 + t, endY + t, h);           // corridor wall, x > 33
  addBox(env, c0 - kOverlap, endY, 0.0, c1 + kOverlap, endY + t, h);     // the corridor's end

  // The bar: 30 x 3 x 3, along x in its own frame, the origin at its centre.
  TriangleMesh robot;
  addBox(robot, -15.0, -1.5, -1.5, 15.0, 1.5, 1.5);
  scene.robot.push_back(std::move(robot));

  scene.lowerBounds = {0.0, 0.0, 0.0};
  scene.upperBounds = {60.0, endY, h};
  const Eigen::Quaterniond identity = Eigen::Quaterniond::Identity();
  const Eigen::Quaterniond alongY(Eigen::AngleAxisd(0.5 * M_PI, Eigen::Vector3d::UnitZ()));
  scene.defaultQuery = Query{pose(30.0, 20.0, 8.0, identity), pose(30.0, 85.0, 8.0, alongY)};
  return scene;
}

}  // namespace rmpd
