#pragma once

#include <ompl/base/SpaceInformation.h>

#include <cstdint>

namespace rmpd {

/** cRMPD's cost of a mid-point candidate p of the segment (p_s, p_g), Section 3.2 of the paper:
 *
 *   f(p) = f_clr(p) + lambda * f_smt(p)
 *   f_clr(p) = -clearance(p)           (positive in collision, a workspace distance; constant time)
 *   f_smt(p) = d(p_s, p) + d(p, p_g) - d(p_s, p_g)   (in the state space's own distance)
 *
 * clearance() is the space information's StateValidityChecker's (CountingValidityChecker follows
 * OMPL's sign convention), so clearance queries are not collision checks. Counts its evaluations, for
 * profiles. Not thread safe; one per planner instance. */
class MidpointCost {
 public:
  MidpointCost(ompl::base::SpaceInformationPtr si, double lambda);

  double operator()(const ompl::base::State* ps, const ompl::base::State* p, const ompl::base::State* pg) const;
  /** f(p), and f_clr(p) in `clearance` (positive in collision). */
  double evaluate(const ompl::base::State* ps, const ompl::base::State* p, const ompl::base::State* pg,
                  double& clearance) const;
  /** f(p), exactly as evaluate() computes it; or, when f(p) is above `ceiling`, perhaps only a lower
   * bound of it that is above `ceiling`, with `exact` false, found without reading all of f_clr when
   * the checker's scene can stop early (Scene::signedClearanceUpTo). A candidate that cannot be the
   * cheapest costs only what it takes to show it. */
  double evaluateUpTo(const ompl::base::State* ps, const ompl::base::State* p, const ompl::base::State* pg,
                      double ceiling, bool& exact) const;
  double clearanceCost(const ompl::base::State* p) const;
  double smoothnessCost(const ompl::base::State* ps, const ompl::base::State* p, const ompl::base::State* pg) const;

  double lambda() const { return lambda_; }
  void setLambda(double lambda) { lambda_ = lambda; }
  std::uint64_t evaluations() const { return evaluations_; }
  /** Of those, the evaluateUpTo() calls that stopped at a lower bound above their ceiling. */
  std::uint64_t evaluationsAboveCeiling() const { return aboveCeiling_; }
  void resetEvaluations() {
    evaluations_ = 0;
    aboveCeiling_ = 0;
  }

 private:
  ompl::base::SpaceInformationPtr si_;
  double lambda_;
  mutable std::uint64_t evaluations_ = 0;
  mutable std::uint64_t aboveCeiling_ = 0;
};

}  // namespace rmpd
