#include "client/render/PathSvg.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "common/arms/ArmMeshes.h"
#include "common/arms/SceneArm.h"

namespace rmpd {

namespace {

constexpr double kPanelSize = 460.0;  // pixels, the longer side of a panel
constexpr double kMargin = 30.0;
constexpr int kRobotPoses = 6;  // drawn along the path, start and goal included

std::string num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", v);
  return buffer;
}

std::string escapeXml(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

/** The robot's pose of one state as a rigid transform (R2 has no robot geometry to place). */
Eigen::Isometry3d poseOf(SpaceKind space, const std::vector<double>& s) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  if (space == SpaceKind::SE2) {
    pose.translation() = Eigen::Vector3d(s[0], s[1], 0.0);
    pose.linear() = Eigen::AngleAxisd(s[2], Eigen::Vector3d::UnitZ()).toRotationMatrix();
  } else if (space == SpaceKind::SE3) {
    pose.translation() = Eigen::Vector3d(s[0], s[1], s[2]);
    Eigen::Quaterniond q(s[6], s[3], s[4], s[5]);
    if (q.norm() > 1e-12) pose.linear() = q.normalized().toRotationMatrix();
  } else {
    pose.translation() = Eigen::Vector3d(s[0], s[1], 0.0);
  }
  return pose;
}

/** One orthographic panel: world axes (u, v) mapped into a pixel rectangle, v pointing up. */
class Panel {
 public:
  Panel(int u, int v, Eigen::Vector3d lo, Eigen::Vector3d hi, double left, double top)
      : u_(u), v_(v), left_(left), top_(top) {
    loU_ = lo[u];
    loV_ = lo[v];
    const double du = std::max(hi[u] - lo[u], 1e-9);
    const double dv = std::max(hi[v] - lo[v], 1e-9);
    scale_ = kPanelSize / std::max(du, dv);
    width_ = du * scale_;
    height_ = dv * scale_;
  }

  double width() const { return width_; }
  double height() const { return height_; }
  double x(const Eigen::Vector3d& p) const { return left_ + (p[u_] - loU_) * scale_; }
  double y(const Eigen::Vector3d& p) const { return top_ + height_ - (p[v_] - loV_) * scale_; }
  std::string point(const Eigen::Vector3d& p) const { return num(x(p)) + "," + num(y(p)); }

  /** The triangles of `mesh` under `pose`, skipping those seen edge-on (zero projected area). */
  void triangles(std::ostringstream& svg, const TriangleMesh& mesh, const Eigen::Isometry3d& pose,
                 const std::string& style) const {
    svg << "<g " << style << ">\n";
    for (const auto& t : mesh.triangles) {
      const Eigen::Vector3d a = pose * mesh.vertices[t[0]];
      const Eigen::Vector3d b = pose * mesh.vertices[t[1]];
      const Eigen::Vector3d c = pose * mesh.vertices[t[2]];
      const double area = (x(b) - x(a)) * (y(c) - y(a)) - (x(c) - x(a)) * (y(b) - y(a));
      if (std::abs(area) < 0.05) continue;
      svg << "<polygon points=\"" << point(a) << ' ' << point(b) << ' ' << point(c) << "\"/>\n";
    }
    svg << "</g>\n";
  }

  void frame(std::ostringstream& svg, const std::string& label) const {
    svg << "<rect x=\"" << num(left_) << "\" y=\"" << num(top_) << "\" width=\"" << num(width_)
        << "\" height=\"" << num(height_) << "\" fill=\"none\" stroke=\"#888\" stroke-dasharray=\"4 3\"/>\n";
    svg << "<text x=\"" << num(left_) << "\" y=\"" << num(top_ - 8)
        << "\" font-family=\"sans-serif\" font-size=\"13\">" << escapeXml(label) << "</text>\n";
  }

 private:
  int u_;
  int v_;
  double left_;
  double top_;
  double loU_ = 0.0;
  double loV_ = 0.0;
  double scale_ = 1.0;
  double width_ = 0.0;
  double height_ = 0.0;
};

/** What a path draws: the point that traces it (a rigid robot's origin, an arm's tool), and the
 * robot's triangles in the world at a state. */
class RobotDrawing {
 public:
  explicit RobotDrawing(const SceneDescription& scene) : scene_(scene) {
    if (scene.space != SpaceKind::JOINTS) return;
    arm_ = std::make_unique<ArmModel>(sceneArm(scene, "scene '" + scene.name + "' arm"));
    meshes_ = linkMeshes(*arm_);
    tool_ = arm_->linkIndex(scene.toolLink);
  }

  std::size_t stateDimension() const { return arm_ ? arm_->dimension() : rmpd::stateDimension(scene_.space); }

  Eigen::Vector3d point(const std::vector<double>& s) const {
    if (!arm_) return poseOf(scene_.space, s).translation();
    return arm_->linkPoses(s)[static_cast<std::size_t>(std::max(tool_, 0))].translation();
  }

  /** The robot's parts at `s` and the pose to draw each at. */
  std::vector<std::pair<TriangleMesh, Eigen::Isometry3d>> parts(const std::vector<double>& s) const {
    std::vector<std::pair<TriangleMesh, Eigen::Isometry3d>> out;
    if (arm_) {
      out.emplace_back(posedArmMesh(*arm_, meshes_, s), Eigen::Isometry3d::Identity());
      return out;
    }
    for (const auto& part : scene_.robot) out.emplace_back(part, poseOf(scene_.space, s));
    return out;
  }

 private:
  const SceneDescription& scene_;
  std::unique_ptr<ArmModel> arm_;
  std::vector<TriangleMesh> meshes_;
  int tool_ = -1;
};

void drawPath(std::ostringstream& svg, const Panel& panel, const RobotDrawing& robot,
              const std::vector<std::vector<double>>& path) {
  if (path.empty()) return;
  svg << "<polyline fill=\"none\" stroke=\"#d62728\" stroke-width=\"2\" points=\"";
  for (const auto& s : path) svg << panel.point(robot.point(s)) << ' ';
  svg << "\"/>\n";
  const auto marker = [&](const std::vector<double>& s, const char* colour) {
    const Eigen::Vector3d p = robot.point(s);
    svg << "<circle cx=\"" << num(panel.x(p)) << "\" cy=\"" << num(panel.y(p)) << "\" r=\"5\" fill=\""
        << colour << "\"/>\n";
  };
  marker(path.front(), "#2ca02c");
  marker(path.back(), "#1f77b4");
}

void drawRobot(std::ostringstream& svg, const Panel& panel, const RobotDrawing& robot,
               const std::vector<std::vector<double>>& path) {
  if (path.empty()) return;
  const int poses = std::min<int>(kRobotPoses, static_cast<int>(path.size()));
  for (int k = 0; k < poses; ++k) {
    const std::size_t i = poses == 1 ? 0 : static_cast<std::size_t>(k) * (path.size() - 1) / (poses - 1);
    for (const auto& [part, pose] : robot.parts(path[i]))
      panel.triangles(svg, part, pose,
                      "fill=\"#ff7f0e\" fill-opacity=\"0.25\" stroke=\"#ff7f0e\" stroke-width=\"0.3\"");
  }
}

void checkPath(const SceneDescription& scene, const RobotDrawing& robot,
               const std::vector<std::vector<double>>& path) {
  for (std::size_t i = 0; i < path.size(); ++i)
    if (path[i].size() != robot.stateDimension())
      throw std::invalid_argument("path state " + std::to_string(i) + " has " + std::to_string(path[i].size()) +
                                  " values, " + toString(scene.space) + " needs " +
                                  std::to_string(robot.stateDimension()));
}

/** The extent to draw: the scene's bounds when given, else the obstacles', grown by the path. */
void extent(const SceneDescription& scene, const RobotDrawing& robot, const std::vector<std::vector<double>>& path,
            Eigen::Vector3d& lo, Eigen::Vector3d& hi) {
  if (scene.space == SpaceKind::R2) {
    lo = {scene.bitmap.originX, scene.bitmap.originY, 0.0};
    hi = {scene.bitmap.originX + scene.bitmap.width * scene.bitmap.cellSize,
          scene.bitmap.originY + scene.bitmap.height * scene.bitmap.cellSize, 0.0};
  } else {
    lo = scene.environment.boundsMin();
    hi = scene.environment.boundsMax();
  }
  for (std::size_t i = 0; scene.space != SpaceKind::JOINTS && i < scene.lowerBounds.size() && i < 3; ++i) {
    lo[i] = std::min(lo[i], scene.lowerBounds[i]);
    hi[i] = std::max(hi[i], scene.upperBounds[i]);
  }
  for (const auto& s : path) {
    // An arm's whole body, not its tool alone: it reaches out of the obstacles' box.
    for (const auto& [part, pose] : scene.space == SpaceKind::JOINTS ? robot.parts(s) : decltype(robot.parts(s)){})
      for (const auto& v : part.vertices) {
        lo = lo.cwiseMin(pose * v);
        hi = hi.cwiseMax(pose * v);
      }
    const Eigen::Vector3d p = robot.point(s);
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
}

void drawBitmap(std::ostringstream& svg, const Panel& panel, const OccupancyGrid& grid) {
  svg << "<g fill=\"#555\">\n";
  // One rectangle per run of occupied cells in a row keeps large bitmaps small.
  for (int iy = 0; iy < grid.height; ++iy) {
    for (int ix = 0; ix < grid.width;) {
      if (!grid.isOccupied(ix, iy)) {
        ++ix;
        continue;
      }
      int end = ix;
      while (end < grid.width && grid.isOccupied(end, iy)) ++end;
      const Eigen::Vector3d a(grid.originX + ix * grid.cellSize, grid.originY + (iy + 1) * grid.cellSize, 0);
      const Eigen::Vector3d b(grid.originX + end * grid.cellSize, grid.originY + iy * grid.cellSize, 0);
      svg << "<rect x=\"" << num(panel.x(a)) << "\" y=\"" << num(panel.y(a)) << "\" width=\""
          << num(panel.x(b) - panel.x(a)) << "\" height=\"" << num(panel.y(b) - panel.y(a)) << "\"/>\n";
      ix = end;
    }
  }
  svg << "</g>\n";
}

}  // namespace

std::string renderPathSvg(const SceneDescription& scene, const std::vector<std::vector<double>>& path,
                          const std::string& title) {
  const RobotDrawing robot(scene);
  checkPath(scene, robot, path);
  Eigen::Vector3d lo;
  Eigen::Vector3d hi;
  extent(scene, robot, path, lo, hi);
  const bool threeD = scene.space == SpaceKind::SE3 || scene.space == SpaceKind::JOINTS;

  const double top = kMargin + 30.0;
  std::vector<Panel> panels;
  std::vector<std::string> labels;
  panels.emplace_back(0, 1, lo, hi, kMargin, top);
  labels.emplace_back(threeD ? "top view (x right, y up)" : "x right, y up");
  if (threeD) {
    panels.emplace_back(0, 2, lo, hi, 2 * kMargin + panels[0].width(), top);
    labels.emplace_back("side view (x right, z up)");
  }
  double width = kMargin;
  double height = 0.0;
  for (const auto& p : panels) {
    width += p.width() + kMargin;
    height = std::max(height, p.height());
  }
  height += top + kMargin + 20.0;

  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(width) << "\" height=\"" << num(height)
      << "\" viewBox=\"0 0 " << num(width) << ' ' << num(height) << "\">\n";
  svg << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg << "<text x=\"" << num(kMargin) << "\" y=\"24\" font-family=\"sans-serif\" font-size=\"15\">"
      << escapeXml(title) << "</text>\n";
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const Panel& panel = panels[i];
    panel.frame(svg, labels[i]);
    if (scene.space == SpaceKind::R2) {
      drawBitmap(svg, panel, scene.bitmap);
    } else {
      panel.triangles(svg, scene.environment, Eigen::Isometry3d::Identity(),
                      "fill=\"#444\" fill-opacity=\"0.12\" stroke=\"none\"");
      drawRobot(svg, panel, robot, path);
    }
    drawPath(svg, panel, robot, path);
  }
  svg << "<text x=\"" << num(kMargin) << "\" y=\"" << num(height - 12)
      << "\" font-family=\"sans-serif\" font-size=\"12\">"
      << "green: start, blue: goal, red: path of the "
      << (scene.space == SpaceKind::JOINTS ? "arm's tool" : "robot's origin")
      << (scene.space == SpaceKind::R2 ? "" : ", orange: robot poses") << "</text>\n";
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace rmpd
