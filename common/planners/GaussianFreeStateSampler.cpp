#include "common/planners/GaussianFreeStateSampler.h"

namespace rmpd {

GaussianFreeStateSampler::GaussianFreeStateSampler(ompl::base::SpaceInformationPtr si, LocalGaussianSampler& gaussian,
                                                   Settings settings)
    : si_(std::move(si)), gaussian_(gaussian), settings_(settings) {}

CandidateValidity GaussianFreeStateSampler::displace(const ompl::base::State* ps, const ompl::base::State* pm,
                                                     const ompl::base::State* pg, ompl::base::State* out,
                                                     const ompl::base::PlannerTerminationCondition& ptc) {
  const double length = si_->distance(ps, pg);
  const double sigma = settings_.sigmaFraction * length;
  const double rotationSigma = settings_.rotationSigma ? settings_.rotationSigma(length) : -1.0;
  si_->copyState(out, pm);
  for (unsigned attempt = 0; attempt < settings_.maxAttempts; ++attempt) {
    if (ptc()) break;
    gaussian_.sample(out, pm, sigma, rotationSigma);
    if (si_->isValid(out)) return CandidateValidity::VALID;
  }
  return CandidateValidity::INVALID;
}

}  // namespace rmpd
