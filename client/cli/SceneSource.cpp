#include "client/cli/SceneSource.h"

#include <filesystem>
#include <stdexcept>

#include "common/problems/SceneLoader.h"

// The .pbtxt manifest loader is rmpd::idl's (it owns the protobuf schema). Until it lands there, a
// manifest is refused with a clear message rather than misread.
#if __has_include("idl/SceneManifest.h")
#include "idl/SceneManifest.h"
#define RMPD_HAVE_SCENE_MANIFEST 1
#endif

namespace rmpd {

namespace {

constexpr const char* kBuiltinPrefix = "builtin:";

bool isManifest(const std::string& spec) {
  return std::filesystem::path(spec).extension() == ".pbtxt";
}

SceneDescription loadManifest(const std::string& spec) {
#ifdef RMPD_HAVE_SCENE_MANIFEST
  return loadSceneManifest(spec);
#else
  throw std::runtime_error("'" + spec +
                           "': this build has no .pbtxt scene manifest loader (idl/SceneManifest.h)");
#endif
}

}  // namespace

std::string defaultSceneName(const std::string& spec) {
  if (spec.rfind(kBuiltinPrefix, 0) == 0) return spec.substr(std::string(kBuiltinPrefix).size());
  return std::filesystem::path(spec).stem().string();
}

SceneDescription loadSceneSource(const std::string& spec, const std::string& name) {
  SceneDescription scene = isManifest(spec) ? loadManifest(spec) : loadScene(spec);
  // A manifest may name its scene itself; --name overrides, and only an unnamed scene takes the stem.
  if (!name.empty()) {
    scene.name = name;
  } else if (scene.name.empty() || !isManifest(spec)) {
    scene.name = defaultSceneName(spec);
  }
  return scene;
}

}  // namespace rmpd
