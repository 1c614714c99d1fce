#pragma once

#include <filesystem>
#include <string>

#include "common/arms/ArmModel.h"

namespace rmpd {

/** Reads an arm from URDF text (urdfdom): revolute, continuous, prismatic and fixed joints with their
 * limits (continuous ones wrap, -pi..pi), and each link's collision geometry — boxes, cylinders and
 * spheres as FCL's exact primitives, meshes (assimp, with their scale) as BVHs. Mesh file names are
 * resolved against `baseDir` (or absolute, or file://); an empty `baseDir` reads no file at all and
 * refuses meshes (a URDF from the network must not make the server read its files). Links fixed to
 * their parent move with it.
 *
 * Throws std::invalid_argument naming `what` and the problem: text urdfdom cannot parse, a floating
 * or planar joint, a mimic joint, a package:// mesh (no ROS package path here), a mesh that cannot be
 * read. */
ArmModel armFromUrdf(const std::string& xml, const std::filesystem::path& baseDir, const std::string& what);

}  // namespace rmpd
