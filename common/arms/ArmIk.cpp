#include "common/arms/ArmIk.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rmpd {

ArmIk::ArmIk(const ArmModel& arm, int toolLink, Settings settings)
    : arm_(arm), tool_(toolLink), settings_(settings), movesTool_(arm.dimension(), false) {
  if (toolLink < 0 || static_cast<std::size_t>(toolLink) >= arm.links().size())
    throw std::invalid_argument("inverse kinematics: arm '" + arm.name() + "' has no link " +
                                std::to_string(toolLink));
  if (!(settings.damping > 0.0) || !(settings.maxStep > 0.0) || settings.maxIterations == 0 ||
      settings.restarts == 0)
    throw std::invalid_argument(
        "inverse kinematics: damping and max step must be positive, iterations and restarts at least 1");
  for (int link = toolLink; link >= 0; link = arm.links()[static_cast<std::size_t>(link)].parent)
    if (const int joint = arm.links()[static_cast<std::size_t>(link)].joint; joint >= 0)
      movesTool_[static_cast<std::size_t>(joint)] = true;
}

Eigen::Matrix<double, 6, 1> ArmIk::errorTwist(const PoseTarget& target, const Eigen::Isometry3d& tool) const {
  Eigen::Matrix<double, 6, 1> e;
  e.head<3>() = target.pose.translation() - tool.translation();
  if (target.approachRollFree) {
    // Only the approach axis is held: the rotation that turns the tool's axis onto the target's.
    const Eigen::Vector3d from = tool.linear() * target.approachAxis;
    const Eigen::Vector3d to = target.pose.linear() * target.approachAxis;
    const Eigen::Vector3d axis = from.cross(to);
    const double sine = axis.norm();
    const double angle = std::atan2(sine, from.dot(to));
    if (sine > 1e-12)
      e.tail<3>() = axis / sine * angle;
    else if (angle > 1.0)  // opposite: any axis perpendicular to `from`
      e.tail<3>() = from.unitOrthogonal() * angle;
    else
      e.tail<3>().setZero();
  } else {
    const Eigen::AngleAxisd rotation(target.pose.linear() * tool.linear().transpose());
    e.tail<3>() = rotation.axis() * rotation.angle();
  }
  return e;
}

ArmIk::PoseError ArmIk::error(const PoseTarget& target, const std::vector<double>& q) const {
  const Eigen::Matrix<double, 6, 1> e =
      errorTwist(target, arm_.linkPoses(q)[static_cast<std::size_t>(tool_)]);
  return {e.head<3>().norm(), e.tail<3>().norm()};
}

Eigen::MatrixXd ArmIk::jacobian(const std::vector<Eigen::Isometry3d>& poses) const {
  const Eigen::Vector3d tip = poses[static_cast<std::size_t>(tool_)].translation();
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(6, static_cast<Eigen::Index>(arm_.dimension()));
  for (std::size_t i = 0; i < arm_.dimension(); ++i) {
    if (!movesTool_[i]) continue;
    const ArmJoint& joint = arm_.joints()[i];
    // The moved link's frame is the joint's frame after the motion, which leaves the axis (and, for a
    // rotation, the origin) where it was.
    const Eigen::Isometry3d& frame = poses[static_cast<std::size_t>(joint.link)];
    const Eigen::Vector3d axis = frame.linear() * joint.axis;
    const auto column = static_cast<Eigen::Index>(i);
    if (joint.type == ArmJointType::PRISMATIC) {
      j.block<3, 1>(0, column) = axis;
    } else {
      j.block<3, 1>(0, column) = axis.cross(tip - frame.translation());
      j.block<3, 1>(3, column) = axis;
    }
  }
  return j;
}

void ArmIk::clampToLimits(std::vector<double>& q) const {
  for (std::size_t i = 0; i < q.size(); ++i) {
    const ArmJoint& joint = arm_.joints()[i];
    if (joint.type == ArmJointType::CONTINUOUS)
      q[i] = std::remainder(q[i], 2.0 * M_PI);
    else
      q[i] = std::clamp(q[i], joint.lower, joint.upper);
  }
}

std::optional<std::vector<double>> ArmIk::solveFrom(const PoseTarget& target, std::vector<double> q) const {
  if (q.size() != arm_.dimension())
    throw std::invalid_argument("inverse kinematics: arm '" + arm_.name() + "' has " +
                                std::to_string(arm_.dimension()) + " joints, the start has " +
                                std::to_string(q.size()) + " values");
  clampToLimits(q);
  const double lambda2 = settings_.damping * settings_.damping;
  for (unsigned iteration = 0; iteration <= settings_.maxIterations; ++iteration) {
    const std::vector<Eigen::Isometry3d> poses = arm_.linkPoses(q);
    const Eigen::Matrix<double, 6, 1> e = errorTwist(target, poses[static_cast<std::size_t>(tool_)]);
    if (e.head<3>().norm() <= target.positionTolerance && e.tail<3>().norm() <= target.angleTolerance)
      return q;
    if (iteration == settings_.maxIterations) break;
    const Eigen::MatrixXd j = jacobian(poses);
    const Eigen::Matrix<double, 6, 6> jjt =
        j * j.transpose() + lambda2 * Eigen::Matrix<double, 6, 6>::Identity();
    Eigen::VectorXd step = j.transpose() * jjt.ldlt().solve(e);
    const double largest = step.cwiseAbs().maxCoeff();
    if (largest > settings_.maxStep) step *= settings_.maxStep / largest;
    for (std::size_t i = 0; i < q.size(); ++i) q[i] += step[static_cast<Eigen::Index>(i)];
    clampToLimits(q);
  }
  return std::nullopt;
}

std::vector<double> ArmIk::randomConfiguration(ompl::RNG& rng) const {
  std::vector<double> q(arm_.dimension());
  for (std::size_t i = 0; i < q.size(); ++i) {
    const ArmJoint& joint = arm_.joints()[i];
    q[i] = joint.type == ArmJointType::CONTINUOUS ? rng.uniformReal(-M_PI, M_PI)
                                                  : rng.uniformReal(joint.lower, joint.upper);
  }
  return q;
}

std::optional<std::vector<double>> ArmIk::solve(const PoseTarget& target, ompl::RNG& rng) const {
  for (unsigned attempt = 0; attempt < settings_.restarts; ++attempt)
    if (auto q = solveFrom(target, randomConfiguration(rng))) return q;
  return std::nullopt;
}

}  // namespace rmpd
