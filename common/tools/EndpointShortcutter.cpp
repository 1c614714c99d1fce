#include "common/tools/EndpointShortcutter.h"

#include <stdexcept>
#include <utility>
#include <vector>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace rmpd {

namespace {
// The relative shortening below which a reconnection is taken for a vertex moved along a straight
// stretch (rounding), not a gain.
constexpr double kMinimumGain = 1e-9;
}  // namespace

EndpointShortcutter::EndpointShortcutter(ob::SpaceInformationPtr si, unsigned bisections)
    : si_(std::move(si)), bisections_(bisections) {
  if (!si_) throw std::invalid_argument("EndpointShortcutter: no space information");
}

bool EndpointShortcutter::shortcutEnds(og::PathGeometric& path) const {
  const bool lastChanged = shortcutLastState(path, /*reversed=*/false);
  // The start's end is the goal's end of the reversed path.
  path.reverse();
  const bool firstChanged = shortcutLastState(path, /*reversed=*/true);
  path.reverse();
  return lastChanged || firstChanged;
}

bool EndpointShortcutter::shortcutLastState(og::PathGeometric& path, bool reversed) const {
  const std::size_t n = path.getStateCount();
  if (n < 3) return false;
  std::vector<double> arc(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) arc[i] = arc[i - 1] + si_->distance(path.getState(i - 1), path.getState(i));
  const ob::State* last = path.getState(n - 1);
  // Each try is checked in the direction the path will run it, so that the re-check of the result
  // finds it in the motion validator's memory instead of proving it again.
  const auto reaches = [&](const ob::State* from) {
    return reversed ? si_->checkMotion(last, from) : si_->checkMotion(from, last);
  };

  ob::State* point = si_->allocState();
  // The point at arc length s, and the index of the motion it lies on.
  const auto pointAt = [&](double s) {
    std::size_t i = 0;
    while (i + 2 < n && arc[i + 1] <= s) ++i;
    const double length = arc[i + 1] - arc[i];
    const double t = length > 0.0 ? (s - arc[i]) / length : 0.0;
    si_->getStateSpace()->interpolate(path.getState(i), path.getState(i + 1), t, point);
    return i;
  };
  // The penultimate vertex reaches the last state: everything before it is a candidate.
  double connects = arc[n - 2];
  double fails = 0.0;
  for (unsigned k = 0; k < bisections_; ++k) {
    const double middle = 0.5 * (fails + connects);
    pointAt(middle);
    (reaches(point) ? connects : fails) = middle;
  }
  // Every point tried connected: perhaps the first state does too (a straight path).
  if (fails == 0.0 && connects < arc[n - 2] && reaches(path.getState(0))) connects = 0.0;
  // A point further along a straight stretch of the path reaches the last state just as well: only a
  // shorter path is a change.
  const std::size_t motion = pointAt(connects);
  const bool shortened = connects + si_->distance(point, last) < (1.0 - kMinimumGain) * arc[n - 1];
  if (shortened) {
    og::PathGeometric shorter(si_);
    for (std::size_t i = 0; i <= motion; ++i) shorter.append(path.getState(i));
    if (!si_->equalStates(point, path.getState(motion))) shorter.append(point);
    shorter.append(last);
    path = shorter;
  }
  si_->freeState(point);
  return shortened;
}

}  // namespace rmpd
