#include "common/problems/OmplAppConfig.h"

#include <Eigen/Geometry>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "common/geometry/MeshLoader.h"

namespace rmpd {

namespace {

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

/// The key = value pairs of the [problem] section (INI syntax as Boost.ProgramOptions reads it).
std::map<std::string, std::string> readProblemSection(const std::string& text, const std::string& what) {
  std::istringstream in(text);
  std::map<std::string, std::string> values;
  std::string section;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const auto comment = line.find('#');  // as Boost.ProgramOptions, which OMPL.app uses
    line = trim(comment == std::string::npos ? line : line.substr(0, comment));
    if (line.empty()) continue;
    if (line.front() == '[') {
      if (line.back() != ']')
        throw std::invalid_argument("problem file " + what + ", line " + std::to_string(number) +
                                    ": malformed section header");
      section = trim(line.substr(1, line.size() - 2));
      continue;
    }
    const auto eq = line.find('=');
    if (eq == std::string::npos)
      throw std::invalid_argument("problem file " + what + ", line " + std::to_string(number) +
                                  ": expected key = value");
    if (section == "problem") values[trim(line.substr(0, eq))] = trim(line.substr(eq + 1));
  }
  return values;
}

class Keys {
 public:
  Keys(std::string what, std::map<std::string, std::string> values)
      : what_(std::move(what)), values_(std::move(values)) {}

  bool has(const std::string& key) const { return values_.count(key) != 0; }

  std::string text(const std::string& key) const {
    const auto it = values_.find(key);
    if (it == values_.end() || it->second.empty())
      throw std::invalid_argument("problem file " + what_ + ": [problem] has no '" + key + "'");
    return it->second;
  }

  double number(const std::string& key) const {
    const std::string value = text(key);
    errno = 0;
    char* end = nullptr;
    const double x = std::strtod(value.c_str(), &end);
    if (end == value.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(x))
      throw std::invalid_argument("problem file " + what_ + ": '" + key + "' is not a finite number: '" +
                                  value + "'");
    return x;
  }

  double number(const std::string& key, double fallback) const { return has(key) ? number(key) : fallback; }

  const std::string& what() const { return what_; }

 private:
  std::string what_;
  std::map<std::string, std::string> values_;
};

/// One state in OMPL's matrix format, from `prefix`.x/.y(/.z)/.theta(/.axis.*).
std::vector<double> readState(const Keys& keys, const std::string& prefix, SpaceKind space) {
  const double x = keys.number(prefix + ".x");
  const double y = keys.number(prefix + ".y");
  const double theta = keys.number(prefix + ".theta", 0.0);
  if (space == SpaceKind::SE2) return {x, y, theta};
  const double z = keys.number(prefix + ".z");
  Eigen::Vector3d axis(keys.number(prefix + ".axis.x", 0.0), keys.number(prefix + ".axis.y", 0.0),
                       keys.number(prefix + ".axis.z", 0.0));
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  if (theta != 0.0) {
    if (axis.norm() < 1e-12)
      throw std::invalid_argument("problem file " + keys.what() + ": " + prefix +
                                  ".theta is not zero but the rotation axis is missing or zero");
    q = Eigen::Quaterniond(Eigen::AngleAxisd(theta, axis.normalized()));
  }
  return {x, y, z, q.x(), q.y(), q.z(), q.w()};
}

}  // namespace

SceneDescription loadOmplAppConfig(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw std::runtime_error("problem file '" + path + "' does not exist or is not a regular file");
  std::ifstream in(path);
  if (!in) throw std::runtime_error("problem file '" + path + "' cannot be opened");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw std::runtime_error("problem file '" + path + "' could not be read");
  const std::filesystem::path file(path);
  return omplAppConfigFromText(text.str(), file.parent_path(), "'" + path + "'", file.stem().string());
}

SceneDescription omplAppConfigFromText(const std::string& text, const std::filesystem::path& baseDir,
                                       const std::string& what, const std::string& defaultName) {
  const Keys keys(what, readProblemSection(text, what));
  auto meshPath = [&](const std::string& key) {
    const std::filesystem::path file(keys.text(key));
    return (file.is_absolute() ? file : baseDir / file).string();
  };

  SceneDescription scene;
  scene.name = keys.has("name") ? keys.text("name") : defaultName;
  scene.space = keys.has("start.z") ? SpaceKind::SE3 : SpaceKind::SE2;

  scene.environment = loadMesh(meshPath("world"));
  TriangleMesh robot = loadMesh(meshPath("robot"));
  // OMPL.app's robot frame: the origin at the centroid of the robot's vertices.
  Eigen::Vector3d centre = vertexCentroid(robot);
  if (scene.space == SpaceKind::SE2) centre.z() = 0.0;
  for (auto& v : robot.vertices) v -= centre;
  scene.robot.push_back(std::move(robot));

  scene.defaultQuery = Query{readState(keys, "start", scene.space), readState(keys, "goal", scene.space)};

  const char* axes[3] = {"x", "y", "z"};
  const std::size_t dim = translationDimension(scene.space);
  std::size_t given = 0;
  for (std::size_t a = 0; a < dim; ++a)
    given += keys.has(std::string("volume.min.") + axes[a]) + keys.has(std::string("volume.max.") + axes[a]);
  if (given != 0 && given != 2 * dim)
    throw std::invalid_argument("problem file " + what +
                                ": volume.min.* and volume.max.* must be given for all of " +
                                (dim == 3 ? "x, y and z" : "x and y") + " or not at all");
  if (given != 0) {
    for (std::size_t a = 0; a < dim; ++a) {
      scene.lowerBounds.push_back(keys.number(std::string("volume.min.") + axes[a]));
      scene.upperBounds.push_back(keys.number(std::string("volume.max.") + axes[a]));
    }
  }
  try {
    scene.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("problem file " + what + ": " + e.what());
  }
  return scene;
}

}  // namespace rmpd
