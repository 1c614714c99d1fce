#pragma once

#include <vector>

#include "common/arms/ArmModel.h"
#include "common/core/TriangleMesh.h"

namespace rmpd {

/** Each link's shapes as one mesh in the link's frame that encloses them: a box as itself, a
 * cylinder as the prism whose faces touch it, a sphere as its cube, a mesh as its own triangles.
 * Distances to it are never more than to the shapes (ArmScene's distance queries measure these),
 * and they draw the arm (rmpd-render, the viewer). Empty for a link without shapes. */
std::vector<TriangleMesh> linkMeshes(const ArmModel& arm);

/** The arm at joint values `q` as one mesh in its root frame, from its linkMeshes(). */
TriangleMesh posedArmMesh(const ArmModel& arm, const std::vector<TriangleMesh>& meshes, const std::vector<double>& q);

}  // namespace rmpd
