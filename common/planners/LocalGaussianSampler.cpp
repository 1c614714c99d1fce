#include "common/planners/LocalGaussianSampler.h"

#include <ompl/base/StateSpace.h>

namespace rmpd {

namespace {

bool isRotation(const ompl::base::StateSpace& space) {
  return space.getType() == ompl::base::STATE_SPACE_SO2 || space.getType() == ompl::base::STATE_SPACE_SO3;
}

}  // namespace

LocalGaussianSampler::LocalGaussianSampler(ompl::base::SpaceInformationPtr si)
    : si_(std::move(si)), sampler_(si_->allocStateSampler()), work_(si_->allocState()) {
  const auto& space = si_->getStateSpace();
  if (space->isCompound()) {
    const auto* compound = space->as<ompl::base::CompoundStateSpace>();
    for (unsigned i = 0; i < compound->getSubspaceCount(); ++i) {
      if (isRotation(*compound->getSubspace(i))) rotationComponents_.push_back(i);
    }
  } else {
    wholeSpaceIsRotation_ = isRotation(*space);
  }
}

LocalGaussianSampler::~LocalGaussianSampler() { si_->freeState(work_); }

void LocalGaussianSampler::sample(ompl::base::State* out, const ompl::base::State* mean, double sigma,
                                  double rotationSigma) {
  if (rotationSigma < 0.0 || !hasRotation()) {
    sampler_->sampleGaussian(out, mean, sigma);
    return;
  }
  if (wholeSpaceIsRotation_) {
    sampler_->sampleGaussian(out, mean, rotationSigma);
    return;
  }
  sampler_->sampleGaussian(out, mean, sigma);
  sampler_->sampleGaussian(work_, mean, rotationSigma);
  const auto* compound = si_->getStateSpace()->as<ompl::base::CompoundStateSpace>();
  auto* outParts = out->as<ompl::base::CompoundState>();
  const auto* workParts = work_->as<ompl::base::CompoundState>();
  for (unsigned i : rotationComponents_)
    compound->getSubspace(i)->copyState(outParts->components[i], workParts->components[i]);
}

}  // namespace rmpd
