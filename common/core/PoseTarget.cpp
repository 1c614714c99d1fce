#include "common/core/PoseTarget.h"

#include <cmath>
#include <stdexcept>

namespace rmpd {

PoseTarget poseTargetFromValues(const std::vector<double>& pose, const std::vector<double>& approachAxis,
                                double positionTolerance, double angleTolerance, const std::string& what) {
  if (pose.size() != 7)
    throw std::invalid_argument(what + " has " + std::to_string(pose.size()) + " values, a pose needs 7 (x y z qx qy qz qw)");
  if (!approachAxis.empty() && approachAxis.size() != 3)
    throw std::invalid_argument(what + ": its approach axis has " + std::to_string(approachAxis.size()) +
                                " values, not 3 (x y z) or none");
  for (double v : pose)
    if (!std::isfinite(v)) throw std::invalid_argument(what + " holds a value that is not finite");
  if (!(positionTolerance >= 0.0) || !(angleTolerance >= 0.0) || !std::isfinite(positionTolerance) ||
      !std::isfinite(angleTolerance))
    throw std::invalid_argument(what + ": its tolerances must be finite and at least 0 (0: the defaults)");
  const Eigen::Quaterniond q(pose[6], pose[3], pose[4], pose[5]);
  if (!(q.norm() > 1e-9)) throw std::invalid_argument(what + " has a zero quaternion (qx qy qz qw all 0)");
  PoseTarget target;
  target.pose.translation() = Eigen::Vector3d(pose[0], pose[1], pose[2]);
  target.pose.linear() = q.normalized().toRotationMatrix();
  if (positionTolerance > 0.0) target.positionTolerance = positionTolerance;
  if (angleTolerance > 0.0) target.angleTolerance = angleTolerance;
  if (!approachAxis.empty()) {
    const Eigen::Vector3d axis(approachAxis[0], approachAxis[1], approachAxis[2]);
    if (!axis.allFinite() || !(axis.norm() > 1e-9))
      throw std::invalid_argument(what + ": its approach axis is zero or not finite");
    target.approachRollFree = true;
    target.approachAxis = axis.normalized();
  }
  return target;
}

std::vector<double> poseValues(const PoseTarget& target) {
  const Eigen::Vector3d t = target.pose.translation();
  const Eigen::Quaterniond q(target.pose.linear());
  return {t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w()};
}

std::vector<double> approachAxisValues(const PoseTarget& target) {
  if (!target.approachRollFree) return {};
  return {target.approachAxis.x(), target.approachAxis.y(), target.approachAxis.z()};
}

}  // namespace rmpd
