#include "common/planners/MidpointCost.h"

#include <cmath>
#include <limits>

#include "common/core/CountingValidityChecker.h"

namespace rmpd {

MidpointCost::MidpointCost(ompl::base::SpaceInformationPtr si, double lambda) : si_(std::move(si)), lambda_(lambda) {}

double MidpointCost::clearanceCost(const ompl::base::State* p) const {
  ++evaluations_;
  return -si_->getStateValidityChecker()->clearance(p);
}

double MidpointCost::smoothnessCost(const ompl::base::State* ps, const ompl::base::State* p,
                                    const ompl::base::State* pg) const {
  return si_->distance(ps, p) + si_->distance(p, pg) - si_->distance(ps, pg);
}

double MidpointCost::operator()(const ompl::base::State* ps, const ompl::base::State* p,
                                const ompl::base::State* pg) const {
  double clearance = 0.0;
  return evaluate(ps, p, pg, clearance);
}

double MidpointCost::evaluateUpTo(const ompl::base::State* ps, const ompl::base::State* p,
                                  const ompl::base::State* pg, double ceiling, bool& exact) const {
  exact = true;
  const auto* checker = dynamic_cast<const CountingValidityChecker*>(si_->getStateValidityChecker().get());
  if (checker == nullptr || !(ceiling < std::numeric_limits<double>::infinity())) {
    double clearance = 0.0;
    return evaluate(ps, p, pg, clearance);
  }
  ++evaluations_;
  const double smoothness = lambda_ * smoothnessCost(ps, p, pg);
  // The scene may stop once f_clr is past its ceiling. A slack of a few ulps covers the rounding of
  // the subtraction and of the final sum, so that a cut candidate's cost is surely above `ceiling`.
  const double slack =
      8.0 * std::numeric_limits<double>::epsilon() * (std::abs(ceiling) + std::abs(smoothness));
  const double clearanceCeiling = ceiling - smoothness + slack;
  const double clearance = checker->scene()->signedClearanceUpTo(p, clearanceCeiling);
  if (clearance > clearanceCeiling) {
    exact = false;
    ++aboveCeiling_;
  }
  return clearance + smoothness;
}

double MidpointCost::evaluate(const ompl::base::State* ps, const ompl::base::State* p,
                              const ompl::base::State* pg, double& clearance) const {
  clearance = clearanceCost(p);
  return clearance + lambda_ * smoothnessCost(ps, p, pg);
}

}  // namespace rmpd
