#pragma once

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>

#include <cstdint>
#include <string>

namespace rmpd {

/** The paper's post-processing, identical for every planner: OMPL's PathSimplifier shortcutting,
 * then B-spline smoothing. Every operator's result, and every smoothing step's, is re-checked at once
 * and undone when it breaks validity (a PathValidityLedger checks only the states and motions it
 * made); a smoothing step that breaks it ends the smoothing, keeping the steps before it. So the
 * returned path is never worse than the input: each of its
 * motions is either one of the input's, kept verbatim, or checked as described next.
 *
 * The operators and the re-checks run with motion checks `refinement` times finer than planning,
 * through a RefinedMotionValidator (a motion must pass at the planning resolution first, so a failing
 * tentative shortcut costs no more than at the planning resolution; only the motions that pass pay
 * for the finer states) behind a MemoizedMotionValidator (a motion an operator accepted costs nothing
 * to re-check). Why finer at all: shortcuts hug obstacle corners and at the planning resolution alone
 * many of them clip a corner between two samples (see the .cpp); at 4x an independent re-check at
 * other sample points still found a grazing contact on wallhole, 10x matches crmpd-rrt's own
 * certification. On bitmaps the motion validator is exact and nothing is refined.
 *
 * process() installs its validators on the SpaceInformation while it runs and restores the original
 * after: do not plan on the same SpaceInformation concurrently (the parallel runner gives each
 * instance its own). */
class PathPostProcessor {
 public:
  struct Result {
    ompl::geometric::PathGeometric path;
    std::string stage;   ///< "raw", "shortcut" or "smoothed": the last stage that changed the path
                         ///< and stayed valid ("smoothed": at least one smoothing step kept);
                         ///< "invalid" when the input itself failed the check
                         ///< (path is the input)
    bool valid = false;  ///< false only when the input was invalid
  };

  static constexpr unsigned kDefaultRefinement = 10;

  /** `seed` seeds the simplifier's own RNG (shortcutting picks random points), so that the same raw
   * path always gives the same result; OMPL would seed it from its process-wide generator.
   * `refinement` >= 1, see above. */
  explicit PathPostProcessor(ompl::base::SpaceInformationPtr si, std::uint64_t seed = 0,
                             unsigned refinement = kDefaultRefinement);

  /** Stops early (keeping the last valid stage) when `ptc` fires. */
  Result process(const ompl::geometric::PathGeometric& raw,
                 const ompl::base::PlannerTerminationCondition& ptc) const;

  /** The check at the planning resolution: OMPL's PathGeometric::check() plus every state's bounds
   * and validity and every consecutive motion through the SpaceInformation's motion validator. An
   * empty path is invalid. Collision checks count on the SpaceInformation's checker. */
  bool isValid(const ompl::geometric::PathGeometric& path) const;

 private:
  ompl::base::SpaceInformationPtr si_;
  std::uint64_t seed_;
  unsigned refinement_;
};

}  // namespace rmpd
