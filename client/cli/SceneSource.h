#pragma once

#include <string>

#include "common/core/SceneDescription.h"

namespace rmpd {

/** The scene a `scene put` argument names: "builtin:NAME" (or a bare built-in name), an OMPL.app
 * .cfg, a .pgm/.ppm bitmap (all through loadScene()), or a .pbtxt scene manifest (through the idl
 * library's manifest loader). Its name is `name` when given, else the file's stem or the built-in's
 * name. Throws what the loaders throw: std::runtime_error for unreadable files,
 * std::invalid_argument for malformed content. */
SceneDescription loadSceneSource(const std::string& spec, const std::string& name = "");

/** The default scene name of `spec`: the built-in's name, or the file's stem. */
std::string defaultSceneName(const std::string& spec);

}  // namespace rmpd
