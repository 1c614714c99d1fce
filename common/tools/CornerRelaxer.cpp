#include "common/tools/CornerRelaxer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "common/tools/PathMetrics.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace rmpd {

namespace {
// Points of a corner's neighbours' straight motion at which its clearance is read for the deepest.
constexpr int kLineSamples = 64;
// Pushes to ever larger clearances tried for a corner.
constexpr unsigned kPushes = 3;
// Newton steps of a push at most; a push that has not reached its clearance by then is given up.
constexpr int kPushSteps = 10;
// The relative gain in q_smt below which a move is taken for rounding in q_smt's resampling, not a gain.
constexpr double kMinimumGain = 1e-6;
}  // namespace

CornerRelaxer::CornerRelaxer(ob::SpaceInformationPtr si, double lengthScale, double pushClearance,
                             unsigned bisections, unsigned vertexSeeds)
    : si_(std::move(si)),
      pushTarget_(pushClearance * lengthScale),
      bisections_(bisections),
      vertexSeeds_(vertexSeeds) {
  if (!si_) throw std::invalid_argument("CornerRelaxer: no space information");
  if (!(pushTarget_ > 0.0) || !std::isfinite(pushTarget_))
    throw std::invalid_argument("CornerRelaxer: the length scale and the push clearance must be positive");
}

bool CornerRelaxer::relaxCorners(og::PathGeometric& path) const {
  // The whole path first, as one corner between its ends; then each corner between its neighbours.
  // A path replaced whole has one corner, between the same two ends: trying it again redoes the same push.
  if (path.getStateCount() > 3 && relaxCorner(path, 0, path.getStateCount() - 1)) return true;
  bool changed = false;
  for (std::size_t i = 1; i + 1 < path.getStateCount(); ++i)
    if (relaxCorner(path, i - 1, i + 1)) changed = true;
  return changed;
}

void CornerRelaxer::clearanceGradient(const std::vector<double>& values, std::vector<double>& gradient) const {
  const auto& space = si_->getStateSpace();
  const auto& checker = *si_->getStateValidityChecker();
  const double step = space->getLongestValidSegmentLength();
  ob::State* probe = si_->allocState();
  std::vector<double> shifted(values);
  gradient.assign(values.size(), 0.0);
  for (std::size_t d = 0; d < values.size(); ++d) {
    // Through enforceBounds(): a rotation's shifted quaternion is normalised again.
    shifted[d] = values[d] + step;
    space->copyFromReals(probe, shifted);
    space->enforceBounds(probe);
    const double ahead = checker.clearance(probe);
    shifted[d] = values[d] - step;
    space->copyFromReals(probe, shifted);
    space->enforceBounds(probe);
    const double behind = checker.clearance(probe);
    shifted[d] = values[d];
    gradient[d] = (ahead - behind) / (2.0 * step);
  }
  si_->freeState(probe);
}

bool CornerRelaxer::pushClear(ob::State* state, const ob::State* from, const ob::State* to, double target) const {
  const auto& space = si_->getStateSpace();
  const auto& checker = *si_->getStateValidityChecker();
  // The line's direction in the reals: a push along it would only slide the point along the line.
  std::vector<double> values;
  std::vector<double> along;
  space->copyToReals(along, to);
  space->copyToReals(values, from);
  double norm = 0.0;
  for (std::size_t d = 0; d < along.size(); ++d) {
    along[d] -= values[d];
    norm += along[d] * along[d];
  }
  norm = std::sqrt(norm);
  if (norm > 0.0)
    for (double& a : along) a /= norm;

  std::vector<double> gradient;
  double clearance = checker.clearance(state);
  for (int k = 0; k < kPushSteps && clearance < target; ++k) {
    space->copyToReals(values, state);
    clearanceGradient(values, gradient);
    double onLine = 0.0;
    for (std::size_t d = 0; d < gradient.size(); ++d) onLine += gradient[d] * along[d];
    double squared = 0.0;
    for (std::size_t d = 0; d < gradient.size(); ++d) {
      gradient[d] -= onLine * along[d];
      squared += gradient[d] * gradient[d];
    }
    if (!(squared > 0.0)) break;
    // The Newton step of the clearance's linear model to the target, across the line.
    const double scale = (target - clearance) / squared;
    for (std::size_t d = 0; d < values.size(); ++d) values[d] += scale * gradient[d];
    space->copyFromReals(state, values);
    space->enforceBounds(state);
    clearance = checker.clearance(state);
  }
  return clearance >= target;
}

bool CornerRelaxer::relaxCorner(og::PathGeometric& path, std::size_t first, std::size_t last) const {
  const ob::State* before = path.getState(first);
  const ob::State* after = path.getState(last);
  const auto& space = si_->getStateSpace();
  const auto& checker = *si_->getStateValidityChecker();

  // The straight motion's deepest point; a motion clear by the target is reduceVertices()' to take.
  ob::State* line = si_->allocState();
  double deepest = 0.5;
  double least = std::numeric_limits<double>::infinity();
  for (int j = 1; j < kLineSamples; ++j) {
    const double t = static_cast<double>(j) / kLineSamples;
    space->interpolate(before, after, t, line);
    const double c = checker.clearance(line);
    if (c < least) {
      least = c;
      deepest = t;
    }
  }
  if (least >= pushTarget_) {
    si_->freeState(line);
    return false;
  }
  space->interpolate(before, after, deepest, line);

  // The line's deepest point first; then, for a corner that replaces several vertices, those vertices
  // with the shortest detour between the two: a push from the line may end in a pocket where the
  // motions are blocked, while a vertex of the path lies in the passage the path already found.
  std::vector<const ob::State*> seeds{line};
  if (last - first > 2 && vertexSeeds_ > 0) {
    std::vector<std::pair<double, const ob::State*>> vertices;
    for (std::size_t k = first + 1; k < last; ++k) {
      const ob::State* vertex = path.getState(k);
      vertices.emplace_back(si_->distance(before, vertex) + si_->distance(vertex, after), vertex);
    }
    const std::size_t count = std::min<std::size_t>(vertexSeeds_, vertices.size());
    std::partial_sort(vertices.begin(), vertices.begin() + static_cast<std::ptrdiff_t>(count), vertices.end(),
                      [](const auto& a, const auto& b) { return a.first < b.first; });
    for (std::size_t k = 0; k < count; ++k) seeds.push_back(vertices[k].second);
  }

  const Measures measures{path.length(), smoothnessQsmt(path)};
  og::PathGeometric moved(si_);
  bool relaxed = false;
  for (std::size_t k = 0; k < seeds.size() && !relaxed; ++k)
    relaxed = relaxFrom(path, measures, first, last, seeds[k], moved);
  si_->freeState(line);
  if (relaxed) path = moved;
  return relaxed;
}

bool CornerRelaxer::relaxFrom(const og::PathGeometric& path, const Measures& measures, std::size_t first,
                              std::size_t last, const ob::State* seed, og::PathGeometric& moved) const {
  const ob::State* before = path.getState(first);
  const ob::State* after = path.getState(last);
  const auto& space = si_->getStateSpace();
  const double length = measures.length;
  const double turning = measures.qsmt;
  moved = og::PathGeometric(si_);
  for (std::size_t k = 0; k <= first; ++k) moved.append(path.getState(k));
  moved.append(seed);
  for (std::size_t k = last; k < path.getStateCount(); ++k) moved.append(path.getState(k));
  ob::State* corner = moved.getState(first + 1);
  // A candidate is checked only when it would make the path smoother. The pushed point may make the
  // path longer where one nearer the seed would not (towards the line the length falls, and a short
  // path's corner lies close to it): it is checked when the nearest point the bisection can reach is
  // no longer, and the result is kept only when it is.
  const auto smoother = [&]() { return smoothnessQsmt(moved) < (1.0 - kMinimumGain) * turning; };
  const auto noLonger = [&]() { return moved.length() <= length; };
  const auto isFree = [&]() {
    if (!si_->isValid(corner)) return false;
    const auto in = [&] { return si_->checkMotion(before, corner); };
    const auto out = [&] { return si_->checkMotion(corner, after); };
    return si_->distance(before, corner) <= si_->distance(corner, after) ? in() && out() : out() && in();
  };
  ob::State* pushed = si_->allocState();
  const double nearest = 1.0 - std::ldexp(1.0, -static_cast<int>(bisections_));
  const auto bisectionCanBeNoLonger = [&]() {
    si_->copyState(pushed, corner);
    space->interpolate(pushed, seed, nearest, corner);
    const bool can = noLonger();
    si_->copyState(corner, pushed);
    return can;
  };
  // A push far enough for the seed may leave the motions to the pushed point blocked elsewhere: each
  // further push aims at twice the clearance.
  bool relaxed = false;
  for (unsigned push = 0; push < kPushes && !relaxed; ++push) {
    const double target = std::ldexp(pushTarget_, static_cast<int>(push));
    si_->copyState(corner, seed);
    relaxed = pushClear(corner, before, after, target) && smoother() && bisectionCanBeNoLonger() && isFree();
  }
  if (relaxed) {
    // Back towards the seed: fractions of the way from the pushed point, known free and known blocked.
    // From a pushed point no longer than the path, every point kept on the way is no longer either.
    si_->copyState(pushed, corner);
    const bool pushedNoLonger = noLonger();
    double free = 0.0;
    double blocked = 1.0;
    for (unsigned k = 0; k < bisections_; ++k) {
      const double middle = 0.5 * (free + blocked);
      space->interpolate(pushed, seed, middle, corner);
      (smoother() && (!pushedNoLonger || noLonger()) && isFree() ? free : blocked) = middle;
    }
    space->interpolate(pushed, seed, free, corner);
    relaxed = noLonger();
  }
  si_->freeState(pushed);
  return relaxed;
}

}  // namespace rmpd
