#pragma once

#include <ompl/base/StateValidityChecker.h>

#include <atomic>
#include <cstdint>
#include <memory>

#include "common/core/Scene.h"

namespace rmpd {

/** The one validity checker of every planner: bounds first, then the scene's collision check, and a
 * count of every check (those inside motion checks included), which is the benchmark's #CC.
 *
 * clearance() follows OMPL's convention (distance to the nearest invalid state, negative inside an
 * obstacle), so cRMPD's f_clr is -clearance(). Clearance queries are not counted as collision checks.
 *
 * Thread safe; but give each planner instance its own checker (Problem::makeSpaceInformation() does)
 * so that counts stay per instance. */
class CountingValidityChecker : public ompl::base::StateValidityChecker {
 public:
  /** `margin` > 0 pads the robot: a state is valid only when the robot keeps more than `margin` from
   * the obstacles (the scene's ClearanceOracle decides; throws std::invalid_argument when the scene
   * has none, or the margin is negative or not finite). */
  CountingValidityChecker(ompl::base::SpaceInformation* si, std::shared_ptr<const Scene> scene, double margin = 0.0);

  bool isValid(const ompl::base::State* state) const override;
  double clearance(const ompl::base::State* state) const override;

  const std::shared_ptr<const Scene>& scene() const { return scene_; }
  /// The clearance every valid state keeps (0: touching is the limit).
  double margin() const { return margin_; }

  std::uint64_t collisionChecks() const { return checks_.load(std::memory_order_relaxed); }
  /** Counts a check made elsewhere (a distance query of ContinuousMotionValidator), so that #CC
   * covers every question asked of the scene. */
  void countCheck() const { checks_.fetch_add(1, std::memory_order_relaxed); }
  void resetCollisionChecks() { checks_.store(0, std::memory_order_relaxed); }

 private:
  std::shared_ptr<const Scene> scene_;
  double margin_;
  mutable std::atomic<std::uint64_t> checks_{0};
};

/** The collision checks counted on `si` so far; 0 when its checker is not a CountingValidityChecker. */
std::uint64_t collisionChecks(const ompl::base::SpaceInformation& si);

}  // namespace rmpd
