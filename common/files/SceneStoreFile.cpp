#include "common/files/SceneStoreFile.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "common/files/QueryProto.h"
#include "scene_store.pb.h"

namespace rmpd {

namespace {

namespace fs = std::filesystem;

void toProto(const TriangleMesh& mesh, store::Mesh& out) {
  out.mutable_vertices()->Reserve(static_cast<int>(mesh.vertices.size() * 3));
  for (const auto& v : mesh.vertices) {
    out.add_vertices(v.x());
    out.add_vertices(v.y());
    out.add_vertices(v.z());
  }
  out.mutable_indices()->Reserve(static_cast<int>(mesh.triangles.size() * 3));
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) out.add_indices(static_cast<std::uint32_t>(t[k]));
}

TriangleMesh fromProto(const store::Mesh& mesh, const std::string& what) {
  if (mesh.vertices_size() % 3 != 0 || mesh.indices_size() % 3 != 0)
    throw std::runtime_error(what + ": vertex or index count is not a multiple of 3");
  TriangleMesh out;
  out.vertices.reserve(static_cast<std::size_t>(mesh.vertices_size() / 3));
  for (int i = 0; i < mesh.vertices_size(); i += 3)
    out.vertices.emplace_back(mesh.vertices(i), mesh.vertices(i + 1), mesh.vertices(i + 2));
  out.triangles.reserve(static_cast<std::size_t>(mesh.indices_size() / 3));
  const auto vertexCount = static_cast<std::uint32_t>(out.vertices.size());
  for (int i = 0; i < mesh.indices_size(); i += 3) {
    for (int k = 0; k < 3; ++k)
      if (mesh.indices(i + k) >= vertexCount) throw std::runtime_error(what + ": vertex index out of range");
    out.triangles.emplace_back(static_cast<int>(mesh.indices(i)), static_cast<int>(mesh.indices(i + 1)),
                               static_cast<int>(mesh.indices(i + 2)));
  }
  return out;
}

store::Space toProto(SpaceKind space) {
  switch (space) {
    case SpaceKind::R2:
      return store::SPACE_R2;
    case SpaceKind::SE2:
      return store::SPACE_SE2;
    case SpaceKind::JOINTS:
      return store::SPACE_JOINTS;
    case SpaceKind::SE3:
      break;
  }
  return store::SPACE_SE3;
}

SpaceKind fromProto(store::Space space, const std::string& what) {
  switch (space) {
    case store::SPACE_R2:
      return SpaceKind::R2;
    case store::SPACE_SE2:
      return SpaceKind::SE2;
    case store::SPACE_SE3:
      return SpaceKind::SE3;
    case store::SPACE_JOINTS:
      return SpaceKind::JOINTS;
    default:
      break;
  }
  throw std::runtime_error(what + ": unknown state space " + std::to_string(static_cast<int>(space)));
}

std::vector<double> copied(const google::protobuf::RepeatedField<double>& values) {
  return std::vector<double>(values.begin(), values.end());
}

}  // namespace

std::string encodeStoredScene(const VersionedScene& scene) {
  const SceneDescription& d = scene.description;
  store::StoredScene stored;
  stored.set_format(kStoredSceneFormat);
  stored.set_version(scene.version);
  stored.set_stored_unix_ms(std::chrono::duration_cast<std::chrono::milliseconds>(
                                std::chrono::system_clock::now().time_since_epoch())
                                .count());
  store::SceneData& data = *stored.mutable_scene();
  data.set_name(d.name);
  data.set_space(toProto(d.space));
  if (!d.bitmap.empty()) {
    store::Bitmap& bitmap = *data.mutable_bitmap();
    bitmap.set_width(static_cast<std::uint32_t>(d.bitmap.width));
    bitmap.set_height(static_cast<std::uint32_t>(d.bitmap.height));
    bitmap.set_cell_size(d.bitmap.cellSize);
    bitmap.set_origin_x(d.bitmap.originX);
    bitmap.set_origin_y(d.bitmap.originY);
    bitmap.set_occupied(std::string(d.bitmap.occupied.begin(), d.bitmap.occupied.end()));
  }
  toProto(d.environment, *data.mutable_environment());
  for (const auto& part : d.robot) toProto(part, *data.add_robot());
  data.mutable_lower_bounds()->Add(d.lowerBounds.begin(), d.lowerBounds.end());
  data.mutable_upper_bounds()->Add(d.upperBounds.begin(), d.upperBounds.end());
  if (d.defaultQuery) queryToProto(*d.defaultQuery, *data.mutable_default_query());
  data.set_arm_urdf(d.armUrdf);
  data.set_tool_link(d.toolLink);
  std::string bytes;
  if (!stored.SerializeToString(&bytes)) throw std::runtime_error("scene '" + d.name + "' could not be serialised");
  return bytes;
}

VersionedScene decodeStoredScene(const std::string& bytes, const std::string& what) {
  store::StoredScene stored;
  if (!stored.ParseFromString(bytes)) throw std::runtime_error(what + " is not a stored scene (protobuf parse failed)");
  if (stored.format() != kStoredSceneFormat)
    throw std::runtime_error(what + " has stored-scene format " + std::to_string(stored.format()) + ", expected " +
                             std::to_string(kStoredSceneFormat));
  const store::SceneData& data = stored.scene();
  VersionedScene scene;
  scene.version = stored.version();
  SceneDescription& d = scene.description;
  d.name = data.name();
  d.space = fromProto(data.space(), what);
  if (data.has_bitmap()) {
    d.bitmap.width = static_cast<int>(data.bitmap().width());
    d.bitmap.height = static_cast<int>(data.bitmap().height());
    d.bitmap.cellSize = data.bitmap().cell_size();
    d.bitmap.originX = data.bitmap().origin_x();
    d.bitmap.originY = data.bitmap().origin_y();
    d.bitmap.occupied.assign(data.bitmap().occupied().begin(), data.bitmap().occupied().end());
  }
  d.environment = fromProto(data.environment(), what + " environment");
  for (int i = 0; i < data.robot_size(); ++i)
    d.robot.push_back(fromProto(data.robot(i), what + " robot part " + std::to_string(i)));
  d.lowerBounds = copied(data.lower_bounds());
  d.upperBounds = copied(data.upper_bounds());
  if (data.has_default_query()) d.defaultQuery = queryFromProto(data.default_query(), what + " default query");
  d.armUrdf = data.arm_urdf();
  d.toolLink = data.tool_link();
  return scene;
}

fs::path storedScenePath(const fs::path& dir, const std::string& sceneName) {
  // Scene names come from the network: escape everything but a safe set so that no name can leave
  // the directory ("../x") or collide with another after escaping.
  std::ostringstream file;
  for (unsigned char c : sceneName) {
    if (std::isalnum(c) || c == '_' || c == '-') {
      file << c;
    } else {
      static const char* hex = "0123456789ABCDEF";
      file << '%' << hex[c >> 4] << hex[c & 15];
    }
  }
  return dir / (file.str() + kStoredSceneExtension);
}

namespace {

void writeDurably(const fs::path& path, const std::string& bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot create '" + path.string() + "': " + std::strerror(errno));
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = std::strerror(errno);
      ::close(fd);
      throw std::runtime_error("cannot write '" + path.string() + "': " + why);
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd);
    throw std::runtime_error("cannot sync '" + path.string() + "': " + why);
  }
  if (::close(fd) != 0) throw std::runtime_error("cannot close '" + path.string() + "': " + std::strerror(errno));
}

void syncDirectory(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;  // the rename is done; only its durability across a power loss is not proven
  (void)::fsync(fd);
  ::close(fd);
}

}  // namespace

void saveStoredScene(const fs::path& dir, const VersionedScene& scene) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create state directory '" + dir.string() + "': " + ec.message());
  const fs::path path = storedScenePath(dir, scene.description.name);
  const fs::path temporary = path.string() + ".tmp";
  const std::string bytes = encodeStoredScene(scene);
  // Written whole to a temporary file and made durable before it replaces the old one (rename is
  // atomic), then the directory entry made durable: a crash or power loss at any moment leaves the
  // old version or the new one, never a part of either.
  writeDurably(temporary, bytes);
  fs::rename(temporary, path, ec);
  if (ec) throw std::runtime_error("cannot rename '" + temporary.string() + "' to '" + path.string() + "': " + ec.message());
  syncDirectory(dir);
}

std::vector<VersionedScene> loadStoredScenes(
    const fs::path& dir, const std::function<void(const fs::path&, const std::string&)>& onError) {
  std::vector<VersionedScene> scenes;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return scenes;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const fs::path& path = entry.path();
    const std::string name = path.filename().string();
    const std::string extension = kStoredSceneExtension;
    if (name.size() <= extension.size() || name.compare(name.size() - extension.size(), extension.size(), extension) != 0)
      continue;
    try {
      std::ifstream in(path, std::ios::binary);
      if (!in) throw std::runtime_error("cannot open '" + path.string() + "'");
      std::ostringstream bytes;
      bytes << in.rdbuf();
      // Appending rather than `"'" + path.string() + "'"` sidesteps GCC 12's false -Wrestrict alarm.
      std::string what = "'";
      what.append(path.string()).append("'");
      scenes.push_back(decodeStoredScene(bytes.str(), what));
    } catch (const std::exception& e) {
      onError(path, e.what());
    }
  }
  if (ec) onError(dir, "cannot list the directory: " + ec.message());
  return scenes;
}

}  // namespace rmpd
