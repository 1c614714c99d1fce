#pragma once

#include <ompl/base/State.h>

#include <Eigen/Geometry>

#include "common/core/SpaceKind.h"

namespace rmpd {

/** The robot frame's pose in the world for a state of an SE2StateSpace or SE3StateSpace.
 * SE2 is OMPL.app's planar rigid body: the robot moves in the plane z = 0 and turns by the yaw
 * about z. Throws std::invalid_argument for R2. */
Eigen::Isometry3d poseFromState(SpaceKind space, const ompl::base::State* state);

/** An upper bound on the distance any robot point within `radius` of the robot frame's origin (SE3)
 * or of its z axis (SE2) travels along the motion from `from` to `to` as OMPL interpolates it: the
 * translation's length plus the radius times the rotation angle (an arc is longer than its chord).
 * OMPL moves the translation linearly and the rotation along the shortest arc at a constant rate
 * (SO3: slerp, whose rotation angle is twice the quaternions' arc; SO2: the shorter way round), so
 * the part of the motion between fractions u and v travels at most (v - u) times the bound.
 * Rounded up a little against floating-point error. Throws std::invalid_argument for R2. */
double rigidSweepBound(SpaceKind space, const ompl::base::State* from, const ompl::base::State* to, double radius);

}  // namespace rmpd
