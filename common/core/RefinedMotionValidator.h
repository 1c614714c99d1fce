#pragma once

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>

namespace rmpd {

/** Checks a motion with the problem's own validator first and, only when that passes, also the
 * states between the ones it checked, at `factor` times its resolution.
 *
 * Why two levels: a blocked motion then fails as fast as at the planning resolution, and only the
 * motions that pass pay `factor` times; post-processing tries many shortcuts that fail, so refining
 * every check (OMPL's valid-segment-count factor) multiplied its cost by `factor` and overran request
 * budgets on large meshes. Thread safe as the base validator is. */
class RefinedMotionValidator : public ompl::base::MotionValidator {
 public:
  RefinedMotionValidator(ompl::base::SpaceInformation* si, ompl::base::MotionValidatorPtr base, unsigned factor);

  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& lastValid) const override;

  const ompl::base::MotionValidatorPtr& base() const { return base_; }

 private:
  /** The states k/(n*factor) that the base validator skipped, in order; false at the first invalid
   * one, whose predecessor's fraction goes to `lastValidFraction`. */
  bool checkBetween(const ompl::base::State* s1, const ompl::base::State* s2, double* lastValidFraction) const;

  ompl::base::MotionValidatorPtr base_;
  unsigned factor_;
};

/** Installs a RefinedMotionValidator on `si` while in scope, and the original validator again
 * after; nothing when the factor is 1 or the validator is exact (ExactMotionValidator). With
 * `remember`, the refined validator sits behind a MemoizedMotionValidator, so a motion checked twice
 * in the scope costs once. Not for a SpaceInformation another thread plans on at the same time. */
class ScopedMotionRefinement {
 public:
  ScopedMotionRefinement(const ompl::base::SpaceInformationPtr& si, unsigned factor, bool remember = false);
  ~ScopedMotionRefinement();
  ScopedMotionRefinement(const ScopedMotionRefinement&) = delete;
  ScopedMotionRefinement& operator=(const ScopedMotionRefinement&) = delete;

 private:
  ompl::base::SpaceInformationPtr si_;
  ompl::base::MotionValidatorPtr original_;
};

}  // namespace rmpd
