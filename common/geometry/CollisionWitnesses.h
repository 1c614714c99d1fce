#pragma once

#include <array>
#include <cstddef>

#include "common/geometry/FclModel.h"

namespace rmpd {

/** The last few pairs of triangles (robot, environment) that FCL found crossing, tried first at the
 * next pose: a pair that still crosses proves the collision with one triangle test instead of a BVH
 * traversal. A planner's consecutive colliding poses (a blocked motion's states, the candidates of
 * one mid-point search) mostly press the same part of the robot into the same wall (how often, in
 * docs/certified-motions.md).
 *
 * The test is FCL's own (Intersect::intersect_Triangle, with the relative transform computed as its
 * traversal computes it), so a pair that crosses here is one FCL's traversal would test and find
 * crossing. Plain data, one per thread and scene (see MeshScene). */
class CollisionWitnesses {
 public:
  static constexpr std::size_t kCapacity = 8;

  /** Whether one of the pairs crosses with the environment at `robotPose` (the environment at the
   * identity); the one found moves to the front. Pairs out of range of the models are skipped. */
  bool anyCrosses(const BvhModel& robot, const BvhModel& environment, const fcl::Transform3d& robotPose);

  /** Puts the pair at the front, dropping the oldest when full. */
  void remember(int robotTriangle, int environmentTriangle);

  std::size_t size() const { return size_; }

 private:
  struct Pair {
    int robot = 0;
    int environment = 0;
  };
  std::array<Pair, kCapacity> pairs_{};  ///< the most recent first
  std::size_t size_ = 0;
};

}  // namespace rmpd
