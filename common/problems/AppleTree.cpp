#include "common/problems/AppleTree.h"

#include <Eigen/Geometry>
#include <cmath>

#include "common/geometry/BoxMesh.h"
#include "common/geometry/CylinderMesh.h"

namespace rmpd {

namespace {

/** splitmix64 and its doubles: the same numbers on every platform and standard library. */
class TreeRandom {
 public:
  explicit TreeRandom(std::uint64_t seed) : state_(seed) {}
  double uniform(double low, double high) { return low + (high - low) * static_cast<double>(next() >> 11) * 0x1.0p-53; }
  int integer(int low, int high) { return low + static_cast<int>(next() % static_cast<std::uint64_t>(high - low + 1)); }

 private:
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  std::uint64_t state_;
};

// The trellis and the tree, metres, in the arm's frame (its base at the origin, 0.6 m above the
// ground, as on a pruning platform).
constexpr double kGround = -0.6;
constexpr double kWireHeights[] = {-0.1, 0.25, 0.6};
constexpr double kWireRadius = 0.0025;
constexpr double kRowHalfLength = 1.1;  // posts at both ends, beyond the arm's reach
constexpr double kTrunkTop = 1.0;
constexpr double kShootOverlap = 0.004;  // a shoot starts inside its scaffold: no gap, no coincident faces

}  // namespace

AppleTree makeAppleTree(std::uint64_t seed, double rowDistance) {
  TreeRandom random(seed);
  AppleTree tree;
  TriangleMesh& mesh = tree.mesh;
  const double x0 = rowDistance;
  const double wireX = x0 + 0.06;  // the wires run behind the trunk, which is tied to them

  mesh.append(makeBox({x0 - 0.9, -kRowHalfLength - 0.2, kGround - 0.05}, {x0 + 0.7, kRowHalfLength + 0.2, kGround}));
  for (double y : {-kRowHalfLength, kRowHalfLength})
    mesh.append(makeBox({wireX - 0.04, y - 0.04, kGround}, {wireX + 0.04, y + 0.04, kTrunkTop}));
  for (double z : kWireHeights)
    mesh.append(makeCylinder({wireX, -kRowHalfLength, z}, {wireX, kRowHalfLength, z}, kWireRadius));
  // The trunk, thinning upwards; a little off the vertical.
  const Eigen::Vector3d trunkTop(x0 + random.uniform(-0.03, 0.03), random.uniform(-0.03, 0.03), kTrunkTop);
  const Eigen::Vector3d trunkBase(x0, 0.0, kGround);
  const Eigen::Vector3d trunkMiddle = trunkBase + 0.6 * (trunkTop - trunkBase);
  mesh.append(makeCylinder(trunkBase, trunkMiddle, 0.045));
  mesh.append(makeCylinder(trunkMiddle - 0.01 * (trunkTop - trunkBase), trunkTop, 0.032));

  int scaffold = 0;
  for (double wire : kWireHeights) {
    for (double side : {-1.0, 1.0}) {
      // A scaffold branch from the trunk along the wire, resting on it, drooping or rising a little.
      const double z = wire + kWireRadius + 0.02;
      const Eigen::Vector3d root(x0, 0.0, z);
      const double reach = random.uniform(0.5, 0.75);
      const Eigen::Vector3d tip(x0 + random.uniform(-0.04, 0.02), side * reach, z + random.uniform(-0.06, 0.05));
      const Eigen::Vector3d bend = root + 0.55 * (tip - root);
      mesh.append(makeCylinder(root, bend, 0.02));
      mesh.append(makeCylinder(bend - 0.01 * (tip - root), tip, 0.012));
      // Upright shoots along it, leaning every way, some towards the arm (-x).
      const int shoots = random.integer(3, 5);
      for (int s = 0; s < shoots; ++s) {
        const double along = (s + random.uniform(0.3, 0.8)) / shoots;
        const Eigen::Vector3d axisPoint = root + along * (tip - root);
        const double branchRadius = along < 0.55 ? 0.02 : 0.012;
        Shoot shoot;
        shoot.direction = Eigen::Vector3d(random.uniform(-0.45, 0.25), random.uniform(-0.3, 0.3), 1.0).normalized();
        shoot.base = axisPoint + (branchRadius - kShootOverlap) * Eigen::Vector3d::UnitZ();
        shoot.length = random.uniform(0.16, 0.32);
        shoot.radius = random.uniform(0.004, 0.006);
        shoot.scaffold = scaffold;
        mesh.append(makeCylinder(shoot.base, shoot.base + shoot.length * shoot.direction, shoot.radius));
        tree.shoots.push_back(shoot);
      }
      ++scaffold;
    }
  }
  return tree;
}

}  // namespace rmpd
