#include "common/planners/Crmpd.h"

#include <stdexcept>

namespace rmpd {

Crmpd::Crmpd(const ompl::base::SpaceInformationPtr& si) : Rmpd(si, "crmpd") {
  declareParam<double>("lambda", this, &Crmpd::setLambda, &Crmpd::getLambda, "0.:0.1:100.");
  declareParam<double>("h", this, &Crmpd::setH, &Crmpd::getH, "0.:0.5:1000.");
  declareParam<unsigned>("k", this, &Crmpd::setK, &Crmpd::getK, "1:1:1000");
  declareParam<double>("epsilon", this, &Crmpd::setEpsilon, &Crmpd::getEpsilon, "0.:0.001:1.");
  declareParam<unsigned>("max_iterations", this, &Crmpd::setMaxIterations, &Crmpd::getMaxIterations, "1:1:100000");
  declareParam<std::string>("update", this, &Crmpd::setUpdate, &Crmpd::getUpdate);
  declareParam<bool>("greedy_init", this, &Crmpd::setGreedyInit, &Crmpd::getGreedyInit, "0,1");
  declareParam<std::string>("cost_scaling", this, &Crmpd::setCostScaling, &Crmpd::getCostScaling);
  declareParam<bool>("keep_best", this, &Crmpd::setKeepBest, &Crmpd::getKeepBest, "0,1");
  declareParam<unsigned>("validation_budget", this, &Crmpd::setValidationBudget, &Crmpd::getValidationBudget,
                         "0:1:10000");
  addPlannerProgressProperty("cost evaluations INTEGER", [this] {
    return std::to_string(sampler_ != nullptr ? sampler_->cost().evaluations() : 0);
  });
}

void Crmpd::setK(unsigned v) {
  if (v == 0) throw std::invalid_argument("crmpd: k must be at least 1");
  k_ = v;
}

std::unique_ptr<MidpointSampler> Crmpd::allocMidpointSampler() {
  CostAwareFreeStateSampler::Settings settings;
  settings.lambda = lambda_;
  settings.h = h_;
  settings.k = k_;
  settings.sigmaFraction = getSigmaFraction();
  settings.epsilon = epsilon_;
  settings.maxIterations = maxIterations_;
  settings.update = update_;
  settings.scaling = scaling_;
  settings.greedyInit = greedyInit_;
  settings.keepBest = keepBest_;
  settings.validationBudget = validationBudget_;
  auto sampler = std::make_unique<CostAwareFreeStateSampler>(si_, gaussian(), settings);
  sampler_ = sampler.get();
  return sampler;
}

}  // namespace rmpd
