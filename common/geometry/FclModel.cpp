#include "common/geometry/FclModel.h"

#include <stdexcept>
#include <vector>

namespace rmpd {

std::shared_ptr<const BvhModel> makeBvhModel(const TriangleMesh& mesh) {
  std::vector<fcl::Vector3d> points(mesh.vertices.begin(), mesh.vertices.end());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles)
    triangles.emplace_back(static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]),
                           static_cast<std::size_t>(t[2]));
  auto model = std::make_shared<BvhModel>();
  if (model->beginModel(static_cast<int>(triangles.size()), static_cast<int>(points.size())) != fcl::BVH_OK ||
      model->addSubModel(points, triangles) != fcl::BVH_OK || model->endModel() != fcl::BVH_OK)
    throw std::invalid_argument("FCL could not build a BVH of a mesh with " +
                                std::to_string(triangles.size()) + " triangles");
  model->computeLocalAABB();
  return model;
}

}  // namespace rmpd
