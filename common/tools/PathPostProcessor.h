#pragma once

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>

#include <string>

namespace rmpd {

/** The paper's post-processing, identical for every planner: OMPL's PathSimplifier shortcutting,
 * then B-spline smoothing. Each stage's result is re-checked at the planning resolution (every state
 * and every motion); when a stage breaks validity, the last valid stage is kept. So the returned path
 * is never in collision when the input was valid. */
class PathPostProcessor {
 public:
  struct Result {
    ompl::geometric::PathGeometric path;
    std::string stage;  ///< "raw", "shortcut" or "smoothed": the last stage that stayed valid
  };

  explicit PathPostProcessor(ompl::base::SpaceInformationPtr si);

  /** Stops early (keeping the last valid stage) when `ptc` fires. */
  Result process(const ompl::geometric::PathGeometric& raw, const ompl::base::PlannerTerminationCondition& ptc) const;

 private:
  ompl::base::SpaceInformationPtr si_;
};

}  // namespace rmpd
