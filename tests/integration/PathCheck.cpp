#include "tests/integration/PathCheck.h"

#include <algorithm>
#include <cmath>

namespace rmpd::test {

namespace {

/** Same state up to the sign of an SE(3) quaternion (q and -q are one rotation). */
bool sameState(const Problem& problem, const std::vector<double>& a, const std::vector<double>& b,
               double tolerance) {
  if (a.size() != b.size()) return false;
  const auto close = [&](double sign) {
    for (std::size_t i = 0; i < a.size(); ++i) {
      const double s = problem.space() == SpaceKind::SE3 && i >= 3 ? sign : 1.0;
      double d = a[i] - s * b[i];
      if (problem.space() == SpaceKind::SE2 && i == 2) d = std::remainder(d, 2.0 * M_PI);  // yaw wraps
      if (std::abs(d) > tolerance) return false;
    }
    return true;
  };
  return close(1.0) || (problem.space() == SpaceKind::SE3 && close(-1.0));
}

std::string describe(const std::vector<double>& s) {
  // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on `"(" + text` here.
  std::string text = "(";
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (i > 0) text += ' ';
    text += std::to_string(s[i]);
  }
  text += ')';
  return text;
}

}  // namespace

std::string checkPath(const Problem& problem, const std::vector<std::vector<double>>& path,
                      const std::vector<double>& start, const std::vector<double>& goal, int densityFactor,
                      double tolerance) {
  if (path.empty()) return "the path is empty";
  const auto si = problem.makeSpaceInformation(1);
  if (!start.empty() && !sameState(problem, path.front(), start, tolerance))
    return "the path starts at " + describe(path.front()) + ", not at the start " + describe(start);
  if (!goal.empty() && !sameState(problem, path.back(), goal, tolerance))
    return "the path ends at " + describe(path.back()) + ", not at the goal " + describe(goal);

  const auto space = si->getStateSpace();
  // The step of OMPL's DiscreteMotionValidator, made finer.
  const double step = si->getStateValidityCheckingResolution() * space->getMaximumExtent() / densityFactor;
  std::vector<ompl::base::ScopedState<>> states;
  for (std::size_t i = 0; i < path.size(); ++i) {
    states.push_back(problem.toState(si, path[i], "path state " + std::to_string(i)));
    if (!si->isValid(states.back().get()))
      return "path state " + std::to_string(i) + " " + describe(path[i]) + " is invalid";
  }
  ompl::base::ScopedState<> between(si);
  for (std::size_t i = 0; i + 1 < states.size(); ++i) {
    const double d = space->distance(states[i].get(), states[i + 1].get());
    const int steps = std::max(1, static_cast<int>(std::ceil(d / step)));
    for (int k = 1; k < steps; ++k) {
      space->interpolate(states[i].get(), states[i + 1].get(), static_cast<double>(k) / steps, between.get());
      if (!si->isValid(between.get()))
        return "segment " + std::to_string(i) + " -> " + std::to_string(i + 1) + " collides at fraction " +
               std::to_string(static_cast<double>(k) / steps);
    }
  }
  return "";
}

}  // namespace rmpd::test
