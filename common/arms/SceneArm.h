#pragma once

#include <string>

#include "common/arms/ArmModel.h"
#include "common/core/SceneDescription.h"

namespace rmpd {

/** The arm of a JOINTS scene, from its URDF and the meshes it carries (SceneDescription::robot, in
 * urdfMeshFiles() order): no file is read, so a server builds it from the scene alone. Throws
 * std::invalid_argument naming `what` when the URDF cannot be read or the meshes carried do not
 * match the ones it names. */
ArmModel sceneArm(const SceneDescription& scene, const std::string& what);

}  // namespace rmpd
