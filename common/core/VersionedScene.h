#pragma once

#include <cstdint>

#include "common/core/SceneDescription.h"

namespace rmpd {

/** A scene and the version that published it: a higher version replaces a lower one. What the
 * Scene topic carries (msg::Scene is this type) and what the scene store persists. */
struct VersionedScene {
  SceneDescription description;
  std::uint64_t version = 0;
};

}  // namespace rmpd
