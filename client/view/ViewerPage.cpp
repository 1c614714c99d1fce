#include "client/view/ViewerPage.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include <nlohmann/json.hpp>

#include "common/arms/ArmMeshes.h"
#include "common/arms/SceneArm.h"
#include "common/core/SpaceKind.h"

namespace rmpd {

// The bundle of viewer/src/viewer.js and three.js, generated at build time (client/view/CMakeLists.txt).
extern const char* const kViewerBundle;

namespace {

using Json = nlohmann::ordered_json;

std::string base64(const void* data, std::size_t size) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* bytes = static_cast<const unsigned char*>(data);
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  for (std::size_t i = 0; i < size; i += 3) {
    const std::uint32_t chunk = (static_cast<std::uint32_t>(bytes[i]) << 16) |
                                (i + 1 < size ? static_cast<std::uint32_t>(bytes[i + 1]) << 8 : 0) |
                                (i + 2 < size ? static_cast<std::uint32_t>(bytes[i + 2]) : 0);
    out += kAlphabet[(chunk >> 18) & 63];
    out += kAlphabet[(chunk >> 12) & 63];
    out += i + 1 < size ? kAlphabet[(chunk >> 6) & 63] : '=';
    out += i + 2 < size ? kAlphabet[chunk & 63] : '=';
  }
  return out;
}

// Little-endian, as typed arrays read them on every platform the viewer runs on.
static_assert(sizeof(float) == 4);

template <class T>
std::string packed(const std::vector<T>& values) {
  return base64(values.data(), values.size() * sizeof(T));
}

Json meshJson(const TriangleMesh& mesh) {
  std::vector<float> vertices;
  vertices.reserve(mesh.vertices.size() * 3);
  for (const auto& v : mesh.vertices)
    for (int a = 0; a < 3; ++a) vertices.push_back(static_cast<float>(v[a]));
  std::vector<std::uint32_t> indices;
  indices.reserve(mesh.triangles.size() * 3);
  for (const auto& t : mesh.triangles)
    for (int a = 0; a < 3; ++a) indices.push_back(static_cast<std::uint32_t>(t[a]));
  return Json{{"vertices", packed(vertices)}, {"indices", packed(indices)}};
}

// Between two states the viewer draws, no joint moves more than this (radians, or metres for a
// prismatic one): it interpolates link poses, and over such steps they stay close to the arm's.
constexpr double kArmDrawStep = 0.02;

/** An arm's path as the viewer draws it: its states densified in joint space (continuous joints the
 * short way round), at each every link's pose (x y z qx qy qz qw, float32) and the joint-space
 * distance travelled so far, which paces the animation. */
Json armPathJson(const ArmModel& arm, const ViewerPath& path) {
  std::vector<float> poses;
  std::vector<float> progress;
  double travelled = 0.0;
  const auto draw = [&](const std::vector<double>& q) {
    for (const Eigen::Isometry3d& pose : arm.linkPoses(q)) {
      const Eigen::Quaterniond rotation(pose.rotation());
      for (const double v : {pose.translation().x(), pose.translation().y(), pose.translation().z(), rotation.x(),
                             rotation.y(), rotation.z(), rotation.w()})
        poses.push_back(static_cast<float>(v));
    }
    progress.push_back(static_cast<float>(travelled));
  };
  for (std::size_t i = 0; i < path.states.size(); ++i) {
    if (path.states[i].size() != arm.dimension())
      throw std::invalid_argument("path '" + path.name + "': state " + std::to_string(i + 1) + " has " +
                                  std::to_string(path.states[i].size()) + " values for an arm of " +
                                  std::to_string(arm.dimension()) + " joints");
    if (i == 0) {
      draw(path.states[0]);
      continue;
    }
    const std::vector<double>& from = path.states[i - 1];
    std::vector<double> delta(from.size());
    double largest = 0.0;
    for (std::size_t j = 0; j < from.size(); ++j) {
      delta[j] = path.states[i][j] - from[j];
      if (arm.joints()[j].type == ArmJointType::CONTINUOUS) delta[j] = std::remainder(delta[j], 2.0 * M_PI);
      largest = std::max(largest, std::abs(delta[j]));
    }
    const int steps = std::max(1, static_cast<int>(std::ceil(largest / kArmDrawStep)));
    const double norm = Eigen::Map<const Eigen::VectorXd>(delta.data(), static_cast<Eigen::Index>(delta.size())).norm();
    std::vector<double> q(from.size());
    for (int k = 1; k <= steps; ++k) {
      for (std::size_t j = 0; j < q.size(); ++j) q[j] = from[j] + delta[j] * k / steps;
      travelled += norm / steps;
      draw(q);
    }
  }
  return Json{{"linkPoses", packed(poses)}, {"progress", packed(progress)}};
}

std::string sceneJson(const SceneDescription& scene, const std::vector<ViewerPath>& paths) {
  Json json;
  json["name"] = scene.name;
  json["space"] = toString(scene.space);
  std::optional<ArmModel> arm;
  if (scene.space == SpaceKind::JOINTS) {
    arm.emplace(sceneArm(scene, "scene '" + scene.name + "' arm"));
    json["environment"] = meshJson(scene.environment);
    json["robot"] = Json::array();
    for (const auto& link : linkMeshes(*arm)) json["robot"].push_back(meshJson(link));
    const int tool = scene.toolLink.empty() ? -1 : arm->linkIndex(scene.toolLink);
    json["toolLink"] = tool >= 0 ? tool : static_cast<int>(arm->links().size()) - 1;
  } else if (scene.space == SpaceKind::R2) {
    const OccupancyGrid& b = scene.bitmap;
    json["bitmap"] = Json{{"width", b.width},     {"height", b.height},   {"cellSize", b.cellSize},
                          {"originX", b.originX}, {"originY", b.originY}, {"occupied", base64(b.occupied.data(), b.occupied.size())}};
  } else {
    json["environment"] = meshJson(scene.environment);
    json["robot"] = Json::array();
    for (const auto& part : scene.robot) json["robot"].push_back(meshJson(part));
  }
  json["paths"] = Json::array();
  for (const auto& path : paths) {
    Json numbers = Json::object();
    for (const auto& [key, value] : path.numbers) numbers[key] = value;
    Json entry{{"name", path.name},
               {"states", path.states.empty() ? Json::array() : Json(path.states)},
               {"numbers", std::move(numbers)}};
    if (arm) entry["arm"] = armPathJson(*arm, path);
    json["paths"].push_back(std::move(entry));
  }
  return json.dump();
}

/** Text inside <script> must not end the element: "</script" becomes "<\/script", the same string in
 * JSON and in a JavaScript string or regular expression (the only places it can stand). */
std::string scriptSafe(std::string_view text) {
  constexpr std::string_view kEnd = "</script";
  std::string out;
  out.reserve(text.size());
  std::size_t from = 0;
  for (std::size_t at = text.find(kEnd); at != std::string_view::npos; at = text.find(kEnd, at + 1)) {
    out.append(text.substr(from, at + 1 - from));
    out.push_back('\\');
    from = at + 1;
  }
  out.append(text.substr(from));
  return out;
}

constexpr std::string_view kHead = R"(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>rmpd view</title>
<style>
  html, body { margin: 0; height: 100%; font: 13px sans-serif; }
  #rmpd-canvas { position: absolute; inset: 0; width: 100%; height: 100%; display: block; }
  #rmpd-panel { position: absolute; top: 8px; left: 8px; background: rgba(255,255,255,0.85); padding: 8px;
                border-radius: 4px; }
  #rmpd-info { margin: 6px 0 0; white-space: pre; }
  #rmpd-scrubber { width: 260px; vertical-align: middle; }
</style></head>
<body>
<canvas id="rmpd-canvas"></canvas>
<div id="rmpd-panel">
  <button id="rmpd-play">pause</button>
  <input id="rmpd-scrubber" type="range" min="0" max="1000" value="0">
  <select id="rmpd-path"></select>
  <pre id="rmpd-info"></pre>
</div>
<script type="application/json" id="rmpd-data">)";

}  // namespace

std::string viewerNumber(double value) {
  std::ostringstream text;
  text.precision(6);
  text << value;
  return text.str();
}

std::string viewerHtml(const SceneDescription& scene, const std::vector<ViewerPath>& paths) {
  std::string html(kHead);
  html += scriptSafe(sceneJson(scene, paths));
  html += "</script>\n<script>";
  html += scriptSafe(kViewerBundle);
  html += "</script>\n</body></html>\n";
  return html;
}

}  // namespace rmpd
