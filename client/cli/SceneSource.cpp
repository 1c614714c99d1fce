#include "client/cli/SceneSource.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/arms/SceneArm.h"
#include "common/arms/UrdfLoader.h"
#include "common/files/SceneManifest.h"
#include "common/geometry/MeshLoader.h"
#include "common/problems/SceneLoader.h"

namespace rmpd {

namespace {

constexpr const char* kBuiltinPrefix = "builtin:";

bool isManifest(const std::string& spec) {
  return std::filesystem::path(spec).extension() == ".pbtxt";
}

bool isUrdf(const std::string& spec) { return std::filesystem::path(spec).extension() == ".urdf"; }

SceneDescription loadArmScene(const std::string& urdfFile, const ArmSceneFiles& files) {
  std::ifstream in(urdfFile);
  if (!in) throw std::runtime_error("cannot read the URDF '" + urdfFile + "'");
  std::ostringstream text;
  text << in.rdbuf();
  SceneDescription scene;
  scene.space = SpaceKind::JOINTS;
  scene.armUrdf = text.str();
  scene.toolLink = files.toolLink;
  for (const auto& file : files.environment) scene.environment.append(loadMesh(file));
  scene.robot = readUrdfMeshes(scene.armUrdf, std::filesystem::path(urdfFile).parent_path(), "'" + urdfFile + "'");
  // As a server will build it: from the text and the meshes it carries, reading no file.
  const ArmModel arm = sceneArm(scene, "'" + urdfFile + "'");
  if (arm.linkIndex(files.toolLink) < 0)
    throw std::invalid_argument("the URDF '" + urdfFile + "' has no link '" + files.toolLink + "' for --tool");
  return scene;
}

}  // namespace

std::string defaultSceneName(const std::string& spec) {
  if (spec.rfind(kBuiltinPrefix, 0) == 0) return spec.substr(std::string(kBuiltinPrefix).size());
  return std::filesystem::path(spec).stem().string();
}

SceneDescription loadSceneSource(const std::string& spec, const std::string& name, const ArmSceneFiles& arm) {
  SceneDescription scene = isUrdf(spec)       ? loadArmScene(spec, arm)
                           : isManifest(spec) ? loadSceneManifest(spec)
                                              : loadScene(spec);
  // A manifest names its scene itself (its stem by default); --name overrides every source.
  if (!name.empty()) {
    scene.name = name;
  } else if (!isManifest(spec)) {  // an arm's too: a URDF's robot name is not the scene's
    scene.name = defaultSceneName(spec);
  }
  return scene;
}

}  // namespace rmpd
