#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "common/arms/ArmModel.h"
#include "common/core/TriangleMesh.h"

namespace rmpd {

/** Mesh triangles by the file name a URDF gives them (as written there), unscaled. */
using UrdfMeshes = std::map<std::string, TriangleMesh>;

/** Reads an arm from URDF text (urdfdom): revolute, continuous, prismatic and fixed joints with their
 * limits (continuous ones wrap, -pi..pi), and each link's collision geometry — boxes, cylinders and
 * spheres as FCL's exact primitives, meshes (with the URDF's scale) as BVHs. A mesh is taken from
 * `carried` when it holds its file name, else read (assimp) against `baseDir` (or absolute, or
 * file://); an empty `baseDir` reads no file at all (a URDF from the network must not make the
 * server read its files). Links fixed to their parent move with it.
 *
 * Throws std::invalid_argument naming `what` and the problem: text urdfdom cannot parse, a floating
 * or planar joint, a mimic joint, a package:// mesh (no ROS package path here), a mesh that cannot be
 * read or was not carried. */
ArmModel armFromUrdf(const std::string& xml, const std::filesystem::path& baseDir, const std::string& what,
                     const UrdfMeshes& carried = {});

/** The distinct mesh file names of the links' collision elements, as the URDF writes them: links in
 * the byte order of their names, each link's collision elements in document order. The order in which
 * an arm scene carries its meshes (SceneDescription::robot; rmpd.idl). Throws as armFromUrdf. */
std::vector<std::string> urdfMeshFiles(const std::string& xml, const std::string& what);

/** The triangles of urdfMeshFiles(xml), in that order, read against `baseDir` as armFromUrdf would. */
std::vector<TriangleMesh> readUrdfMeshes(const std::string& xml, const std::filesystem::path& baseDir,
                                         const std::string& what);

}  // namespace rmpd
