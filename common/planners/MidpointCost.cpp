#include "common/planners/MidpointCost.h"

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

double MidpointCost::evaluate(const ompl::base::State* ps, const ompl::base::State* p, const ompl::base::State* pg,
                              double& clearance) const {
  clearance = clearanceCost(p);
  return clearance + lambda_ * smoothnessCost(ps, p, pg);
}

}  // namespace rmpd
