#include "common/planners/PathCertifier.h"

#include <algorithm>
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
// Rounds of those widenings. A detour's displacements are random, so a blocked motion that no detour
// got around may be got around when they are drawn again: in a narrow passage one round often fails
// where the next succeeds, and a round costs a fraction of planning the whole query anew.
constexpr unsigned kDetourRounds = 8;

}  // namespace

PathCertifier::PathCertifier(ompl::base::SpaceInformationPtr si) : si_(std::move(si)) {
  if (!si_) throw std::invalid_argument("PathCertifier: no space information");
}

PathCertifier::~PathCertifier() = default;

PathCertifier::Outcome PathCertifier::certify(og::PathGeometric& path, const ompl::base::PlannerTerminationCondition& ptc,
                                              const ompl::base::MotionValidator* planning) {
  repairs_ = 0;
  detourRounds_ = 0;
  const std::size_t n = path.getStateCount();
  if (n == 0) return Outcome::UNPROVED;
  og::PathGeometric certified(si_);
  certified.append(path.getState(0));
  for (std::size_t i = 1; i < n; ++i) {
    if (ptc) return Outcome::STOPPED;
    // The last certified state is always one of the path's own, so this is one of its motions.
    const auto* from = certified.getState(certified.getStateCount() - 1);
    if (si_->checkMotion(from, path.getState(i))) {
      certified.append(path.getState(i));
      continue;
    }
    if (planning != nullptr && !planning->checkMotion(from, path.getState(i))) return Outcome::INVALID;
    if (!detour_) {  // built on first need: most paths need none
      gaussian_ = std::make_unique<LocalGaussianSampler>(si_);
      sampler_ = std::make_unique<CostAwareFreeStateSampler>(si_, *gaussian_, CrmpdRrt::defaultSamplerSettings(si_));
      detour_ = std::make_unique<MidpointDisplacement>(
          si_, *sampler_, MidpointDisplacement::Settings{kDetourWaypoints, kDetourAlternatives});
    }
    std::optional<std::size_t> rejoined;
    for (unsigned round = 0; round < kDetourRounds && !rejoined; ++round) {
      if (ptc) return Outcome::STOPPED;
      ++detourRounds_;
      rejoined = detourAround(certified, path, i, ptc);
    }
    if (!rejoined) return ptc ? Outcome::STOPPED : Outcome::UNPROVED;
    i = *rejoined;
    ++repairs_;
  }
  path = certified;
  return Outcome::PROVED;
}

std::optional<std::size_t> PathCertifier::detourAround(og::PathGeometric& certified,
                                                       const og::PathGeometric& path, std::size_t blocked,
                                                       const ompl::base::PlannerTerminationCondition& ptc) {
  // A detour from `widen` certified states back to `widen` path states ahead, widening until one
  // connects or the span is the whole path.
  const std::size_t last = path.getStateCount() - 1;
  const std::size_t wholePath = std::max(certified.getStateCount() - 1, last - blocked);
  for (std::size_t widen = 0;; widen = widen == 0 ? kFirstWidening : 2 * widen) {
    if (ptc) return std::nullopt;
    const std::size_t back = std::min(widen, certified.getStateCount() - 1);
    const std::size_t to = std::min(blocked + widen, last);
    og::PathGeometric kept(si_);
    for (std::size_t k = 0; k + back < certified.getStateCount(); ++k) kept.append(certified.getState(k));
    if (detour_->plan(kept.getState(kept.getStateCount() - 1), path.getState(to), ptc) ==
        MidpointDisplacement::Outcome::CONNECTED) {
      for (std::size_t j = 1; j < detour_->path().size(); ++j) kept.append(detour_->path()[j]);
      certified = kept;
      return to;
    }
    if (widen >= wholePath) return std::nullopt;
  }
}

}  // namespace rmpd
