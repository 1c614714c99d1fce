#include "common/geometry/CollisionWitnesses.h"

#include <fcl/math/geometry.h>
#include <fcl/narrowphase/detail/traversal/collision/intersect.h>

#include <algorithm>

namespace rmpd {

bool CollisionWitnesses::anyCrosses(const BvhModel& robot, const BvhModel& environment,
                                    const fcl::Transform3d& robotPose) {
  if (size_ == 0) return false;
  // What FCL's oriented traversal tests leaves with: the environment's frame in the robot's.
  fcl::Matrix3d r;
  fcl::Vector3d t;
  fcl::relativeTransform(robotPose, fcl::Transform3d::Identity(), r, t);
  for (std::size_t k = 0; k < size_; ++k) {
    const Pair pair = pairs_[k];
    if (pair.robot < 0 || pair.robot >= robot.num_tris || pair.environment < 0 ||
        pair.environment >= environment.num_tris)
      continue;
    const fcl::Triangle& a = robot.tri_indices[pair.robot];
    const fcl::Triangle& b = environment.tri_indices[pair.environment];
    if (!fcl::detail::Intersect<double>::intersect_Triangle(
            robot.vertices[a[0]], robot.vertices[a[1]], robot.vertices[a[2]], environment.vertices[b[0]],
            environment.vertices[b[1]], environment.vertices[b[2]], r, t))
      continue;
    std::rotate(pairs_.begin(), pairs_.begin() + static_cast<std::ptrdiff_t>(k),
                pairs_.begin() + static_cast<std::ptrdiff_t>(k) + 1);
    return true;
  }
  return false;
}

void CollisionWitnesses::remember(int robotTriangle, int environmentTriangle) {
  size_ = std::min(size_ + 1, kCapacity);
  std::rotate(pairs_.begin(), pairs_.begin() + static_cast<std::ptrdiff_t>(size_) - 1,
              pairs_.begin() + static_cast<std::ptrdiff_t>(size_));
  pairs_[0] = {robotTriangle, environmentTriangle};
}

}  // namespace rmpd
