#pragma once

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include <memory>

namespace rmpd {

class CostAwareFreeStateSampler;
class LocalGaussianSampler;
class MidpointDisplacement;

/** Proves every motion of a path free, and replaces each motion that cannot be proved by a cRMPD
 * detour (MidpointDisplacement with crmpd-rrt's cost-aware mid-point search and backtracking) planned
 * under the same proof, so that the detour's motions are proved as they are made. When no detour
 * connects the motion's own ends, the detour spans 1, 2, 4, ... more motions on either side, up to
 * the whole path: a path vertex that hugs a wall can leave no room for a detour next to it. This is what makes a path that was checked at sample points
 * (every planner's, at the problem's resolution) one whose every motion is proved free: a motion
 * that grazes an obstacle between two samples is usually a small detour away from a free one.
 *
 * Call it with the proving validator installed (ScopedCertifiedMotions); it checks motions through
 * the SpaceInformation's motion validator and knows nothing of how they are proved. Not thread safe;
 * one per post-processing. */
class PathCertifier {
 public:
  explicit PathCertifier(ompl::base::SpaceInformationPtr si);
  ~PathCertifier();
  PathCertifier(const PathCertifier&) = delete;
  PathCertifier& operator=(const PathCertifier&) = delete;

  /** True when every motion of `path` is now valid (repaired in place where needed); false when a
   * motion could be neither proved nor repaired, or `ptc` fired: `path` is then left as it was. The
   * path's states must be valid (the caller has checked them). */
  bool certify(ompl::geometric::PathGeometric& path, const ompl::base::PlannerTerminationCondition& ptc);

  /// Motions replaced by detours in the last certify().
  unsigned repairs() const { return repairs_; }

 private:
  ompl::base::SpaceInformationPtr si_;
  std::unique_ptr<LocalGaussianSampler> gaussian_;
  std::unique_ptr<CostAwareFreeStateSampler> sampler_;
  std::unique_ptr<MidpointDisplacement> detour_;
  unsigned repairs_ = 0;
};

}  // namespace rmpd
