#include "common/geometry/RigidPose.h"

#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include <algorithm>
#include <cmath>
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
    case SpaceKind::JOINTS:
      break;
  }
  throw std::invalid_argument("poseFromState: a point robot (R2) or an arm (joints) has no rigid pose");
}

double rigidSweepBound(SpaceKind space, const ompl::base::State* from, const ompl::base::State* to,
                       double radius) {
  double translation = 0.0;
  double angle = 0.0;
  switch (space) {
    case SpaceKind::SE2: {
      const auto* a = from->as<ompl::base::SE2StateSpace::StateType>();
      const auto* b = to->as<ompl::base::SE2StateSpace::StateType>();
      translation = std::hypot(b->getX() - a->getX(), b->getY() - a->getY());
      angle = std::abs(std::remainder(b->getYaw() - a->getYaw(), 2.0 * M_PI));
      break;
    }
    case SpaceKind::SE3: {
      const auto* a = from->as<ompl::base::SE3StateSpace::StateType>();
      const auto* b = to->as<ompl::base::SE3StateSpace::StateType>();
      translation = std::sqrt(std::pow(b->getX() - a->getX(), 2) + std::pow(b->getY() - a->getY(), 2) +
                              std::pow(b->getZ() - a->getZ(), 2));
      const auto& qa = a->rotation();
      const auto& qb = b->rotation();
      const double dot = std::abs(qa.x * qb.x + qa.y * qb.y + qa.z * qb.z + qa.w * qb.w);
      angle = 2.0 * std::acos(std::min(1.0, dot));
      break;
    }
    case SpaceKind::R2:
    case SpaceKind::JOINTS:
      throw std::invalid_argument("rigidSweepBound: a point robot (R2) or an arm (joints) has no rigid pose");
  }
  // The relative error of the arithmetic above is far below 1e-9; the absolute term covers a motion
  // of length 0 whose states differ in the last bits.
  return (translation + radius * angle) * (1.0 + 1e-9) + 1e-12 * (1.0 + radius);
}

}  // namespace rmpd
