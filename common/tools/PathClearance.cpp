#include "common/tools/PathClearance.h"

#include <ompl/base/SpaceInformation.h>

#include <algorithm>
#include <limits>
#include <queue>
#include <vector>

#include "common/core/CountingValidityChecker.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace rmpd {

namespace {

constexpr double kAbsoluteTolerance = 1e-4;  // of the robot's radius
constexpr double kRelativeTolerance = 0.01;  // of the clearance

/** Fractions [a, b] of motion `motion`, with the distances measured at its ends. */
struct Stretch {
  std::size_t motion;
  double a, b;
  double distanceA, distanceB;
  double bound;  ///< no state of the stretch is closer than this
  bool operator>(const Stretch& other) const { return bound > other.bound; }
};

}  // namespace

std::optional<PathClearance> pathClearance(const og::PathGeometric& path, std::optional<double> tolerance,
                                           std::uint64_t maxQueries) {
  const ob::SpaceInformationPtr& si = path.getSpaceInformation();
  const auto* checker = dynamic_cast<const CountingValidityChecker*>(si->getStateValidityChecker().get());
  const ClearanceOracle* oracle = checker != nullptr ? checker->scene()->clearanceOracle() : nullptr;
  if (oracle == nullptr || path.getStateCount() == 0) return std::nullopt;

  PathClearance result;
  const double infinity = std::numeric_limits<double>::infinity();
  double smallest = infinity;
  // A query need not look farther than the smallest distance found so far plus half its stretch:
  // a state at least that far proves both halves of its stretch no closer than the smallest, and
  // the cap makes FCL skip everything beyond it. (Capped at the smallest alone, every stretch would
  // have to shrink to the tolerance before its ends could prove it.)
  const auto measure = [&](const ob::State* state, double reach) {
    ++result.queries;
    const double d = si->satisfiesBounds(state) ? oracle->distanceUpTo(state, smallest + reach) : 0.0;
    smallest = std::min(smallest, d);
    return d;
  };
  const auto slack = [&]() {
    return tolerance.value_or(std::max(kAbsoluteTolerance * oracle->lengthScale(), kRelativeTolerance * smallest));
  };

  std::vector<double> sweep(path.getStateCount() - 1);
  for (std::size_t i = 0; i < sweep.size(); ++i) sweep[i] = oracle->sweepBound(path.getState(i), path.getState(i + 1));
  std::vector<double> waypoint(path.getStateCount());
  for (std::size_t i = 0; i < waypoint.size(); ++i)
    waypoint[i] = measure(path.getState(i), infinity);
  std::priority_queue<Stretch, std::vector<Stretch>, std::greater<>> todo;
  const auto push = [&](std::size_t motion, double a, double b, double da, double db) {
    const double travel = (b - a) * sweep[motion];
    todo.push({motion, a, b, da, db, std::max(0.0, 0.5 * (da + db - travel))});
  };
  for (std::size_t i = 0; i < sweep.size(); ++i) push(i, 0.0, 1.0, waypoint[i], waypoint[i + 1]);

  ob::State* work = si->allocState();
  while (!todo.empty()) {
    const Stretch s = todo.top();
    if (s.bound >= smallest - slack()) break;  // no stretch left can come closer by more than the tolerance
    if (result.queries >= maxQueries || smallest == 0.0) break;
    todo.pop();
    const double middle = 0.5 * (s.a + s.b);
    si->getStateSpace()->interpolate(path.getState(s.motion), path.getState(s.motion + 1), middle, work);
    const double d = measure(work, 0.5 * (s.b - s.a) * sweep[s.motion]);
    push(s.motion, s.a, middle, s.distanceA, d);
    push(s.motion, middle, s.b, d, s.distanceB);
  }
  si->freeState(work);
  result.value = smallest;
  // Every state not yet looked at lies in a stretch still to do, none of which comes closer than the
  // top's bound.
  result.lowerBound = todo.empty() ? smallest : std::min(smallest, todo.top().bound);
  return result;
}

}  // namespace rmpd
