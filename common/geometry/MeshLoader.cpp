#include "common/geometry/MeshLoader.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <filesystem>
#include <stdexcept>

namespace rmpd {

namespace {

void appendNode(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, TriangleMesh& out) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    const int offset = static_cast<int>(out.vertices.size());
    out.vertices.reserve(out.vertices.size() + mesh.mNumVertices);
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = transform * mesh.mVertices[v];
      out.vertices.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      // After aiProcess_Triangulate only points and lines have fewer indices; they bound no volume.
      if (face.mNumIndices != 3) continue;
      out.triangles.emplace_back(offset + static_cast<int>(face.mIndices[0]),
                                 offset + static_cast<int>(face.mIndices[1]),
                                 offset + static_cast<int>(face.mIndices[2]));
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) appendNode(scene, *node.mChildren[c], transform, out);
}

}  // namespace

TriangleMesh loadMesh(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw std::runtime_error("mesh file '" + path + "' does not exist or is not a regular file");

  Assimp::Importer importer;
  // The post-processing steps OMPL.app uses (RigidBodyGeometry::addRobotMesh), so that vertex
  // counts, and hence the robot centre, come out as in OMPL.app.
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_GenNormals | aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                  aiProcess_SortByPType | aiProcess_OptimizeGraph);
  if (scene == nullptr)
    throw std::runtime_error("mesh file '" + path + "' could not be read: " + importer.GetErrorString());
  if ((scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0 || scene->mRootNode == nullptr)
    throw std::runtime_error("mesh file '" + path + "' is incomplete or corrupt");

  TriangleMesh mesh;
  appendNode(*scene, *scene->mRootNode, aiMatrix4x4(), mesh);
  if (mesh.triangles.empty()) throw std::runtime_error("mesh file '" + path + "' holds no triangles");
  for (const auto& v : mesh.vertices)
    if (!v.allFinite())
      throw std::runtime_error("mesh file '" + path + "' holds a vertex that is not finite");
  return mesh;
}

Eigen::Vector3d vertexCentroid(const TriangleMesh& mesh) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& v : mesh.vertices) sum += v;
  return mesh.vertices.empty() ? sum : Eigen::Vector3d(sum / static_cast<double>(mesh.vertices.size()));
}

}  // namespace rmpd
