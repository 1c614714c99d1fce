#include "common/arms/SceneArm.h"

#include <stdexcept>

#include "common/arms/UrdfLoader.h"

namespace rmpd {

ArmModel sceneArm(const SceneDescription& scene, const std::string& what) {
  const std::vector<std::string> files = urdfMeshFiles(scene.armUrdf, what);
  if (files.size() != scene.robot.size())
    throw std::invalid_argument("URDF " + what + " names " + std::to_string(files.size()) + " mesh file(s), and the scene carries " +
                                std::to_string(scene.robot.size()) + " mesh(es): they must be the same, in urdfMeshFiles() order");
  UrdfMeshes carried;
  for (std::size_t i = 0; i < files.size(); ++i) carried.emplace(files[i], scene.robot[i]);
  return armFromUrdf(scene.armUrdf, "", what, carried);
}

}  // namespace rmpd
