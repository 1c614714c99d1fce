#include "common/planners/CostAwareFreeStateSampler.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace rmpd {

namespace ob = ompl::base;

std::string toString(MidpointUpdate update) {
  switch (update) {
    case MidpointUpdate::AUTO:
      return "auto";
    case MidpointUpdate::EGD:
      return "egd";
    case MidpointUpdate::GREEDY:
      return "greedy";
    case MidpointUpdate::ADAPTIVE:
      return "adaptive";
  }
  return "auto";
}

MidpointUpdate midpointUpdateFromString(const std::string& text) {
  if (text == "auto") return MidpointUpdate::AUTO;
  if (text == "egd") return MidpointUpdate::EGD;
  if (text == "greedy") return MidpointUpdate::GREEDY;
  if (text == "adaptive") return MidpointUpdate::ADAPTIVE;
  throw std::invalid_argument("unknown mid-point update '" + text + "' (known: auto, egd, greedy, adaptive)");
}

std::string toString(CostScaling scaling) {
  switch (scaling) {
    case CostScaling::NONE:
      return "none";
    case CostScaling::SEGMENT:
      return "segment";
    case CostScaling::RANGE:
      return "range";
  }
  return "none";
}

CostScaling costScalingFromString(const std::string& text) {
  if (text == "none") return CostScaling::NONE;
  if (text == "segment") return CostScaling::SEGMENT;
  if (text == "range") return CostScaling::RANGE;
  throw std::invalid_argument("unknown cost scaling '" + text + "' (known: none, segment, range)");
}

CostAwareFreeStateSampler::CostAwareFreeStateSampler(ob::SpaceInformationPtr si, LocalGaussianSampler& gaussian,
                                                     Settings settings)
    : si_(std::move(si)), gaussian_(gaussian), settings_(std::move(settings)), cost_(si_, settings_.lambda) {
  if (settings_.k == 0) throw std::invalid_argument("cRMPD needs K >= 1 samples per iteration");
  const bool vectorSpace = si_->getStateSpace()->getType() == ob::STATE_SPACE_REAL_VECTOR;
  if (settings_.update == MidpointUpdate::EGD && !vectorSpace)
    throw std::invalid_argument("cRMPD's EGD update needs a real-vector space; use 'greedy' (or 'auto') on " +
                                si_->getStateSpace()->getName());
  egd_ = settings_.update == MidpointUpdate::EGD || (settings_.update == MidpointUpdate::AUTO && vectorSpace);
}

CostAwareFreeStateSampler::~CostAwareFreeStateSampler() {
  for (auto* state : pool_) si_->freeState(state);
}

ob::State* CostAwareFreeStateSampler::take() {
  if (used_ == pool_.size()) pool_.push_back(si_->allocState());
  return pool_[used_++];
}

void CostAwareFreeStateSampler::record(ob::State* state, double cost, bool exact) {
  if (settings_.keepBest || settings_.validationBudget > 0 || settings_.update == MidpointUpdate::ADAPTIVE)
    seen_.push_back({cost, seen_.size(), state, exact});
}

std::size_t CostAwareFreeStateSampler::sampleBatch(const ob::State* ps, const ob::State* mean, const ob::State* pg,
                                                   double sigma, double rotationSigma,
                                                   const ob::PlannerTerminationCondition& ptc) {
  const std::size_t first = used_;
  batchCosts_.clear();
  // The greedy update reads a batch's cheapest sample alone: a sample that costs more than the
  // cheapest before it is only shown to (its cost in the batch is infinity, and seen_ keeps a lower
  // bound that finish() makes exact if it ever needs it). EGD weighs every sample, so it reads all.
  double batchBest = std::numeric_limits<double>::infinity();
  for (unsigned i = 0; i < settings_.k; ++i) {
    // At least one sample, so that a batch is never empty; cost evaluations are constant time.
    if (i > 0 && ptc()) break;
    ob::State* sample = take();
    gaussian_.sample(sample, mean, sigma, rotationSigma);
    double c = 0.0;
    bool exact = true;
    if (egd_) {
      double clearance = 0.0;
      c = cost_.evaluate(ps, sample, pg, clearance);
    } else {
      c = cost_.evaluateUpTo(ps, sample, pg, batchBest, exact);
    }
    const double batchCost = exact ? c : std::numeric_limits<double>::infinity();
    batchBest = std::min(batchBest, batchCost);
    batchCosts_.push_back(batchCost);
    record(sample, c, exact);
  }
  return first;
}

CandidateValidity CostAwareFreeStateSampler::displace(const ob::State* ps, const ob::State* pm0, const ob::State* pg,
                                                      ob::State* out, const ob::PlannerTerminationCondition& ptc) {
  used_ = 0;
  seen_.clear();
  cost_.setLambda(settings_.lambda);
  if (settings_.update == MidpointUpdate::ADAPTIVE) return displaceAdaptive(ps, pm0, pg, out, ptc);
  const double length = si_->distance(ps, pg);
  const double sigma = settings_.sigmaFraction * length;
  const double rotationSigma = settings_.rotationSigma ? settings_.rotationSigma(length) : -1.0;
  const double epsilon = settings_.epsilon * length;
  const unsigned dim = si_->getStateSpace()->getDimension();

  ob::State* pm = take();
  si_->copyState(pm, pm0);
  double pmCost = std::numeric_limits<double>::quiet_NaN();

  // Greedy initialisation (the paper, Section 4.4): the lowest-cost of K samples around the mid-point
  // seeds the search, so that EGD does not start from the straight line's mid-point deep inside an
  // obstacle and descend into a colliding local minimum.
  if (settings_.greedyInit) {
    const std::size_t first = sampleBatch(ps, pm, pg, sigma, rotationSigma, ptc);
    const auto best = std::min_element(batchCosts_.begin(), batchCosts_.end()) - batchCosts_.begin();
    pm = pool_[first + static_cast<std::size_t>(best)];
    pmCost = batchCosts_[static_cast<std::size_t>(best)];
  }

  std::vector<double> delta(egd_ ? dim : 0, 0.0);
  std::vector<double> weights;
  ob::State* next = nullptr;
  double nextCost = 0.0;
  double c = std::numeric_limits<double>::infinity();
  for (unsigned iteration = 0; iteration < settings_.maxIterations && !ptc(); ++iteration) {
    const double cPrev = c;
    // Line 6: p_m <- p_m + dp (EGD), or p_m <- the best sample of the last batch (greedy).
    if (egd_ && iteration > 0) {
      ob::State* moved = take();
      const auto* from = pm->as<ob::RealVectorStateSpace::StateType>();
      auto* to = moved->as<ob::RealVectorStateSpace::StateType>();
      for (unsigned j = 0; j < dim; ++j) to->values[j] = from->values[j] + delta[j];
      si_->enforceBounds(moved);
      pm = moved;
      pmCost = std::numeric_limits<double>::quiet_NaN();
    } else if (!egd_ && next != nullptr) {
      pm = next;
      pmCost = nextCost;
    }

    // Lines 7-10.
    const std::size_t first = sampleBatch(ps, pm, pg, sigma, rotationSigma, ptc);
    const std::size_t count = batchCosts_.size();
    if (egd_) {
      const double minCost = *std::min_element(batchCosts_.begin(), batchCosts_.end());
      const double maxCost = *std::max_element(batchCosts_.begin(), batchCosts_.end());
      if (!std::isfinite(minCost)) break;  // every sample rejected: keep the current mid-point
      weights.assign(count, 0.0);
      double total = 0.0;
      for (std::size_t i = 0; i < count; ++i) {
        // Subtracting the minimum leaves the softmax unchanged and keeps exp() from underflowing.
        double z = batchCosts_[i] - minCost;
        if (settings_.scaling == CostScaling::SEGMENT && length > 0.0) z /= length;
        if (settings_.scaling == CostScaling::RANGE) z = maxCost > minCost ? z / (maxCost - minCost) : 0.0;
        weights[i] = std::exp(-settings_.h * z);
        total += weights[i];
      }
      std::fill(delta.begin(), delta.end(), 0.0);
      const auto* mean = pm->as<ob::RealVectorStateSpace::StateType>();
      for (std::size_t i = 0; i < count; ++i) {
        const auto* p = pool_[first + i]->as<ob::RealVectorStateSpace::StateType>();
        for (unsigned j = 0; j < dim; ++j) delta[j] += weights[i] / total * (p->values[j] - mean->values[j]);
      }
    } else {
      const auto best = static_cast<std::size_t>(std::min_element(batchCosts_.begin(), batchCosts_.end()) -
                                                 batchCosts_.begin());
      next = pool_[first + best];
      nextCost = batchCosts_[best];
    }

    // Line 11.
    if (std::isnan(pmCost)) {
      double clearance = 0.0;
      pmCost = cost_.evaluate(ps, pm, pg, clearance);
      record(pm, pmCost, true);
    }
    c = pmCost;
    if (!(cPrev - c > epsilon)) break;  // line 12
  }

  return finish(pm, out, ps, pg, ptc);
}

bool CostAwareFreeStateSampler::cheaper(const Seen& a, const Seen& b) {
  return a.cost < b.cost || (a.cost == b.cost && a.order < b.order);
}

ob::State* CostAwareFreeStateSampler::cheapestFrom(std::size_t& next, const ob::State* ps,
                                                   const ob::State* pg) {
  // seen_ is sorted by (cost, order); a bound is never above its exact cost, so an exact entry at the
  // front of what is left is the next cheapest, ties in the order seen (as a stable sort of exact
  // costs would give).
  while (next < seen_.size() && !seen_[next].exact) {
    double clearance = 0.0;
    Seen refined = seen_[next];
    refined.cost = cost_.evaluate(ps, refined.state, pg, clearance);
    refined.exact = true;
    const auto at = std::lower_bound(seen_.begin() + static_cast<std::ptrdiff_t>(next) + 1, seen_.end(),
                                     refined, cheaper);
    std::move(seen_.begin() + static_cast<std::ptrdiff_t>(next) + 1, at,
              seen_.begin() + static_cast<std::ptrdiff_t>(next));
    *(at - 1) = refined;
  }
  return next < seen_.size() ? seen_[next++].state : nullptr;
}

CandidateValidity CostAwareFreeStateSampler::finish(ob::State* fallback, ob::State* out, const ob::State* ps,
                                                    const ob::State* pg,
                                                    const ob::PlannerTerminationCondition& ptc) {
  // Every state in seen_ was recorded once: batch samples when drawn, mid-points when evaluated.
  std::sort(seen_.begin(), seen_.end(), cheaper);
  std::size_t next = 0;
  ob::State* cheapest = cheapestFrom(next, ps, pg);
  if (settings_.validationBudget > 0) {
    ob::State* state = cheapest;
    for (unsigned checked = 0; state != nullptr && !ptc() && std::isfinite(seen_[next - 1].cost);) {
      if (si_->isValid(state)) {
        si_->copyState(out, state);
        return CandidateValidity::VALID;
      }
      if (++checked >= settings_.validationBudget) break;
      state = cheapestFrom(next, ps, pg);
    }
    si_->copyState(out, cheapest == nullptr ? fallback : cheapest);
    return CandidateValidity::INVALID;
  }
  si_->copyState(out, settings_.keepBest && cheapest != nullptr ? cheapest : fallback);
  return CandidateValidity::UNCHECKED;
}

CandidateValidity CostAwareFreeStateSampler::displaceAdaptive(const ob::State* ps, const ob::State* pm0,
                                                              const ob::State* pg, ob::State* out,
                                                              const ob::PlannerTerminationCondition& ptc) {
  const double length = si_->distance(ps, pg);
  const double sigma = settings_.sigmaFraction * length;
  const double rotationSigma = settings_.rotationSigma ? settings_.rotationSigma(length) : -1.0;

  double scale = 1.0;
  ob::State* best = take();
  si_->copyState(best, pm0);
  double clearance = 0.0;  // f_clr of the last state evaluated; only the cost steers this search
  double bestCost = cost_.evaluate(ps, best, pg, clearance);
  record(best, bestCost, true);
  // The greedy initialisation is the first batch; later batches are drawn around the best so far.
  for (unsigned iteration = 0; iteration <= settings_.maxIterations && !ptc(); ++iteration) {
    ob::State* batchBest = nullptr;
    double batchCost = std::numeric_limits<double>::infinity();
    for (unsigned i = 0; i < settings_.k; ++i) {
      ob::State* sample = take();
      const double r = rotationSigma < 0.0 ? -1.0 : rotationSigma * scale;
      gaussian_.sample(sample, best, sigma * scale, r);
      const double c = cost_.evaluate(ps, sample, pg, clearance);
      record(sample, c, true);
      if (c < batchCost) {
        batchCost = c;
        batchBest = sample;
      }
    }
    if (batchCost < bestCost) {
      best = batchBest;
      bestCost = batchCost;
    } else {
      scale *= settings_.sigmaDecay;
      if (scale < settings_.minSigmaRatio) break;
    }
  }
  return finish(best, out, ps, pg, ptc);
}

}  // namespace rmpd
