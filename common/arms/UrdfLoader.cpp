#include "common/arms/UrdfLoader.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/geometry/FclModel.h"
#include "common/geometry/MeshLoader.h"

namespace rmpd {

namespace {

Eigen::Isometry3d isometryOf(const urdf::Pose& pose) {
  double x = 0, y = 0, z = 0, w = 1;
  pose.rotation.getQuaternion(x, y, z, w);
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translate(Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z));
  out.rotate(Eigen::Quaterniond(w, x, y, z).normalized());
  return out;
}

/** A mesh file name as a path to read: package:// refused (no ROS package path here), file:// stripped. */
std::filesystem::path meshPath(const std::string& filename, const std::filesystem::path& baseDir, const std::string& where) {
  if (filename.rfind("package://", 0) == 0)
    throw std::invalid_argument(where + " names the mesh '" + filename +
                                "': package:// needs a ROS package path; give the file relative to the URDF instead");
  const std::filesystem::path path(filename.rfind("file://", 0) == 0 ? filename.substr(7) : filename);
  return path.is_absolute() ? path : baseDir / path;
}

urdf::ModelInterfaceSharedPtr parsed(const std::string& xml, const std::string& what) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  if (!model || !model->getRoot())
    throw std::invalid_argument("URDF " + what + " could not be parsed (urdfdom's message is above)");
  return model;
}

std::vector<urdf::CollisionSharedPtr> collisionsOf(const urdf::Link& link) {
  std::vector<urdf::CollisionSharedPtr> collisions = link.collision_array;
  if (collisions.empty() && link.collision) collisions.push_back(link.collision);
  return collisions;
}

class Builder {
 public:
  Builder(const std::filesystem::path& baseDir, std::string what, const UrdfMeshes& carried)
      : baseDir_(baseDir), what_(std::move(what)), carried_(carried) {}

  [[noreturn]] void fail(const std::string& problem) const {
    throw std::invalid_argument("URDF " + what_ + ": " + problem);
  }

  /** Appends `link` (reached through `joint`, null for the root) and everything below it. */
  void add(const urdf::Link& link, const urdf::Joint* joint, int parent) {
    ArmLink out;
    out.name = link.name;
    out.parent = parent;
    const int index = static_cast<int>(links_.size());
    if (joint != nullptr) {
      out.parentToJoint = isometryOf(joint->parent_to_joint_origin_transform);
      if (joint->mimic) fail("joint '" + joint->name + "' mimics another joint, which is not supported");
      switch (joint->type) {
        case urdf::Joint::FIXED:
          break;
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS:
        case urdf::Joint::PRISMATIC:
          out.joint = static_cast<int>(joints_.size());
          joints_.push_back(variableJoint(*joint, index));
          break;
        default:
          fail("joint '" + joint->name + "' is floating or planar; an arm's joints are revolute, continuous, "
               "prismatic or fixed");
      }
    }
    for (const auto& collision : collisionsOf(link))
      if (collision && collision->geometry) out.shapes.push_back({shapeOf(*collision->geometry, link.name), isometryOf(collision->origin)});
    links_.push_back(std::move(out));
    for (const auto& child : link.child_joints) {
      const auto childLink = std::find_if(link.child_links.begin(), link.child_links.end(),
                                          [&child](const urdf::LinkSharedPtr& l) { return l->name == child->child_link_name; });
      if (childLink == link.child_links.end()) fail("joint '" + child->name + "' has no child link");
      add(**childLink, child.get(), index);
    }
  }

  std::vector<ArmLink> links() { return std::move(links_); }
  std::vector<ArmJoint> joints() { return std::move(joints_); }

 private:
  ArmJoint variableJoint(const urdf::Joint& joint, int link) const {
    ArmJoint out;
    out.name = joint.name;
    out.link = link;
    const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
    if (!(axis.norm() > 1e-12)) fail("joint '" + joint.name + "' has a zero axis");
    out.axis = axis.normalized();
    if (joint.type == urdf::Joint::CONTINUOUS) {
      out.type = ArmJointType::CONTINUOUS;
      out.lower = -M_PI;
      out.upper = M_PI;
      return out;
    }
    out.type = joint.type == urdf::Joint::PRISMATIC ? ArmJointType::PRISMATIC : ArmJointType::REVOLUTE;
    if (!joint.limits || !std::isfinite(joint.limits->lower) || !std::isfinite(joint.limits->upper) ||
        joint.limits->lower > joint.limits->upper)
      fail("joint '" + joint.name + "' needs finite limits with lower <= upper");
    out.lower = joint.limits->lower;
    out.upper = joint.limits->upper;
    return out;
  }

  /** FCL computes a shape's bounding box (aabb_local, aabb_radius) only when asked: done once here,
   * so that every user of the read-only shape has it. */
  static std::shared_ptr<const fcl::CollisionGeometryd> withLocalBox(std::shared_ptr<fcl::CollisionGeometryd> shape) {
    shape->computeLocalAABB();
    return shape;
  }

  std::shared_ptr<const fcl::CollisionGeometryd> shapeOf(const urdf::Geometry& geometry, const std::string& linkName) const {
    switch (geometry.type) {
      case urdf::Geometry::SPHERE: {
        const auto& sphere = static_cast<const urdf::Sphere&>(geometry);
        if (!(sphere.radius > 0.0)) fail("link '" + linkName + "' has a sphere of radius <= 0");
        return withLocalBox(std::make_shared<fcl::Sphered>(sphere.radius));
      }
      case urdf::Geometry::BOX: {
        const auto& box = static_cast<const urdf::Box&>(geometry);
        if (!(box.dim.x > 0.0 && box.dim.y > 0.0 && box.dim.z > 0.0)) fail("link '" + linkName + "' has a box with a side <= 0");
        return withLocalBox(std::make_shared<fcl::Boxd>(box.dim.x, box.dim.y, box.dim.z));
      }
      case urdf::Geometry::CYLINDER: {
        const auto& cylinder = static_cast<const urdf::Cylinder&>(geometry);
        if (!(cylinder.radius > 0.0 && cylinder.length > 0.0))
          fail("link '" + linkName + "' has a cylinder of radius or length <= 0");
        return withLocalBox(std::make_shared<fcl::Cylinderd>(cylinder.radius, cylinder.length));
      }
      case urdf::Geometry::MESH:
        return meshShape(static_cast<const urdf::Mesh&>(geometry), linkName);
    }
    fail("link '" + linkName + "' has a geometry of unknown type");
  }

  std::shared_ptr<const fcl::CollisionGeometryd> meshShape(const urdf::Mesh& mesh, const std::string& linkName) const {
    TriangleMesh triangles;
    if (const auto it = carried_.find(mesh.filename); it != carried_.end()) {
      triangles = it->second;
    } else if (baseDir_.empty()) {
      fail("link '" + linkName + "' names the mesh '" + mesh.filename +
           "', which did not come with the scene, and no mesh file may be read here");
    } else {
      try {
        triangles = loadMesh(meshPath(mesh.filename, baseDir_, "link '" + linkName + "'").string());
      } catch (const std::exception& e) {
        fail("link '" + linkName + "': " + e.what());
      }
    }
    if (triangles.triangles.empty()) fail("link '" + linkName + "': the mesh '" + mesh.filename + "' has no triangles");
    const Eigen::Vector3d scale(mesh.scale.x, mesh.scale.y, mesh.scale.z);
    for (auto& v : triangles.vertices) v = v.cwiseProduct(scale);
    return makeBvhModel(triangles);
  }

  const std::filesystem::path baseDir_;
  const std::string what_;
  const UrdfMeshes& carried_;
  std::vector<ArmLink> links_;
  std::vector<ArmJoint> joints_;
};

}  // namespace

ArmModel armFromUrdf(const std::string& xml, const std::filesystem::path& baseDir, const std::string& what,
                     const UrdfMeshes& carried) {
  const urdf::ModelInterfaceSharedPtr model = parsed(xml, what);
  Builder builder(baseDir, what, carried);
  builder.add(*model->getRoot(), nullptr, -1);
  return ArmModel(model->getName(), builder.links(), builder.joints());
}

std::vector<std::string> urdfMeshFiles(const std::string& xml, const std::string& what) {
  const urdf::ModelInterfaceSharedPtr model = parsed(xml, what);
  std::vector<std::string> files;
  for (const auto& [name, link] : model->links_)  // a std::map: the links in the byte order of their names
    for (const auto& collision : collisionsOf(*link))
      if (collision && collision->geometry && collision->geometry->type == urdf::Geometry::MESH) {
        const std::string& file = static_cast<const urdf::Mesh&>(*collision->geometry).filename;
        if (std::find(files.begin(), files.end(), file) == files.end()) files.push_back(file);
      }
  return files;
}

std::vector<TriangleMesh> readUrdfMeshes(const std::string& xml, const std::filesystem::path& baseDir,
                                         const std::string& what) {
  std::vector<TriangleMesh> meshes;
  for (const auto& file : urdfMeshFiles(xml, what)) {
    const std::filesystem::path path = meshPath(file, baseDir, "URDF " + what);
    try {
      meshes.push_back(loadMesh(path.string()));
    } catch (const std::exception& e) {
      throw std::invalid_argument("URDF " + what + ": mesh '" + file + "': " + e.what());
    }
  }
  return meshes;
}

}  // namespace rmpd
