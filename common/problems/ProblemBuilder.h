#pragma once

#include "common/core/Problem.h"
#include "common/core/SceneDescription.h"

namespace rmpd {

/** Validates `scene` and builds its collision structures once (FCL BVHs and the signed distance
 * field for meshes, the distance transform for bitmaps). Heavy; the result is read-only and shared.
 * Throws std::invalid_argument naming the problem in the scene. Bounds left empty are inferred. */
ProblemPtr buildProblem(const SceneDescription& scene);

}  // namespace rmpd
