#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "common/core/VersionedScene.h"

namespace rmpd {

/** The scene store's files: one binary protobuf StoredScene (common/files/scene_store.proto) per scene, named
 * after the scene, in the server's state directory. */
inline constexpr std::uint32_t kStoredSceneFormat = 1;
inline constexpr const char* kStoredSceneExtension = ".scene.pb";

std::string encodeStoredScene(const VersionedScene& scene);
/** Throws std::runtime_error naming `what` (e.g. the file) when `bytes` is not a StoredScene of our
 * format. The scene is converted, not validated: SceneDescription::validate() is the caller's. */
VersionedScene decodeStoredScene(const std::string& bytes, const std::string& what);

/** dir/<name with unsafe characters %-escaped>.scene.pb */
std::filesystem::path storedScenePath(const std::filesystem::path& dir, const std::string& sceneName);

/** Writes the scene atomically (a temporary file renamed over the old one), so that a crash leaves
 * either the old or the new version. Creates `dir` when missing. Throws std::runtime_error naming the
 * file on failure. */
void saveStoredScene(const std::filesystem::path& dir, const VersionedScene& scene);

/** Every stored scene in `dir` (none when it does not exist). A file that cannot be read or decoded
 * is reported to `onError(file, reason)` and skipped: one bad file must not stop a server. */
std::vector<VersionedScene> loadStoredScenes(
    const std::filesystem::path& dir,
    const std::function<void(const std::filesystem::path&, const std::string&)>& onError);

}  // namespace rmpd
