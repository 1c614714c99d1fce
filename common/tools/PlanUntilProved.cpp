#include "common/tools/PlanUntilProved.h"

#include <stdexcept>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace rmpd {

ProvedPlan planUntilProved(ob::Planner& planner, ob::ProblemDefinition& pdef,
                           const ob::PlannerTerminationCondition& planPtc, const RawPathProcessing& process) {
  ProvedPlan plan;
  for (;;) {
    plan.status = planner.solve(planPtc);
    if (plan.status != ob::PlannerStatus::EXACT_SOLUTION || !pdef.hasExactSolution()) return plan;
    const auto solution = std::dynamic_pointer_cast<og::PathGeometric>(pdef.getSolutionPath());
    if (!solution)
      throw std::runtime_error("planner '" + planner.getName() + "' returned a path that is not geometric");
    plan.processed = process(*solution);
    if (plan.processed->valid || plan.processed->stage != PathPostProcessor::kUnprovedStage || planPtc())
      return plan;
    ++plan.replans;
    // From scratch: the trees hold the unproved path's motions, which the planner would find again.
    pdef.clearSolutionPaths();
    planner.clear();
  }
}

}  // namespace rmpd
