#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace rmpd {

/** The configuration spaces the service plans in. R2 is a point robot on a bitmap; SE2 and SE3 are
 * rigid bodies (one or more rigid meshes moving together). */
enum class SpaceKind { R2, SE2, SE3 };

std::string toString(SpaceKind kind);
std::optional<SpaceKind> spaceKindFromString(std::string_view text);

/** Number of reals in one state, in OMPL's matrix format: R2 "x y", SE2 "x y yaw",
 * SE3 "x y z qx qy qz qw" (the format of OMPL.app's .path files). */
std::size_t stateDimension(SpaceKind kind);

/** Number of translational dimensions: the length of the bounds vectors. */
std::size_t translationDimension(SpaceKind kind);

}  // namespace rmpd
