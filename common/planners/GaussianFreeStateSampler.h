#pragma once

#include <ompl/base/SpaceInformation.h>

#include <functional>

#include "common/planners/LocalGaussianSampler.h"
#include "common/planners/MidpointSampler.h"

namespace rmpd {

/** RMPD's GaussianFreeStateSampler(p_m, sigma) (Algorithm 1, line 7): Gaussian samples around the
 * mid-point with sigma = sigmaFraction * d(p_s, p_g) until one is valid; after maxAttempts failures it
 * returns the last failed candidate, which makes the next recursion level fail (the paper, Section
 * 3.1). The paper gives no attempt count; 100 is our default (see Rmpd). */
class GaussianFreeStateSampler : public MidpointSampler {
 public:
  struct Settings {
    double sigmaFraction = 1.0 / 6.0;
    unsigned maxAttempts = 100;
    /// sigma_r for a segment of length d; empty: OMPL's sampleGaussian on the whole state (the paper's)
    std::function<double(double)> rotationSigma;
  };

  GaussianFreeStateSampler(ompl::base::SpaceInformationPtr si, LocalGaussianSampler& gaussian, Settings settings);

  CandidateValidity displace(const ompl::base::State* ps, const ompl::base::State* pm, const ompl::base::State* pg,
                             ompl::base::State* out, const ompl::base::PlannerTerminationCondition& ptc) override;

 private:
  ompl::base::SpaceInformationPtr si_;
  LocalGaussianSampler& gaussian_;
  Settings settings_;
};

}  // namespace rmpd
