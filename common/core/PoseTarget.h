#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace rmpd {

/** Where an arm's tool is to be: a pose of one of its links in the arm's root frame, with
 * tolerances, and optionally free to turn about its approach axis (a gripper or a pruning cutter
 * that may meet a shoot at any roll about the direction it approaches it from). */
struct PoseTarget {
  /// The tolerances a pose given without them gets: those of MoveIt's pose goals.
  static constexpr double kDefaultPositionTolerance = 1e-3;
  static constexpr double kDefaultAngleTolerance = 1e-2;

  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  double positionTolerance = kDefaultPositionTolerance;  ///< metres
  double angleTolerance = kDefaultAngleTolerance;        ///< radians
  /// When true only the approach axis is held: any rotation of the tool about it meets the target.
  bool approachRollFree = false;
  Eigen::Vector3d approachAxis = Eigen::Vector3d::UnitZ();  ///< unit, in the tool link's frame
};

/** The pose target of the values files and messages carry: `pose` as x y z qx qy qz qw, an
 * approach axis x y z whose roll is free (or none: the whole orientation held), and tolerances (0:
 * the defaults). The one reading of them: the wire, the files and the command line call it. Throws
 * std::invalid_argument naming `what` on a pose that is not 7 finite values, a zero quaternion, an
 * axis that is not 3 values or is zero, or a negative tolerance. */
PoseTarget poseTargetFromValues(const std::vector<double>& pose, const std::vector<double>& approachAxis,
                                double positionTolerance, double angleTolerance, const std::string& what);

/** `target`'s pose as x y z qx qy qz qw, and its approach axis when its roll is free (else empty). */
std::vector<double> poseValues(const PoseTarget& target);
std::vector<double> approachAxisValues(const PoseTarget& target);

}  // namespace rmpd
