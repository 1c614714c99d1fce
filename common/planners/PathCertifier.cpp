#include "common/planners/PathCertifier.h"

#include <stdexcept>
#include <utility>

#include "common/planners/CostAwareFreeStateSampler.h"
#include "common/planners/CrmpdRrt.h"
#include "common/planners/LocalGaussianSampler.h"
#include "common/planners/MidpointDisplacement.h"

namespace og = ompl::geometric;

namespace rmpd {

namespace {

// A detour replaces one short motion that grazes an obstacle: crmpd-rrt's attempt budget and
// backtracking, which connect most blocked segments of the shared problems.
constexpr unsigned kDetourWaypoints = 200;
constexpr unsigned kDetourAlternatives = 4;
// Widenings tried: the motion alone, then 1, 2, 4, ... motions more on either side, up to the whole path.
constexpr std::size_t kFirstWidening = 1;

}  // namespace

PathCertifier::PathCertifier(ompl::base::SpaceInformationPtr si) : si_(std::move(si)) {
  if (!si_) throw std::invalid_argument("PathCertifier: no space information");
}

PathCertifier::~PathCertifier() = default;

bool PathCertifier::certify(og::PathGeometric& path, const ompl::base::PlannerTerminationCondition& ptc) {
  repairs_ = 0;
  const std::size_t n = path.getStateCount();
  if (n == 0) return false;
  og::PathGeometric certified(si_);
  certified.append(path.getState(0));
  for (std::size_t i = 1; i < n; ++i) {
    if (ptc) return false;
    if (si_->checkMotion(certified.getState(certified.getStateCount() - 1), path.getState(i))) {
      certified.append(path.getState(i));
      continue;
    }
    if (!detour_) {  // built on first need: most paths need none
      gaussian_ = std::make_unique<LocalGaussianSampler>(si_);
      sampler_ = std::make_unique<CostAwareFreeStateSampler>(si_, *gaussian_, CrmpdRrt::defaultSamplerSettings(si_));
      detour_ = std::make_unique<MidpointDisplacement>(
          si_, *sampler_, MidpointDisplacement::Settings{kDetourWaypoints, kDetourAlternatives});
    }
    // From `back` states before the motion to `ahead` states after it.
    bool repaired = false;
    for (std::size_t widen = 0; !repaired && !ptc; widen = widen == 0 ? kFirstWidening : 2 * widen) {
      if (widen > 0 && widen / 2 >= std::max(certified.getStateCount(), n - i)) break;  // the whole path was tried
      const std::size_t back = std::min(widen, certified.getStateCount() - 1);
      const std::size_t to = std::min(i + widen, n - 1);
      og::PathGeometric kept(si_);
      for (std::size_t k = 0; k + back < certified.getStateCount(); ++k) kept.append(certified.getState(k));
      if (detour_->plan(kept.getState(kept.getStateCount() - 1), path.getState(to), ptc) !=
          MidpointDisplacement::Outcome::CONNECTED)
        continue;
      for (std::size_t j = 1; j < detour_->path().size(); ++j) kept.append(detour_->path()[j]);
      certified = kept;
      i = to;
      repaired = true;
    }
    if (!repaired) return false;
    ++repairs_;
  }
  path = certified;
  return true;
}

}  // namespace rmpd
