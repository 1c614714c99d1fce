#include "common/files/SceneManifest.h"

#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/text_format.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/arms/UrdfLoader.h"
#include "common/files/QueryProto.h"
#include "common/geometry/MeshLoader.h"
#include "common/problems/SceneLoader.h"
#include "scene_store.pb.h"

namespace rmpd {

namespace {

namespace fs = std::filesystem;

/** Collects protobuf's text-format parse errors with their positions (1-based, as editors count). */
class ParseErrors : public google::protobuf::io::ErrorCollector {
 public:
  void AddError(int line, google::protobuf::io::ColumnNumber column, const std::string& message) override {
    if (!text_.empty()) text_ += "; ";
    text_ += "line " + std::to_string(line + 1) + ", column " + std::to_string(column + 1) + ": " + message;
  }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

std::string resolved(const fs::path& baseDir, const std::string& file) {
  const fs::path path(file);
  return (path.is_absolute() ? path : baseDir / path).string();
}

std::vector<double> values(const google::protobuf::RepeatedField<double>& field) {
  return std::vector<double>(field.begin(), field.end());
}

std::string readTextFile(const std::string& path, const std::string& what) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + what + " '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

SceneDescription sceneFromManifest(const std::string& text, const fs::path& baseDir, const std::string& what,
                                   const std::string& defaultName) {
  store::SceneManifest manifest;
  google::protobuf::TextFormat::Parser parser;
  ParseErrors errors;
  parser.RecordErrorsTo(&errors);
  if (!parser.ParseFromString(text, &manifest))
    throw std::invalid_argument("scene manifest " + what + ": " +
                                (errors.text().empty() ? std::string("cannot be parsed") : errors.text()));
  const auto fail = [&what](const std::string& problem) {
    return std::invalid_argument("scene manifest " + what + ": " + problem);
  };

  const std::string spaceText = manifest.space().empty() ? "SE3" : manifest.space();
  const auto space = spaceKindFromString(spaceText);
  if (!space) throw fail("unknown space '" + spaceText + "' (expected SE3, SE2, R2 or joints)");

  SceneDescription scene;
  if (*space == SpaceKind::JOINTS) {
    if (manifest.arm_urdf().empty()) throw fail("space joints needs the arm's URDF (arm_urdf)");
    if (manifest.environment_size() == 0) throw fail("no environment mesh file is named");
    if (manifest.robot_size() > 0 || !manifest.bitmap().empty())
      throw fail("space joints is an arm: its links are its URDF's, robot meshes and bitmaps do not apply");
    scene.space = SpaceKind::JOINTS;
    for (const auto& file : manifest.environment()) scene.environment.append(loadMesh(resolved(baseDir, file)));
    const std::string urdf = resolved(baseDir, manifest.arm_urdf());
    scene.armUrdf = readTextFile(urdf, "scene manifest " + what + " arm_urdf");
    scene.robot = readUrdfMeshes(scene.armUrdf, fs::path(urdf).parent_path(), "'" + urdf + "'");  // they travel with it
    scene.toolLink = manifest.tool_link();
  } else if (*space == SpaceKind::R2) {
    if (manifest.bitmap().empty()) throw fail("space R2 needs a bitmap (a .pgm/.ppm/.pbm image)");
    if (manifest.environment_size() > 0 || manifest.robot_size() > 0)
      throw fail("space R2 is a point robot on a bitmap: environment and robot meshes do not apply");
    scene = loadScene(resolved(baseDir, manifest.bitmap()));
  } else {
    if (!manifest.bitmap().empty()) throw fail("a bitmap applies to space R2 only");
    if (manifest.environment_size() == 0) throw fail("no environment mesh file is named");
    if (manifest.robot_size() == 0) throw fail("no robot mesh file is named");
    scene.space = *space;
    for (const auto& file : manifest.environment()) scene.environment.append(loadMesh(resolved(baseDir, file)));
    for (const auto& file : manifest.robot()) scene.robot.push_back(loadMesh(resolved(baseDir, file)));
    const std::string origin = manifest.robot_origin().empty() ? "file" : manifest.robot_origin();
    if (origin == "centroid") {
      TriangleMesh all;
      for (const auto& part : scene.robot) all.append(part);
      Eigen::Vector3d centre = vertexCentroid(all);
      if (*space == SpaceKind::SE2) centre.z() = 0.0;  // planar robots keep their height
      for (auto& part : scene.robot)
        for (auto& v : part.vertices) v -= centre;
    } else if (origin != "file") {
      throw fail("unknown robot_origin '" + origin + "' (expected file or centroid)");
    }
  }
  scene.name = manifest.name().empty() ? defaultName : manifest.name();
  if (manifest.has_bounds()) {
    scene.lowerBounds = values(manifest.bounds().lower());
    scene.upperBounds = values(manifest.bounds().upper());
  }
  if (manifest.has_default_query()) scene.defaultQuery = queryFromProto(manifest.default_query(), what + " default query");
  try {
    scene.validate();
  } catch (const std::invalid_argument& e) {
    throw fail(e.what());
  }
  return scene;
}

SceneDescription loadSceneManifest(const std::string& path) {
  const std::string text = readTextFile(path, "scene manifest");
  const fs::path file(path);
  return sceneFromManifest(text, file.parent_path(), "'" + path + "'", file.stem().string());
}

}  // namespace rmpd
