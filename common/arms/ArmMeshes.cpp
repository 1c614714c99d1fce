#include "common/arms/ArmMeshes.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>

#include <cmath>
#include <stdexcept>

#include "common/geometry/BoxMesh.h"
#include "common/geometry/CylinderMesh.h"
#include "common/geometry/FclModel.h"

namespace rmpd {

namespace {

// Sides of the prisms that stand in for cylinders: 24 stand 0.9 % of the radius proud of them.
constexpr int kPrismSides = 24;

TriangleMesh enclosingMesh(const fcl::CollisionGeometryd& shape) {
  if (const auto* box = dynamic_cast<const fcl::Boxd*>(&shape)) return makeBox(-0.5 * box->side, 0.5 * box->side);
  if (const auto* cylinder = dynamic_cast<const fcl::Cylinderd*>(&shape)) {
    // A regular prism whose faces touch the cylinder: its corners lie at r / cos(pi / n).
    const double radius = cylinder->radius / std::cos(M_PI / kPrismSides);
    return makeCylinder({0.0, 0.0, -0.5 * cylinder->lz}, {0.0, 0.0, 0.5 * cylinder->lz}, radius, kPrismSides);
  }
  if (const auto* sphere = dynamic_cast<const fcl::Sphered*>(&shape))
    return makeBox(Eigen::Vector3d::Constant(-sphere->radius), Eigen::Vector3d::Constant(sphere->radius));
  if (const auto* mesh = dynamic_cast<const BvhModel*>(&shape)) {
    TriangleMesh out;
    for (int i = 0; i < mesh->num_vertices; ++i) out.vertices.push_back(mesh->vertices[i]);
    for (int i = 0; i < mesh->num_tris; ++i) {
      const fcl::Triangle& t = mesh->tri_indices[i];
      out.triangles.emplace_back(static_cast<int>(t[0]), static_cast<int>(t[1]), static_cast<int>(t[2]));
    }
    return out;
  }
  throw std::invalid_argument("arm: a link shape of an unsupported kind");
}

}  // namespace

std::vector<TriangleMesh> linkMeshes(const ArmModel& arm) {
  std::vector<TriangleMesh> meshes(arm.links().size());
  for (std::size_t l = 0; l < arm.links().size(); ++l)
    for (const ArmShape& shape : arm.links()[l].shapes) {
      TriangleMesh part = enclosingMesh(*shape.geometry);
      for (Eigen::Vector3d& v : part.vertices) v = shape.origin * v;
      meshes[l].append(part);
    }
  return meshes;
}

TriangleMesh posedArmMesh(const ArmModel& arm, const std::vector<TriangleMesh>& meshes, const std::vector<double>& q) {
  const auto poses = arm.linkPoses(q);
  TriangleMesh out;
  for (std::size_t l = 0; l < meshes.size() && l < poses.size(); ++l) {
    TriangleMesh part = meshes[l];
    for (Eigen::Vector3d& v : part.vertices) v = poses[l] * v;
    out.append(part);
  }
  return out;
}

}  // namespace rmpd
