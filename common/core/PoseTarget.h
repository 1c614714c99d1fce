#pragma once

#include <Eigen/Geometry>

namespace rmpd {

/** Where an arm's tool is to be: a pose of one of its links in the arm's root frame, with
 * tolerances, and optionally free to turn about its approach axis (a gripper or a pruning cutter
 * that may meet a shoot at any roll about the direction it approaches it from). */
struct PoseTarget {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  double positionTolerance = 1e-3;  ///< metres
  double angleTolerance = 1e-3;     ///< radians
  /// When true only the approach axis is held: any rotation of the tool about it meets the target.
  bool approachRollFree = false;
  Eigen::Vector3d approachAxis = Eigen::Vector3d::UnitZ();  ///< unit, in the tool link's frame
};

}  // namespace rmpd
