#pragma once

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>

#include <memory>

namespace rmpd {

class ContinuousMotionValidator;

/** The motion validator that proves motions free on `si`'s scene, with the clearance margin of
 * `si`'s CountingValidityChecker: a ContinuousMotionValidator when the scene has a ClearanceOracle,
 * the scene's own validator when that is exact (ExactMotionValidator, e.g. cell traversal on a
 * bitmap), else nullptr (a scene that can only be sampled). The proof is screened by `si`'s motion
 * validator as installed at the call (planning's discrete check): call it with that one installed. */
ompl::base::MotionValidatorPtr makeCertifyingMotionValidator(ompl::base::SpaceInformation* si);

/** Installs makeCertifyingMotionValidator() on `si` while in scope, and the original validator
 * again after; where there is none (or it is the installed one), the installed one stays. With
 * `remember`, whichever validator decides sits behind a MemoizedMotionValidator, so a motion
 * checked twice in the scope costs once (post-processing's operators and their re-checks ask about
 * the same motions): the one cache of motion outcomes a post-processing has.
 *
 * Why a scope and not the planning validator: planning asks about many motions that fail, and a
 * discrete check at the planning resolution finds most of them blocked sooner; only what is
 * reported needs the proof. Not for a SpaceInformation another thread plans on at the same time. */
class ScopedCertifiedMotions {
 public:
  explicit ScopedCertifiedMotions(const ompl::base::SpaceInformationPtr& si, bool remember = false);
  ~ScopedCertifiedMotions();
  ScopedCertifiedMotions(const ScopedCertifiedMotions&) = delete;
  ScopedCertifiedMotions& operator=(const ScopedCertifiedMotions&) = delete;

  /// Whether motions are proved in this scope (false: the scene can only be sampled).
  bool certifying() const { return certifying_; }
  /** The validator that was installed before, when this scope replaced it (the planning validator,
   * whose discrete check a planner's path has passed); nullptr when nothing was replaced. */
  const ompl::base::MotionValidatorPtr& replaced() const { return replaced_; }
  /** Whether a piece of a motion valid in this scope is valid too (isPieceOf): true under the
   * ContinuousMotionValidator, whose proof keeps a reserve of slack along every valid motion. */
  bool piecesOfValidMotionsAreValid() const { return piecesAreValid_; }

  /** From now on, rejects a new motion that the proof finds passing within 0.5 % of the robot's
   * radius (the oracle's length scale) of the obstacles, beyond the margin
   * (ContinuousMotionValidator::setGrazingSlack); motions already valid stay valid. For the motions
   * post-processing's operators make, once the planner's own are proved: see CertifiedMotions.cpp.
   * Nothing changes where motions are not proved by distance (bitmaps, sampled scenes). */
  void rejectGrazingMotions();

  /** From now on, once `ptc` fires, rejects every motion not yet proved instead of proving it
   * (ContinuousMotionValidator::setStopCondition); motions already valid stay valid. So that a
   * post-processing ends at its budget: a proof of a grazing motion can take seconds. */
  void stopProvingWhen(const ompl::base::PlannerTerminationCondition& ptc);

 private:
  ompl::base::SpaceInformationPtr si_;
  ompl::base::MotionValidatorPtr original_;  // restored at the end of the scope
  ompl::base::MotionValidatorPtr replaced_;  // original_, when the proof replaced it
  std::shared_ptr<ContinuousMotionValidator> continuous_;  // the proof, when it is by distance
  bool certifying_ = false;
  bool piecesAreValid_ = false;
};

}  // namespace rmpd
