#pragma once

#include <string>

#include "common/core/TriangleMesh.h"

namespace rmpd {

/** Loads every mesh of a Collada (.dae), STL, OBJ (or any other assimp-readable) file into one
 * triangle mesh, in the file's world frame: each node's transform is applied to the meshes it
 * instances, polygons are triangulated, points and lines are dropped.
 *
 * The vertices are kept as assimp delivers them (no further welding), so that their mean is the
 * robot centre OMPL.app computes (see vertexCentroid()).
 *
 * Throws std::runtime_error naming the file when it is missing, unreadable, corrupt or holds no
 * triangles. */
TriangleMesh loadMesh(const std::string& path);

/** The mean of the mesh's vertices: OMPL.app's "robot centre" (RigidBodyGeometry::getRobotCenter),
 * which OMPL.app uses as the origin of the robot frame. */
Eigen::Vector3d vertexCentroid(const TriangleMesh& mesh);

}  // namespace rmpd
