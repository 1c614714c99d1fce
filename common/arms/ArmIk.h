#pragma once

#include <ompl/util/RandomNumbers.h>

#include <optional>
#include <vector>

#include "common/arms/ArmModel.h"
#include "common/core/PoseTarget.h"

namespace rmpd {

/** Inverse kinematics of one link of an arm (the tool): joint values within the limits that put the
 * tool at a PoseTarget. Damped least squares on the geometric Jacobian (Wampler, "Manipulator inverse
 * kinematic solutions based on vector formulations and damped least-squares methods", 1986; Buss,
 * "Introduction to inverse kinematics with Jacobian transpose, pseudoinverse and damped least
 * squares methods", 2004), from a given start or from random restarts: a numerical solver for any
 * URDF arm, like KDL's and TRAC-IK's, where no analytic one is at hand. Read-only: one solver serves
 * every thread (each with its own RNG). */
class ArmIk {
 public:
  struct Settings {
    double damping = 0.05;         ///< lambda of (J J^T + lambda^2 I): stability near singularities
    double maxStep = 0.3;          ///< radians (or metres) a joint moves at most per iteration
    unsigned maxIterations = 150;  ///< per start
    unsigned restarts = 40;        ///< random starts solve() tries
  };

  /** Throws std::invalid_argument when `toolLink` is not a link of `arm` or the settings are out of
   * range (damping and maxStep > 0, at least one iteration and one restart). */
  ArmIk(const ArmModel& arm, int toolLink, Settings settings);
  ArmIk(const ArmModel& arm, int toolLink) : ArmIk(arm, toolLink, Settings{}) {}

  /** Iterates from `start` (clamped to the limits); the joint values when they meet `target`. */
  std::optional<std::vector<double>> solveFrom(const PoseTarget& target, std::vector<double> start) const;
  /** solveFrom() uniformly random starts within the limits until one meets `target`. */
  std::optional<std::vector<double>> solve(const PoseTarget& target, ompl::RNG& rng) const;

  /** How far the tool at `q` is from `target`: position error (metres) and angle error (radians;
   * of the approach axis alone when its roll is free). */
  struct PoseError {
    double position = 0.0;
    double angle = 0.0;
    bool meets(const PoseTarget& target) const {
      return position <= target.positionTolerance && angle <= target.angleTolerance;
    }
  };
  PoseError error(const PoseTarget& target, const std::vector<double>& q) const;

  /** Uniformly random joint values within the limits. */
  std::vector<double> randomConfiguration(ompl::RNG& rng) const;
  const ArmModel& arm() const { return arm_; }
  int toolLink() const { return tool_; }

 private:
  /** The 6-vector (position, rotation) from the tool's pose `tool` towards `target`, in the root frame. */
  Eigen::Matrix<double, 6, 1> errorTwist(const PoseTarget& target, const Eigen::Isometry3d& tool) const;
  /** The tool's geometric Jacobian (6 x joints) at the link poses of a configuration. */
  Eigen::MatrixXd jacobian(const std::vector<Eigen::Isometry3d>& poses) const;
  void clampToLimits(std::vector<double>& q) const;

  const ArmModel& arm_;
  int tool_;
  Settings settings_;
  std::vector<bool> movesTool_;  ///< per joint: on the chain from the root to the tool
};

}  // namespace rmpd
