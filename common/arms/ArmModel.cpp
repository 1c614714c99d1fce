#include "common/arms/ArmModel.h"

#include <cmath>
#include <stdexcept>

namespace rmpd {

ArmModel::ArmModel(std::string name, std::vector<ArmLink> links, std::vector<ArmJoint> joints)
    : name_(std::move(name)), links_(std::move(links)), joints_(std::move(joints)) {
  if (links_.empty()) throw std::invalid_argument("arm '" + name_ + "' has no links");
  for (std::size_t i = 0; i < links_.size(); ++i) {
    const ArmLink& link = links_[i];
    if ((i == 0) != (link.parent < 0) || link.parent >= static_cast<int>(i))
      throw std::invalid_argument("arm '" + name_ + "': link '" + link.name +
                                  "' is not in topological order (one root first, every parent before its children)");
    if (link.joint >= static_cast<int>(joints_.size()) ||
        (link.joint >= 0 && joints_[static_cast<std::size_t>(link.joint)].link != static_cast<int>(i)))
      throw std::invalid_argument("arm '" + name_ + "': link '" + link.name + "' and its joint disagree");
  }
  for (const ArmJoint& joint : joints_)
    if (joint.link < 0 || joint.link >= static_cast<int>(links_.size()) ||
        std::abs(joint.axis.norm() - 1.0) > 1e-9 || !(joint.lower <= joint.upper))
      throw std::invalid_argument("arm '" + name_ + "': joint '" + joint.name +
                                  "' has no link, no unit axis or limits lower > upper");
}

std::vector<Eigen::Isometry3d> ArmModel::linkPoses(const std::vector<double>& q) const {
  if (q.size() != joints_.size())
    throw std::invalid_argument("arm '" + name_ + "' has " + std::to_string(joints_.size()) + " joints, got " +
                                std::to_string(q.size()) + " values");
  std::vector<Eigen::Isometry3d> poses(links_.size(), Eigen::Isometry3d::Identity());
  for (std::size_t i = 1; i < links_.size(); ++i) {
    const ArmLink& link = links_[i];
    Eigen::Isometry3d pose = poses[static_cast<std::size_t>(link.parent)] * link.parentToJoint;
    if (link.joint >= 0) {
      const ArmJoint& joint = joints_[static_cast<std::size_t>(link.joint)];
      const double value = q[static_cast<std::size_t>(link.joint)];
      if (joint.type == ArmJointType::PRISMATIC)
        pose.translate(value * joint.axis);
      else
        pose.rotate(Eigen::AngleAxisd(value, joint.axis));
    }
    poses[i] = pose;
  }
  return poses;
}

int ArmModel::linkIndex(const std::string& linkName) const {
  for (std::size_t i = 0; i < links_.size(); ++i)
    if (links_[i].name == linkName) return static_cast<int>(i);
  return -1;
}

}  // namespace rmpd
