#pragma once

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>

#include <cstdint>
#include <functional>
#include <string>

namespace rmpd {

class ScopedCertifiedMotions;

/** The paper's post-processing, identical for every planner: the raw path's motions proved free,
 * then OMPL's PathSimplifier shortcutting (with the path's ends reconnected: EndpointShortcutter, and
 * its corners moved next to the obstacles' near side: CornerRelaxer), then B-spline smoothing.
 *
 * Every motion the returned path has is proved free where the scene allows it (ScopedCertifiedMotions:
 * on mesh scenes the robot keeps a distance from the obstacles along all of the motion; on bitmaps the
 * cell traversal is exact), not merely checked at sample points, which miss a corner clipped between
 * two of them. First the raw path: a motion that cannot be proved is replaced by a detour
 * (PathCertifier). Then each operator's result, and each smoothing step's, is re-checked at once and
 * undone when it breaks validity (a PathValidityLedger checks only the states and motions it made);
 * a smoothing step that breaks it ends the smoothing, keeping the steps before it. So the returned
 * path is never worse than the certified input. A MemoizedMotionValidator behind the proof makes a
 * motion an operator accepted free to re-check.
 *
 * The methods install their validators on the SpaceInformation while they run and restore the
 * original after: do not plan on the same SpaceInformation concurrently (the parallel runner gives
 * each instance its own). */
class PathPostProcessor {
 public:
  struct Result {
    ompl::geometric::PathGeometric path;
    /// "raw", "shortcut" or "smoothed": the last stage that changed the path and stayed valid
    /// ("smoothed": at least one smoothing step kept; "raw" includes repairs; improve(): "proved" when
    /// nothing changed its input). When not valid (path is the input): "invalid" when the input failed
    /// the check at the planning resolution (it is not repaired: post-processing is not planning),
    /// "unproved" when one of its motions passed that check but could be neither proved free nor
    /// repaired, "stopped" when the termination condition fired before the input was proved.
    std::string stage;
    std::string message;   ///< when not valid: what is wrong with the input, in words
    bool valid = false;    ///< the path is usable: checked, and proved where the scene allows
    bool proved = false;   ///< every motion proved free (false on scenes that can only be sampled)
    unsigned repairs = 0;  ///< raw motions replaced by detours
    /// Rounds of detours drawn for them (PathCertifier::detourRounds()), those of a path left unproved too
    unsigned detourRounds = 0;
  };

  /// The names of the stages that leave a valid path, as Result::stage and the StageObserver give them.
  static constexpr const char* kProvedStage = "proved";
  static constexpr const char* kShortcutStage = "shortcut";
  static constexpr const char* kSmoothedStage = "smoothed";
  /// ... and those of a path that is not valid.
  static constexpr const char* kInvalidStage = "invalid";
  static constexpr const char* kUnprovedStage = "unproved";
  static constexpr const char* kStoppedStage = "stopped";

  /** `seed` seeds the simplifier's own RNG (shortcutting picks random points), so that the same raw
   * path always gives the same result; OMPL would seed it from its process-wide generator. */
  explicit PathPostProcessor(ompl::base::SpaceInformationPtr si, std::uint64_t seed = 0);

  /** Called after each stage that leaves a valid path ("proved", then "shortcut" and "smoothed" when
   * they changed it), with that path: every motion of it proved where the scene allows. */
  using StageObserver = std::function<void(const std::string& stage, const ompl::geometric::PathGeometric& path)>;

  /** Proves the raw path, then shortcuts and smooths it. The proof is not optional: when `ptc` fires
   * before it is complete the result is not valid. Once it is, `ptc` stops the improvement early,
   * keeping the last valid stage. Every motion not yet proved when `ptc` fires is rejected unproved,
   * so a proof or an operator under way ends within a motion's screen of it. */
  Result process(const ompl::geometric::PathGeometric& raw, const ompl::base::PlannerTerminationCondition& ptc,
                 const StageObserver& onStage = {}) const;

  /** The rest of process() alone, for a path every motion of which is proved free already under this
   * SpaceInformation's scene and clearance margin (one that process() returned, on this
   * SpaceInformation or another of the same problem): shortcut and smoothed from it, with `ptc` and
   * `onStage` as in process() ("proved" is not reported again). The result is valid, of stage "proved"
   * when nothing changed the path. Throws std::invalid_argument on an empty path or one of another
   * SpaceInformation. */
  Result improve(const ompl::geometric::PathGeometric& proved,
                 const ompl::base::PlannerTerminationCondition& ptc, const StageObserver& onStage = {}) const;

  /** The first stage of process() alone: the raw path checked, proved and repaired where needed;
   * `ptc` as in process(). */
  Result certify(const ompl::geometric::PathGeometric& raw, const ompl::base::PlannerTerminationCondition& ptc) const;

  /** The check at the planning resolution: OMPL's PathGeometric::check() plus every state's bounds
   * and validity and every consecutive motion through the SpaceInformation's motion validator. An
   * empty path is invalid. Collision checks count on the SpaceInformation's checker. */
  bool isValid(const ompl::geometric::PathGeometric& path) const;

 private:
  /** Checks `raw` at the planning resolution and proves it, under the caller's `proof`. */
  Result certifyInScope(const ompl::geometric::PathGeometric& raw, const ScopedCertifiedMotions& proof,
                        const ompl::base::PlannerTerminationCondition& ptc) const;

  /** Shortcuts, then smooths the valid `result`'s path, under the caller's `proof`. */
  Result improveInScope(Result result, ScopedCertifiedMotions& proof,
                        const ompl::base::PlannerTerminationCondition& ptc,
                        const StageObserver& onStage) const;

  ompl::base::SpaceInformationPtr si_;
  std::uint64_t seed_;
};

}  // namespace rmpd
