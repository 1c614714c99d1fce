#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace rmpd {

/** The configuration spaces the service plans in. R2 is a point robot on a bitmap; SE2 and SE3 are
 * rigid bodies (one or more rigid meshes moving together); JOINTS is an arm's joint space (one value
 * a variable joint of its URDF, so its dimension is the arm's). */
enum class SpaceKind { R2, SE2, SE3, JOINTS };

std::string toString(SpaceKind kind);
std::optional<SpaceKind> spaceKindFromString(std::string_view text);

/** Number of reals in one state, in OMPL's matrix format: R2 "x y", SE2 "x y yaw",
 * SE3 "x y z qx qy qz qw" (the format of OMPL.app's .path files); 0 for JOINTS, whose states have
 * as many values as the arm has variable joints (Problem::stateDimension()). */
std::size_t stateDimension(SpaceKind kind);

/** Number of translational dimensions: the length of the bounds vectors of a rigid body or point
 * robot; 0 for JOINTS, whose bounds are its joints' limits, one pair a joint. */
std::size_t translationDimension(SpaceKind kind);

}  // namespace rmpd
