#pragma once

#include <filesystem>
#include <string>

#include "common/core/SceneDescription.h"

namespace rmpd {

/** Loads a .pbtxt scene manifest (protobuf text format, message rmpd.store.SceneManifest in
 * common/files/scene_store.proto): mesh files relative to the manifest, state space, bounds, default query.
 * The name defaults to the manifest's file stem. Throws std::runtime_error naming the file when the
 * manifest or a mesh it names cannot be read, std::invalid_argument naming the manifest and the
 * problem (a syntax error with its line and column, an unknown space, no meshes, bounds or query of
 * the wrong size, ...). The result has passed SceneDescription::validate(). */
SceneDescription loadSceneManifest(const std::string& path);

/** The same from manifest text; relative paths are resolved against `baseDir`, `what` names the
 * manifest in errors and `defaultName` is used when the manifest names no scene. */
SceneDescription sceneFromManifest(const std::string& text, const std::filesystem::path& baseDir,
                                   const std::string& what, const std::string& defaultName);

}  // namespace rmpd
