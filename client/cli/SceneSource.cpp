#include "client/cli/SceneSource.h"

#include <filesystem>

#include "common/problems/SceneLoader.h"
#include "common/files/SceneManifest.h"

namespace rmpd {

namespace {

constexpr const char* kBuiltinPrefix = "builtin:";

bool isManifest(const std::string& spec) {
  return std::filesystem::path(spec).extension() == ".pbtxt";
}

}  // namespace

std::string defaultSceneName(const std::string& spec) {
  if (spec.rfind(kBuiltinPrefix, 0) == 0) return spec.substr(std::string(kBuiltinPrefix).size());
  return std::filesystem::path(spec).stem().string();
}

SceneDescription loadSceneSource(const std::string& spec, const std::string& name) {
  SceneDescription scene = isManifest(spec) ? loadSceneManifest(spec) : loadScene(spec);
  // A manifest names its scene itself (its stem by default); --name overrides every source.
  if (!name.empty()) {
    scene.name = name;
  } else if (!isManifest(spec)) {
    scene.name = defaultSceneName(spec);
  }
  return scene;
}

}  // namespace rmpd
