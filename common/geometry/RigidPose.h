#pragma once

#include <ompl/base/State.h>

#include <Eigen/Geometry>

#include "common/core/SpaceKind.h"

namespace rmpd {

/** The robot frame's pose in the world for a state of an SE2StateSpace or SE3StateSpace.
 * SE2 is OMPL.app's planar rigid body: the robot moves in the plane z = 0 and turns by the yaw
 * about z. Throws std::invalid_argument for R2. */
Eigen::Isometry3d poseFromState(SpaceKind space, const ompl::base::State* state);

}  // namespace rmpd
