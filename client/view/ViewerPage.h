#pragma once

#include <map>
#include <string>
#include <vector>

#include "common/core/SceneDescription.h"

namespace rmpd {

/** One path the viewer shows: its states in OMPL's matrix format and the numbers shown beside it
 * (name to text, in order of the keys). */
struct ViewerPath {
  std::string name;
  std::vector<std::vector<double>> states;
  std::map<std::string, std::string> numbers;
};

/** One self-contained HTML file that draws `scene` and `paths` in 3D (three.js, bundled from
 * viewer/ and inlined: it opens from disk with no network): the environment and robot meshes (packed
 * as base64 float32 / uint32 arrays), each path as a polyline, the robot animated along the chosen
 * path with play/pause, a scrubber and a path picker, orbit/pan/zoom; a bitmap scene is drawn flat
 * with the robot as a dot; an arm (JOINTS) as its links (linkMeshes), posed by forward kinematics
 * along its path densified in joint space, with its tool's path as the polyline. `#t=F` in the URL
 * opens it paused at fraction F of the path. Throws std::invalid_argument naming the problem when an
 * arm's URDF cannot be read or a path's state has the wrong number of joint values. */
std::string viewerHtml(const SceneDescription& scene, const std::vector<ViewerPath>& paths);

/** A number as the viewer shows it beside a path: 6 significant digits. */
std::string viewerNumber(double value);

}  // namespace rmpd
