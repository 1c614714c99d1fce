#pragma once

#include <string>
#include <vector>

#include "common/core/SceneDescription.h"

namespace rmpd {

/** A picture of a planned path as SVG, without any graphics dependency.
 *
 * R2: the occupancy bitmap and the path. SE2: the top view of the environment and the robot.
 * SE3: two panels, a top (x-y) and a side (x-z) orthographic projection of the environment's
 * triangles, drawn translucent so that overlapping walls read darker; the path of the robot's origin;
 * and the robot's own triangles at a few poses along the path (start and goal among them). An arm
 * (JOINTS) as SE3, its tool tracing the path and its links (linkMeshes()) drawn at a few states.
 * `path` is in OMPL's matrix format for scene.space; an empty path draws the scene alone. Throws
 * std::invalid_argument when a state has the wrong dimension for the scene. */
std::string renderPathSvg(const SceneDescription& scene, const std::vector<std::vector<double>>& path,
                          const std::string& title);

}  // namespace rmpd
