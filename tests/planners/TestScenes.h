#pragma once

#include <ompl/geometric/PathGeometric.h>

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "common/core/Problem.h"
#include "common/core/Scene.h"

namespace rmpd::test {

/** Test scenes keep a small safety margin: planners see every obstacle grown by `margin`, the
 * independent path check uses the true obstacles (exact()). Why: a planner validates motions at a
 * finite resolution, so a segment may graze an obstacle between two checked states by up to the
 * sagitta step^2 / (8 r); the margin is far larger than that, so a path valid at the planning
 * resolution is provably valid at any resolution, and the fine check can demand zero collisions. */
class MarginScene : public Scene {
 public:
  /** The same obstacles without the margin: what the independent check asks. */
  virtual std::shared_ptr<const Scene> exact() const = 0;
};

/** A point robot in the plane among discs: exact collision and exact signed clearance. */
class DiscScene : public MarginScene {
 public:
  struct Disc {
    double x, y, r;
  };
  explicit DiscScene(std::vector<Disc> discs, double margin = 0.0) : discs_(std::move(discs)), margin_(margin) {}
  bool isCollisionFree(const ompl::base::State* state) const override;
  double signedClearance(const ompl::base::State* state) const override;
  std::shared_ptr<const Scene> exact() const override { return std::make_shared<DiscScene>(discs_, 0.0); }

 private:
  std::vector<Disc> discs_;
  double margin_;
};

/** A rod of spheres in SE(3) and an infinite wall |z| <= halfThickness with a round hole of radius
 * holeRadius around the z axis: the rod must turn to point along z to pass. The wall's distance is
 * max(|z| - t, R - rho) (exact away from the hole's rim, an underestimate near it); a sphere collides
 * when that is below its radius, so collision and clearance agree by construction. */
class RodWallScene : public MarginScene {
 public:
  RodWallScene(double halfThickness, double holeRadius, double rodLength, double sphereRadius, int spheres,
               double margin = 0.0);
  bool isCollisionFree(const ompl::base::State* state) const override;
  double signedClearance(const ompl::base::State* state) const override;
  std::shared_ptr<const Scene> exact() const override;

 private:
  double wallDistance(const Eigen::Vector3d& p) const;
  double halfThickness_, holeRadius_, rodLength_, sphereRadius_;
  int spheres_;
  double margin_;
  std::vector<Eigen::Vector3d> centres_;  ///< sphere centres in the robot frame
};

/** [0,10]^2 with one disc of radius 2 at the centre; query (1,5) -> (9,5). */
ProblemPtr oneDiscProblem();
/** [0,10]^2 with no obstacle; query (1,1) -> (9,8). */
ProblemPtr emptyPlaneProblem();
/** [-10,10]^3 with a rod wall; query from z = -5 to z = +5, the rod lying along x at both ends.
 * Hard: rod length 6, hole radius 1.2 — a real narrow passage (the rod must point along z within
 * about 15 degrees while it passes). Easy: rod length 3, hole radius 2.5. */
ProblemPtr rodWallProblem(bool hard = true);

/** Checks `path` independently of the planners' motion validator: every state in bounds and
 * collision free by the Scene itself (its exact() obstacles for a MarginScene), and each segment
 * sampled at `step` (a state-space distance), much finer than the planning resolution. Returns an
 * empty string when valid, else what failed. */
std::string checkPathFinely(const Problem& problem, const ompl::base::SpaceInformationPtr& si,
                            const ompl::geometric::PathGeometric& path, double step);

/** A fine step for checkPathFinely: a tenth of the problem's planning resolution. */
double fineStep(const Problem& problem, const ompl::base::SpaceInformationPtr& si);

}  // namespace rmpd::test
