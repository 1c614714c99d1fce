#pragma once

#include <string>
#include <vector>

#include "common/core/SceneDescription.h"

namespace rmpd {

/** An arm's scene from its URDF file: what else a `scene put FILE.urdf` needs. */
struct ArmSceneFiles {
  std::vector<std::string> environment;  ///< the obstacles' meshes, in the arm's root frame
  std::string toolLink;                  ///< the link goal poses place
};

/** The scene a `scene put` argument names: "builtin:NAME" (or a bare built-in name), an OMPL.app
 * .cfg, a .pgm/.ppm bitmap (all through loadScene()), a .pbtxt scene manifest (common/files), or an
 * arm's .urdf with `arm`'s files (no default query: plan with --start and a goal). Its name is
 * `name` when given, else the file's stem or the built-in's name. An arm whose URDF a server could
 * not build (its links as meshes, which do not travel yet) is refused here. Throws what the
 * loaders throw: std::runtime_error for unreadable files, std::invalid_argument for malformed
 * content. */
SceneDescription loadSceneSource(const std::string& spec, const std::string& name = "", const ArmSceneFiles& arm = {});

/** The default scene name of `spec`: the built-in's name, or the file's stem. */
std::string defaultSceneName(const std::string& spec);

}  // namespace rmpd
