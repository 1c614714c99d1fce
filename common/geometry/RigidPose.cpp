#include "common/geometry/RigidPose.h"

#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include <stdexcept>

namespace rmpd {

Eigen::Isometry3d poseFromState(SpaceKind space, const ompl::base::State* state) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  switch (space) {
    case SpaceKind::SE2: {
      const auto* s = state->as<ompl::base::SE2StateSpace::StateType>();
      pose.translation() = Eigen::Vector3d(s->getX(), s->getY(), 0.0);
      pose.linear() = Eigen::AngleAxisd(s->getYaw(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
      return pose;
    }
    case SpaceKind::SE3: {
      const auto* s = state->as<ompl::base::SE3StateSpace::StateType>();
      const auto& r = s->rotation();
      pose.translation() = Eigen::Vector3d(s->getX(), s->getY(), s->getZ());
      // OMPL keeps unit quaternions; normalising again costs little and guards against drift.
      pose.linear() = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
      return pose;
    }
    case SpaceKind::R2:
      break;
  }
  throw std::invalid_argument("poseFromState: a point robot (R2) has no rigid pose");
}

}  // namespace rmpd
