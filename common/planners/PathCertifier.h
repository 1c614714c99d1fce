#pragma once

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include <cstddef>
#include <memory>
#include <optional>

namespace rmpd {

class CostAwareFreeStateSampler;
class LocalGaussianSampler;
class MidpointDisplacement;

/** Proves every motion of a path free, and replaces each motion that cannot be proved by a cRMPD
 * detour (MidpointDisplacement with crmpd-rrt's cost-aware mid-point search and backtracking) planned
 * under the same proof, so that the detour's motions are proved as they are made. When no detour
 * connects the motion's own ends, the detour spans 1, 2, 4, ... more motions on either side, up to
 * the whole path: a path vertex that hugs a wall can leave no room for a detour next to it. When no
 * widening connects, the detours are drawn again, for a few rounds: their displacements are random.
 * This is what makes a path that was checked at sample points (every planner's, at the problem's
 * resolution) one whose every motion is proved free: a motion that grazes an obstacle between two
 * samples is usually a small detour away from a free one.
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

  enum class Outcome {
    PROVED,    ///< every motion of the path is now valid, repaired in place where needed
    INVALID,   ///< a motion that could not be proved also failed `planning`: not the caller's to repair
    UNPROVED,  ///< a motion could be neither proved nor repaired
    STOPPED    ///< `ptc` fired first
  };

  /** Checks every motion through the SpaceInformation's validator and repairs those that fail; except
   * PROVED, `path` is left as it was. The path's states must be valid (the caller has checked them).
   * `planning`, when given, is asked only about a motion that failed: one it rejects too was never a
   * valid motion of the planner's path, and is reported INVALID rather than planned around (so the
   * valid motions pay for one check, not two). */
  Outcome certify(ompl::geometric::PathGeometric& path, const ompl::base::PlannerTerminationCondition& ptc,
                  const ompl::base::MotionValidator* planning = nullptr);

  /// Motions replaced by detours in the last certify().
  unsigned repairs() const { return repairs_; }
  /// Rounds of detours the last certify() drew, over all its repairs: repairs() when each first round
  /// connected.
  unsigned detourRounds() const { return detourRounds_; }

 private:
  /** One round of detours around motion `blocked` - 1 -> `blocked` of `path`, the last state of
   * `certified` being path state `blocked` - 1: widening until one connects, when `certified` ends
   * with it and the path state it rejoined is returned; nothing when none did (or `ptc` fired). */
  std::optional<std::size_t> detourAround(ompl::geometric::PathGeometric& certified,
                                          const ompl::geometric::PathGeometric& path, std::size_t blocked,
                                          const ompl::base::PlannerTerminationCondition& ptc);

  ompl::base::SpaceInformationPtr si_;
  std::unique_ptr<LocalGaussianSampler> gaussian_;
  std::unique_ptr<CostAwareFreeStateSampler> sampler_;
  std::unique_ptr<MidpointDisplacement> detour_;
  unsigned repairs_ = 0;
  unsigned detourRounds_ = 0;
};

}  // namespace rmpd
