#pragma once

#include <Eigen/Geometry>
#include <fcl/geometry/collision_geometry.h>
#include <memory>
#include <string>
#include <vector>

namespace rmpd {

enum class ArmJointType { REVOLUTE, CONTINUOUS, PRISMATIC };

/** One collision shape of a link: FCL's exact primitive (box, cylinder, sphere) or a mesh's BVH, at
 * its pose in the link's frame. */
struct ArmShape {
  std::shared_ptr<const fcl::CollisionGeometryd> geometry;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
};

/** A link: where its frame is relative to its parent link's, through its joint. */
struct ArmLink {
  std::string name;
  int parent = -1;  ///< index of the parent link; -1 for the root
  /// The joint's frame in the parent link's frame (URDF's joint origin); identity for the root.
  Eigen::Isometry3d parentToJoint = Eigen::Isometry3d::Identity();
  int joint = -1;  ///< index of the variable joint that moves it; -1 when fixed to its parent
  std::vector<ArmShape> shapes;
};

/** A variable joint, one value of the arm's configuration: radians, or metres for PRISMATIC. */
struct ArmJoint {
  std::string name;
  ArmJointType type = ArmJointType::REVOLUTE;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit, in the joint's frame
  double lower = 0.0;  ///< limits; CONTINUOUS joints wrap and have none (-pi, pi here)
  double upper = 0.0;
  int link = -1;  ///< the link it moves
};

/** A serial or tree-shaped arm: its links in topological order (every parent before its children)
 * and its variable joints in the order of the configuration's values. Read-only once built, so one
 * model serves every planner thread. */
class ArmModel {
 public:
  /** Throws std::invalid_argument naming the problem when the links are not in topological order or
   * a joint and its link do not refer to each other. */
  ArmModel(std::string name, std::vector<ArmLink> links, std::vector<ArmJoint> joints);

  const std::string& name() const { return name_; }
  const std::vector<ArmLink>& links() const { return links_; }
  const std::vector<ArmJoint>& joints() const { return joints_; }
  std::size_t dimension() const { return joints_.size(); }

  /** The pose of every link in the root link's frame for joint values `q` (dimension() of them, not
   * checked against the limits). Throws std::invalid_argument on a wrong count. */
  std::vector<Eigen::Isometry3d> linkPoses(const std::vector<double>& q) const;

  /** Index of the link named `name`, or -1. */
  int linkIndex(const std::string& name) const;

 private:
  std::string name_;
  std::vector<ArmLink> links_;
  std::vector<ArmJoint> joints_;
};

}  // namespace rmpd
