#pragma once

#include <filesystem>
#include <string>

#include "common/core/SceneDescription.h"

namespace rmpd {

/** Reads an OMPL.app rigid-body problem (.cfg, the format of OMPL.app's resources and of
 * ompl_benchmark): the [problem] section's `robot` and `world` meshes (paths relative to the .cfg),
 * `start.*` and `goal.*`, and the optional `volume.min.*` / `volume.max.*` bounds. Other sections
 * ([benchmark], [planner]) and unknown keys are ignored.
 *
 * SE3 when `start.z` is given: a state is x y z and a rotation of `theta` radians about
 * (`axis.x`, `axis.y`, `axis.z`), stored as x y z qx qy qz qw. SE2 otherwise: x y theta.
 *
 * As in OMPL.app, the robot frame's origin is the robot mesh's vertex centroid (its "robot centre",
 * z dropped for SE2), so the robot mesh is shifted by minus that centroid. Bounds stay empty when
 * the file has no `volume.*`; buildProblem() then infers them like OMPL.app.
 *
 * Throws std::runtime_error naming the file when it (or a mesh) is missing or unreadable, and
 * std::invalid_argument naming the file and the key when a value is missing or malformed. */
SceneDescription loadOmplAppConfig(const std::string& path);

/** The same from the file's text: meshes are resolved against `baseDir`, `what` names the file in
 * errors and `defaultName` is the scene's name when [problem] gives none. */
SceneDescription omplAppConfigFromText(const std::string& text, const std::filesystem::path& baseDir,
                                       const std::string& what, const std::string& defaultName);

}  // namespace rmpd
