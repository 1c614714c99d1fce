#pragma once

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>

namespace rmpd {

/** Gaussian samples around a state, drawn with the space information's own (seeded) state sampler.
 *
 * Two modes, chosen per call:
 *  - rotationSigma < 0, the paper's: OMPL's sampleGaussian(mean, sigma) on the whole state. On a
 *    compound space OMPL hands every component the same sigma, so on SE(3) a sigma in workspace units
 *    also lands on the rotation, and OMPL's SO(3) sampler turns any sigma above about 1 rad into a
 *    uniformly random orientation: for a long segment the sampled orientation is random.
 *  - rotationSigma >= 0, rotation-aware: real-vector components get `sigma`, rotation components
 *    (SO(2), SO(3)) get `rotationSigma` (radians). Done by drawing two samples with the same sampler
 *    and combining their components, so the draws stay a function of the problem's seed.
 *
 * Samples are clamped into the bounds (OMPL's real-vector sampler does that). Not thread safe. */
class LocalGaussianSampler {
 public:
  explicit LocalGaussianSampler(ompl::base::SpaceInformationPtr si);
  ~LocalGaussianSampler();
  LocalGaussianSampler(const LocalGaussianSampler&) = delete;
  LocalGaussianSampler& operator=(const LocalGaussianSampler&) = delete;

  void sample(ompl::base::State* out, const ompl::base::State* mean, double sigma, double rotationSigma = -1.0);

  void sampleUniform(ompl::base::State* out) { sampler_->sampleUniform(out); }

  /** True when the space has rotation components (SO(2)/SO(3)), i.e. rotationSigma matters. */
  bool hasRotation() const { return !rotationComponents_.empty() || wholeSpaceIsRotation_; }

 private:
  ompl::base::SpaceInformationPtr si_;
  ompl::base::StateSamplerPtr sampler_;
  ompl::base::State* work_;
  std::vector<unsigned> rotationComponents_;  ///< indices of the SO(2)/SO(3) parts of a compound space
  bool wholeSpaceIsRotation_ = false;
};

}  // namespace rmpd
