#include "common/problems/ProblemBuilder.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/arms/ArmScene.h"
#include "common/arms/SceneArm.h"
#include "common/bitmap/BitmapScene.h"
#include "common/geometry/MeshScene.h"

namespace rmpd {

namespace {

/// OMPL.app's inference (RigidBodyGeometry::inferEnvironmentBounds, then
/// InferProblemDefinitionBounds): the environment's bounding box, widened to hold the start and goal
/// positions. For a bitmap: its extent.
void inferBounds(const SceneDescription& scene, std::vector<double>& lower, std::vector<double>& upper) {
  const std::size_t dim = translationDimension(scene.space);
  if (scene.space == SpaceKind::R2) {
    const OccupancyGrid& g = scene.bitmap;
    lower = {g.originX, g.originY};
    upper = {g.originX + g.width * g.cellSize, g.originY + g.height * g.cellSize};
    return;
  }
  const Eigen::Vector3d lo = scene.environment.boundsMin();
  const Eigen::Vector3d hi = scene.environment.boundsMax();
  lower.assign(lo.data(), lo.data() + dim);
  upper.assign(hi.data(), hi.data() + dim);
  if (scene.defaultQuery) {
    for (const auto* state : {&scene.defaultQuery->start, &scene.defaultQuery->goal}) {
      for (std::size_t a = 0; a < dim; ++a) {
        lower[a] = std::min(lower[a], (*state)[a]);
        upper[a] = std::max(upper[a], (*state)[a]);
      }
    }
  }
  // A flat environment (all in one plane) would give an empty box: give it some depth.
  const double size = std::max(1.0, (hi - lo).maxCoeff());
  for (std::size_t a = 0; a < dim; ++a) {
    if (upper[a] - lower[a] < 1e-9 * size) {
      lower[a] -= 0.5e-3 * size;
      upper[a] += 0.5e-3 * size;
    }
  }
}

/// How far a step of the discrete motion check may move a point of an arm, metres: less than the
/// thinnest obstacle of the arm problems (the pruning tree's shoots, 8 mm and more) and the thinnest
/// link (the tool, 20 mm) are thick together, so that a link cannot pass through a shoot between two
/// samples; what grazes one between them, the proof finds (ContinuousMotionValidator).
constexpr double kArmCheckStep = 0.01;

void checkArmQuery(const Query& query, std::size_t joints, const std::string& what) {
  if (query.start.size() != joints)
    throw std::invalid_argument(what + " start has " + std::to_string(query.start.size()) + " values, the arm has " +
                                std::to_string(joints) + " joints");
  if (!query.goalPose && query.goal.size() != joints)
    throw std::invalid_argument(what + " goal has " + std::to_string(query.goal.size()) + " values, the arm has " +
                                std::to_string(joints) + " joints");
}

ProblemPtr buildArmProblem(const SceneDescription& scene) {
  const std::string what = "scene '" + scene.name + "'";
  auto arm = std::make_shared<const ArmModel>(sceneArm(scene, what + " arm"));
  auto built = std::make_shared<const ArmScene>(arm, scene.environment, scene.toolLink);
  std::vector<double> lower, upper;
  for (const ArmJoint& joint : arm->joints()) {
    lower.push_back(joint.lower);
    upper.push_back(joint.upper);
  }
  if (scene.defaultQuery) checkArmQuery(*scene.defaultQuery, lower.size(), what + " default");
  for (std::size_t i = 0; i < scene.benchmarkQueries.size(); ++i)
    checkArmQuery(scene.benchmarkQueries[i], lower.size(), what + " query " + std::to_string(i + 1));
  // OMPL's distance in a compound space adds the joints' moves, and a move of d (radians summed)
  // moves no point of the arm farther than d times its reach (ArmScene::sweepBound()): steps of
  // kArmCheckStep / reach, as a fraction of the space's extent.
  const double extent = built->makeStateSpace()->getMaximumExtent();
  const double resolution = std::min(1.0, kArmCheckStep / built->lengthScale() / extent);
  return std::make_shared<Problem>(scene.name, SpaceKind::JOINTS, std::move(lower), std::move(upper), std::move(built),
                                   scene.defaultQuery, resolution, scene.benchmarkQueries);
}

}  // namespace

ProblemPtr buildProblem(const SceneDescription& scene) {
  scene.validate();
  if (scene.space == SpaceKind::JOINTS) return buildArmProblem(scene);
  std::vector<double> lower = scene.lowerBounds;
  std::vector<double> upper = scene.upperBounds;
  if (lower.empty()) inferBounds(scene, lower, upper);

  std::shared_ptr<const Scene> built;
  double resolution = 0.01;
  if (scene.space == SpaceKind::R2) {
    built = std::make_shared<BitmapScene>(scene.bitmap);
    // Motion checks on a bitmap step by half a cell, so that no pixel a segment crosses is skipped
    // (OMPL's resolution is a fraction of the space's maximum extent, here the bounds' diagonal).
    const double diagonal = std::hypot(upper[0] - lower[0], upper[1] - lower[1]);
    resolution = std::min(1.0, 0.5 * scene.bitmap.cellSize / diagonal);
  } else {
    built = std::make_shared<MeshScene>(scene.space, scene.environment, scene.robot, lower, upper);
    // Rigid bodies: 1% of the space's maximum extent, OMPL's default longest valid segment fraction,
    // which OMPL.app's rigid-body apps keep; the shared problems' reference results were obtained
    // with it. For SE(3) the extent is the bounds' diagonal plus pi/2 for SO(3), and OMPL's distance
    // adds translation and quaternion angle unweighted, so a step is ~1% of the diagonal in
    // translation but up to twice that in radians of rotation: on OMPL.app's large scenes a turning
    // robot's far end can move a long way between checks (a known weakness of this convention,
    // kept for comparability). The built-in scenes are in metres with robots ~1.5 m in radius, where
    // a step (~0.15) moves no robot point further than a wall and a link are thick together.
    resolution = 0.01;
  }
  return std::make_shared<Problem>(scene.name, scene.space, std::move(lower), std::move(upper),
                                   std::move(built), scene.defaultQuery, resolution, scene.benchmarkQueries);
}

}  // namespace rmpd
