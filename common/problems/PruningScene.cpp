#include "common/problems/PruningScene.h"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

#include "common/arms/Ur5Arm.h"
#include "common/problems/AppleTree.h"

namespace rmpd {

namespace {

// The tool of ur5Urdf(): ee_link's box along its x axis, 0.12 m long.
constexpr const char* kToolLink = "ee_link";
constexpr double kToolLength = 0.12;
constexpr double kStandOff = 0.01;  // from the tool's tip to the shoot's surface
constexpr double kCutAbove = 0.04;  // the cut, this far up the shoot from its base
// Where the shoulder is (the first two joints' axes meet near it) and the reach from it within which
// a cut point can be met from the arm's side without stretching out: UR5 reaches 0.85 m.
const Eigen::Vector3d kShoulder(0.0, 0.0, 0.089159);
constexpr double kComfortableReach = 0.8;
constexpr double kShortestReach = 0.3;
// The home configuration: the arm folded up and back from the tree, the tool pointing up.
const std::vector<double> kHome = {0.0, -2.0, 2.2, -1.77, -1.5708, 0.0};

PoseTarget cutPose(const Shoot& shoot) {
  const Eigen::Vector3d cut = shoot.base + kCutAbove * shoot.direction;
  // From the arm's side: the direction from the arm towards the row (+x), less its part along the
  // shoot, so that the tool meets the shoot square on.
  Eigen::Vector3d approach = Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitX().dot(shoot.direction) * shoot.direction;
  approach.normalize();
  PoseTarget target;
  target.pose.translation() = cut - approach * (kToolLength + kStandOff + shoot.radius);
  // The tool's x axis along the approach; the other two any way round it (the roll is free).
  const Eigen::Vector3d side = approach.unitOrthogonal();
  target.pose.linear().col(0) = approach;
  target.pose.linear().col(1) = side;
  target.pose.linear().col(2) = approach.cross(side);
  target.approachRollFree = true;
  target.approachAxis = Eigen::Vector3d::UnitX();
  return target;
}

}  // namespace

SceneDescription makePruningScene(std::uint64_t seed) {
  const AppleTree tree = makeAppleTree(seed);
  SceneDescription scene;
  scene.name = "pruning";
  scene.space = SpaceKind::JOINTS;
  scene.environment = tree.mesh;
  scene.armUrdf = ur5Urdf();
  scene.toolLink = kToolLink;

  // Taking the scaffolds in turn, so that the queries spread over the whole tree.
  int scaffolds = 0;
  for (const Shoot& shoot : tree.shoots) scaffolds = std::max(scaffolds, shoot.scaffold + 1);
  std::vector<std::vector<const Shoot*>> byScaffold(static_cast<std::size_t>(scaffolds));
  for (const Shoot& shoot : tree.shoots) {
    const PoseTarget target = cutPose(shoot);
    const double reach = (target.pose.translation() - kShoulder).norm();
    if (reach >= kShortestReach && reach <= kComfortableReach)
      byScaffold[static_cast<std::size_t>(shoot.scaffold)].push_back(&shoot);
  }
  for (std::size_t round = 0; scene.benchmarkQueries.size() < kPruningQueries; ++round) {
    bool any = false;
    for (const auto& shoots : byScaffold) {
      if (round >= shoots.size() || scene.benchmarkQueries.size() == kPruningQueries) continue;
      any = true;
      Query query;
      query.start = kHome;
      query.goalPose = cutPose(*shoots[round]);
      scene.benchmarkQueries.push_back(query);
    }
    if (!any) throw std::logic_error("pruning: the tree of seed " + std::to_string(seed) + " has too few shoots in reach");
  }
  scene.defaultQuery = scene.benchmarkQueries.front();
  scene.validate();
  return scene;
}

}  // namespace rmpd
