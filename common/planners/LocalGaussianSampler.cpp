#include "common/planners/LocalGaussianSampler.h"

#include <ompl/base/StateSpace.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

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
      const auto& sub = compound->getSubspace(i);
      if (isRotation(*sub)) rotationComponents_.push_back(i);
      if (sub->getType() == ompl::base::STATE_SPACE_REAL_VECTOR && translationComponent_ == -1) {
        translationComponent_ = static_cast<int>(i);
        translationDimension_ = sub->getDimension();
      }
    }
  } else {
    wholeSpaceIsRotation_ = isRotation(*space);
    if (space->getType() == ompl::base::STATE_SPACE_REAL_VECTOR) {
      translationComponent_ = -2;
      translationDimension_ = space->getDimension();
    }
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

namespace rmpd {

double* LocalGaussianSampler::translation(ompl::base::State* state) const {
  using RealState = ompl::base::RealVectorStateSpace::StateType;
  if (translationComponent_ == -2) return state->as<RealState>()->values;
  if (translationComponent_ < 0) return nullptr;
  return state->as<ompl::base::CompoundState>()->components[translationComponent_]->as<RealState>()->values;
}

const double* LocalGaussianSampler::translation(const ompl::base::State* state) const {
  return translation(const_cast<ompl::base::State*>(state));
}

void LocalGaussianSampler::sampleTangential(ompl::base::State* out, const ompl::base::State* mean,
                                            const std::vector<double>& normal, double sigma, double rotationSigma) {
  sample(out, mean, sigma, rotationSigma);
  double* t = translation(out);
  if (t == nullptr || normal.size() != translationDimension_) return;
  const double* m = translation(mean);
  double along = 0.0;
  for (unsigned i = 0; i < translationDimension_; ++i) along += (t[i] - m[i]) * normal[i];
  for (unsigned i = 0; i < translationDimension_; ++i) t[i] -= along * normal[i];
  si_->enforceBounds(out);
}

}  // namespace rmpd
