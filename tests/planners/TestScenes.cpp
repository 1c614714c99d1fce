#include "tests/planners/TestScenes.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace rmpd::test {

namespace ob = ompl::base;

bool DiscScene::isCollisionFree(const ob::State* state) const { return signedClearance(state) < 0.0; }

double DiscScene::signedClearance(const ob::State* state) const {
  const auto* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
  double worst = -std::numeric_limits<double>::infinity();
  for (const auto& d : discs_) worst = std::max(worst, d.r + margin_ - std::hypot(v[0] - d.x, v[1] - d.y));
  return discs_.empty() ? -1e9 : worst;
}

RodWallScene::RodWallScene(double halfThickness, double holeRadius, double rodLength, double sphereRadius,
                           int spheres, double margin)
    : halfThickness_(halfThickness),
      holeRadius_(holeRadius),
      rodLength_(rodLength),
      sphereRadius_(sphereRadius),
      spheres_(spheres),
      margin_(margin) {
  for (int i = 0; i < spheres; ++i)
    centres_.emplace_back(-rodLength / 2 + rodLength * i / std::max(1, spheres - 1), 0.0, 0.0);
}

double RodWallScene::wallDistance(const Eigen::Vector3d& p) const {
  return std::max(std::abs(p.z()) - halfThickness_, holeRadius_ - std::hypot(p.x(), p.y()));
}

double RodWallScene::signedClearance(const ob::State* state) const {
  const auto* s = state->as<ob::SE3StateSpace::StateType>();
  const auto& r = s->rotation();
  const Eigen::Quaterniond q(r.w, r.x, r.y, r.z);
  const Eigen::Vector3d t(s->getX(), s->getY(), s->getZ());
  double nearest = std::numeric_limits<double>::infinity();
  for (const auto& c : centres_) nearest = std::min(nearest, wallDistance(q * c + t));
  return sphereRadius_ + margin_ - nearest;
}

std::shared_ptr<const Scene> RodWallScene::exact() const {
  return std::make_shared<RodWallScene>(halfThickness_, holeRadius_, rodLength_, sphereRadius_, spheres_, 0.0);
}

bool RodWallScene::isCollisionFree(const ob::State* state) const { return signedClearance(state) < 0.0; }

ProblemPtr oneDiscProblem() {
  auto scene = std::make_shared<DiscScene>(std::vector<DiscScene::Disc>{{5.0, 5.0, 2.0}}, 0.01);
  return std::make_shared<Problem>("one-disc", SpaceKind::R2, std::vector<double>{0, 0}, std::vector<double>{10, 10},
                                   scene, Query{{1, 5}, {9, 5}}, 0.005);
}

ProblemPtr emptyPlaneProblem() {
  auto scene = std::make_shared<DiscScene>(std::vector<DiscScene::Disc>{});
  return std::make_shared<Problem>("empty-plane", SpaceKind::R2, std::vector<double>{0, 0},
                                   std::vector<double>{10, 10}, scene, Query{{1, 1}, {9, 8}}, 0.005);
}

ProblemPtr rodWallProblem(bool hard) {
  auto scene = hard ? std::make_shared<RodWallScene>(0.5, 1.2, 6.0, 0.3, 13, 0.02)
                    : std::make_shared<RodWallScene>(0.5, 2.5, 3.0, 0.3, 7, 0.02);
  return std::make_shared<Problem>(hard ? "rod-wall" : "rod-wall-easy", SpaceKind::SE3, std::vector<double>{-10, -10, -10},
                                   std::vector<double>{10, 10, 10}, scene,
                                   Query{{0.5, 0.3, -5, 0, 0, 0, 1}, {-0.4, 0.2, 5, 0, 0, 0, 1}}, 0.005);
}

std::string checkPathFinely(const Problem& problem, const ob::SpaceInformationPtr& si,
                            const ompl::geometric::PathGeometric& path, double step) {
  if (path.getStateCount() == 0) return "empty path";
  const auto* margin = dynamic_cast<const MarginScene*>(problem.scene().get());
  const std::shared_ptr<const Scene> truth = margin != nullptr ? margin->exact() : problem.scene();
  const auto& lower = problem.lowerBounds();
  const auto& upper = problem.upperBounds();
  ob::State* work = si->allocState();
  std::string failure;
  auto checkState = [&](const ob::State* s, std::size_t segment, double t) {
    const auto values = problem.toValues(si, s);
    for (std::size_t i = 0; i < lower.size(); ++i)
      if (values[i] < lower[i] - 1e-9 || values[i] > upper[i] + 1e-9) {
        failure = "out of bounds on segment " + std::to_string(segment) + " at t=" + std::to_string(t);
        return false;
      }
    if (!truth->isCollisionFree(s)) {
      failure = "collision on segment " + std::to_string(segment) + " at t=" + std::to_string(t);
      return false;
    }
    return true;
  };
  if (checkState(path.getState(0), 0, 0.0)) {
    for (std::size_t i = 1; i < path.getStateCount() && failure.empty(); ++i) {
      const ob::State* a = path.getState(i - 1);
      const ob::State* b = path.getState(i);
      const int n = std::max(1, static_cast<int>(std::ceil(si->distance(a, b) / step)));
      for (int j = 1; j <= n; ++j) {
        const double t = static_cast<double>(j) / n;
        si->getStateSpace()->interpolate(a, b, t, work);
        if (!checkState(work, i - 1, t)) break;
      }
    }
  }
  si->freeState(work);
  return failure;
}

double fineStep(const Problem& problem, const ob::SpaceInformationPtr& si) {
  return problem.resolution() * si->getMaximumExtent() / 10.0;
}

}  // namespace rmpd::test
