#include "common/problems/BuiltinScenes.h"

#include <Eigen/Geometry>
#include <cmath>

#include "common/geometry/BoxMesh.h"

namespace rmpd {

namespace {

/// Neighbouring boxes overlap by this much, so that no two faces coincide: coincident faces would
/// make the crossing parity behind the signed distance field ambiguous. It is far below any cell.
constexpr double kOverlap = 1e-4;

void addBox(TriangleMesh& mesh, double x0, double y0, double z0, double x1, double y1, double z1) {
  mesh.append(makeBox(Eigen::Vector3d(x0, y0, z0), Eigen::Vector3d(x1, y1, z1)));
}

/** A slab x in [x0, x1] over y in [y0, y1], z in [z0, z1], with the rectangular hole
 * [holeY0, holeY1] x [holeZ0, holeZ1] through it: four boxes round the hole. */
void addWallWithHole(TriangleMesh& mesh, double x0, double x1, double y0, double y1, double z0, double z1,
                     double holeY0, double holeY1, double holeZ0, double holeZ1) {
  addBox(mesh, x0, y0, z0, x1, holeY0 + kOverlap, z1);              // beside the hole, below holeY0
  addBox(mesh, x0, holeY1 - kOverlap, z0, x1, y1, z1);              // beside it, above holeY1
  addBox(mesh, x0, holeY0, z0, x1, holeY1, holeZ0 + kOverlap);      // under it
  addBox(mesh, x0, holeY0, holeZ1 - kOverlap, x1, holeY1, z1);      // over it
}

std::vector<double> pose(double x, double y, double z, const Eigen::Quaterniond& q) {
  return {x, y, z, q.x(), q.y(), q.z(), q.w()};
}

}  // namespace

SceneDescription makeWallholeScene() {
  // Metres, with a robot 1.6 m in radius: OMPL's SE(3) distance adds translation and quaternion
  // angle (half the rotation angle) unweighted, so at this scale a motion check's step (1% of the
  // space's extent, 0.147) moves no robot point by more than 2 * 0.147 * 1.6 = 0.48 m, less than the
  // wall and a link are thick together (0.55 m): a checked motion cannot jump through the wall.
  //
  // Bounds 10 x 6 x 6; the wall is the slab x in [4.85, 5.15] with a 1.5 x 1.5 hole centred at
  // y = z = 3. It reaches 3 m past the bounds, more than the robot's radius: there is no way round.
  constexpr double wallX0 = 4.85, wallX1 = 5.15;
  constexpr double holeLo = 2.25, holeHi = 3.75;
  constexpr double lo = -3.0, hi = 9.0;
  SceneDescription scene;
  scene.name = "wallhole";
  scene.space = SpaceKind::SE3;
  addWallWithHole(scene.environment, wallX0, wallX1, lo, hi, lo, hi, holeLo, holeHi, holeLo, holeHi);

  // The robot, a crank in its x-y plane of three links 0.25 x 0.25 in section: 1.2 along -x, 1.6
  // along y, 1.2 along +x; the frame's origin at the middle of the short link. Unturned, its shadow
  // on the wall is 1.85 wide: it cannot go through the 1.5 hole without turning. Turned out of its
  // plane (rolled by about 45 degrees about x, or tilted) it fits, with little room: the smallest
  // shadow over all orientations is 1.10 across (a search over orientations). The planner has to
  // find that twist — a narrow passage in orientation — and hold it through the wall.
  constexpr double w = 0.125;  // half the section
  constexpr double arm = 1.2, half = 0.8;
  TriangleMesh robot;
  addBox(robot, -arm - w, -half - w, -w, w, -half + w, w);                 // first long link
  addBox(robot, -w, -half - w + kOverlap, -w, w, half + w - kOverlap, w);  // short link
  addBox(robot, -w, half - w, -w, arm + w, half + w, w);                   // last long link
  scene.robot.push_back(std::move(robot));

  scene.lowerBounds = {0.0, 0.0, 0.0};
  scene.upperBounds = {10.0, 6.0, 6.0};
  const Eigen::Quaterniond identity = Eigen::Quaterniond::Identity();
  scene.defaultQuery = Query{pose(2.0, 3.0, 3.0, identity), pose(8.0, 3.0, 3.0, identity)};
  return scene;
}

SceneDescription makeCorridorScene() {
  // Metres (see makeWallholeScene() for why this scale: here a step moves a point at most
  // 2 * 0.142 * 1.52 = 0.43 m, a wall and the bar are 0.5 m thick). A room 6 x 5 (x, y), 1.6 high, and a
  // corridor 0.6 wide leaving its far wall at x in [2.7, 3.3] and running 6 along y. Floor and
  // ceiling slabs cover both. The walls are 0.2 thick, thinner than the bar: FCL only sees surfaces
  // that touch, so a bar wholly inside a solid block would count as free.
  constexpr double h = 1.6, t = 0.2, slab = 0.4;
  constexpr double roomX = 6.0, roomY = 5.0, endY = 11.0;
  constexpr double c0 = 2.7, c1 = 3.3;
  SceneDescription scene;
  scene.name = "corridor";
  scene.space = SpaceKind::SE3;
  TriangleMesh& env = scene.environment;
  addBox(env, -t, -t, -slab, roomX + t, endY + t, 0.0 + kOverlap);    // floor
  addBox(env, -t, -t, h - kOverlap, roomX + t, endY + t, h + slab);   // ceiling
  addBox(env, -t, -t, 0.0, 0.0 + kOverlap, roomY + t, h);             // room wall at x = 0
  addBox(env, roomX - kOverlap, -t, 0.0, roomX + t, roomY + t, h);    // room wall at x = 6
  addBox(env, 0.0, -t, 0.0, roomX, 0.0 + kOverlap, h);                // room wall at y = 0
  addBox(env, 0.0, roomY, 0.0, c0 - t + kOverlap, roomY + t, h);      // far wall, left of the corridor
  addBox(env, c1 + t - kOverlap, roomY, 0.0, roomX, roomY + t, h);    // far wall, right of it
  addBox(env, c0 - t, roomY - kOverlap, 0.0, c0, endY + t, h);        // corridor wall, x < 2.7
  addBox(env, c1, roomY - kOverlap, 0.0, c1 + t, endY + t, h);        // corridor wall, x > 3.3
  addBox(env, c0 - kOverlap, endY, 0.0, c1 + kOverlap, endY + t, h);  // the corridor's end

  // The bar: 3 x 0.3 x 0.3, along x in its own frame, the origin at its centre. It turns in the
  // room (5 deep) but not on end (1.6 high), and in the corridor it has 0.15 to spare either side:
  // a yaw within about 0.1 rad of the corridor's axis.
  TriangleMesh robot;
  addBox(robot, -1.5, -0.15, -0.15, 1.5, 0.15, 0.15);
  scene.robot.push_back(std::move(robot));

  scene.lowerBounds = {0.0, 0.0, 0.0};
  scene.upperBounds = {roomX, endY, h};
  const Eigen::Quaterniond identity = Eigen::Quaterniond::Identity();
  const Eigen::Quaterniond alongY(Eigen::AngleAxisd(0.5 * M_PI, Eigen::Vector3d::UnitZ()));
  scene.defaultQuery = Query{pose(3.0, 2.0, 0.8, identity), pose(3.0, 8.5, 0.8, alongY)};
  return scene;
}

SceneDescription makeCageScene() {
  // Metres (see makeWallholeScene() for the scale: here a check's step, 1 % of the space's extent,
  // moves a robot point at most about 0.16 * (1 + 2 * 0.46) = 0.31 m, less than a wall and the robot
  // are thick together, 0.5 m). Bounds 14 x 8 x 3. The cage is a closed box x in [4, 9], y in [2, 6],
  // z in [0.5, 2.5] with walls 0.2 thick (thinner than the robot: FCL only sees surfaces that touch).
  // Its only opening is a 1 x 1 hole in the wall at x = 4, facing away from the goal, and a neck, a
  // square tube 1 m long, leads from the hole into the cage, as the lips of a bug trap do: inside, a
  // planner drawn towards the goal keeps hitting the wall at x = 9.
  constexpr double t = 0.2;
  constexpr double x0 = 4.0, x1 = 9.0, y0 = 2.0, y1 = 6.0, z0 = 0.5, z1 = 2.5;
  constexpr double holeY0 = 3.5, holeY1 = 4.5, holeZ0 = 1.0, holeZ1 = 2.0;
  constexpr double neckEnd = x0 + t + 1.0;
  SceneDescription scene;
  scene.name = "cage";
  scene.space = SpaceKind::SE3;
  TriangleMesh& env = scene.environment;
  addBox(env, x0, y0, z0, x1, y1, z0 + t);                                 // floor
  addBox(env, x0, y0, z1 - t, x1, y1, z1);                                 // roof
  addBox(env, x0, y0, z0 + t - kOverlap, x1, y0 + t, z1 - t + kOverlap);   // side wall, y = 2
  addBox(env, x0, y1 - t, z0 + t - kOverlap, x1, y1, z1 - t + kOverlap);   // side wall, y = 6
  addBox(env, x1 - t, y0 + t - kOverlap, z0 + t - kOverlap, x1, y1 - t + kOverlap, z1 - t + kOverlap);  // back, x = 9
  // The front wall, x = 4, with the hole.
  addWallWithHole(env, x0, x0 + t, y0 + t - kOverlap, y1 - t + kOverlap, z0 + t - kOverlap, z1 - t + kOverlap,
                  holeY0, holeY1, holeZ0, holeZ1);
  // The neck: four walls round the hole's edges, from the front wall 1 m into the cage.
  addBox(env, x0 + t - kOverlap, holeY0 - t, holeZ0 - t, neckEnd, holeY0, holeZ1 + t);  // y = 3.5 side
  addBox(env, x0 + t - kOverlap, holeY1, holeZ0 - t, neckEnd, holeY1 + t, holeZ1 + t);  // y = 4.5 side
  addBox(env, x0 + t - kOverlap, holeY0 - kOverlap, holeZ0 - t, neckEnd, holeY1 + kOverlap, holeZ0);  // below
  addBox(env, x0 + t - kOverlap, holeY0 - kOverlap, holeZ1, neckEnd, holeY1 + kOverlap, holeZ1 + t);  // above

  // The robot: a box 0.8 x 0.3 x 0.3, its frame at its centre; through the 1 m neck it fits in most
  // orientations, so the trap is in where the way out is, not in how to turn.
  TriangleMesh robot;
  addBox(robot, -0.4, -0.15, -0.15, 0.4, 0.15, 0.15);
  scene.robot.push_back(std::move(robot));

  scene.lowerBounds = {0.0, 0.0, 0.0};
  scene.upperBounds = {14.0, 8.0, 3.0};
  const Eigen::Quaterniond identity = Eigen::Quaterniond::Identity();
  scene.defaultQuery = Query{pose(7.5, 4.0, 1.5, identity), pose(12.0, 4.0, 1.5, identity)};
  return scene;
}

}  // namespace rmpd
