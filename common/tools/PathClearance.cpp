#include "common/tools/PathClearance.h"

#include <ompl/base/SpaceInformation.h>

#include <algorithm>
#include <atomic>
#include <limits>
#include <queue>
#include <thread>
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

/** Runs `work(k)` for k = 0 .. count - 1 on `threads` threads (the calling one among them), each
 * thread taking the k of its own share in turn. */
template <typename Work>
void onThreads(unsigned threads, std::size_t count, Work&& work) {
  std::vector<std::thread> helpers;
  const auto share = [&](unsigned t) {
    for (std::size_t k = t; k < count; k += threads) work(k);
  };
  for (unsigned t = 1; t < threads; ++t) helpers.emplace_back(share, t);
  share(0);
  for (auto& helper : helpers) helper.join();
}

}  // namespace

std::optional<PathClearance> pathClearance(const og::PathGeometric& path, std::optional<double> tolerance,
                                           std::uint64_t maxQueries, unsigned threads) {
  const ob::SpaceInformationPtr& si = path.getSpaceInformation();
  const auto* checker = dynamic_cast<const CountingValidityChecker*>(si->getStateValidityChecker().get());
  const ClearanceOracle* oracle = checker != nullptr ? checker->scene()->clearanceOracle() : nullptr;
  if (oracle == nullptr || path.getStateCount() == 0) return std::nullopt;
  const std::size_t motions = path.getStateCount() - 1;
  threads = static_cast<unsigned>(std::clamp<std::size_t>(threads, 1, std::max<std::size_t>(motions, 1)));

  const double infinity = std::numeric_limits<double>::infinity();
  // The smallest distance found so far, shared by the threads: each prunes by what any has found.
  std::atomic<double> smallest{infinity};
  std::atomic<std::uint64_t> queries{0};
  // A query need not look farther than the smallest distance found so far plus half its stretch:
  // a state at least that far proves both halves of its stretch no closer than the smallest, and
  // the cap makes FCL skip everything beyond it. (Capped at the smallest alone, every stretch would
  // have to shrink to the tolerance before its ends could prove it.)
  const auto measure = [&](const ob::State* state, double reach) {
    queries.fetch_add(1, std::memory_order_relaxed);
    double found = smallest.load();
    const double d = si->satisfiesBounds(state) ? oracle->distanceUpTo(state, found + reach) : 0.0;
    while (d < found && !smallest.compare_exchange_weak(found, d)) {
    }
    return d;
  };
  const auto slack = [&]() {
    return tolerance.value_or(
        std::max(kAbsoluteTolerance * oracle->lengthScale(), kRelativeTolerance * smallest.load()));
  };

  std::vector<double> sweep(motions);
  for (std::size_t i = 0; i < motions; ++i)
    sweep[i] = oracle->sweepBound(path.getState(i), path.getState(i + 1));
  std::vector<double> waypoint(path.getStateCount());
  onThreads(threads, waypoint.size(),
            [&](std::size_t i) { waypoint[i] = measure(path.getState(i), infinity); });

  using Queue = std::priority_queue<Stretch, std::vector<Stretch>, std::greater<>>;
  const auto push = [&](Queue& todo, std::size_t motion, double a, double b, double da, double db) {
    const double travel = (b - a) * sweep[motion];
    todo.push({motion, a, b, da, db, std::max(0.0, 0.5 * (da + db - travel))});
  };
  // Splits the closest stretches until no stretch left can come closer than the smallest distance
  // by more than the tolerance.
  const auto search = [&](Queue& todo) {
    ob::State* work = si->allocState();
    while (!todo.empty()) {
      const Stretch s = todo.top();
      if (s.bound >= smallest.load() - slack()) break;
      if (queries.load() >= maxQueries || smallest.load() == 0.0) break;
      todo.pop();
      const double middle = 0.5 * (s.a + s.b);
      si->getStateSpace()->interpolate(path.getState(s.motion), path.getState(s.motion + 1), middle, work);
      const double d = measure(work, 0.5 * (s.b - s.a) * sweep[s.motion]);
      push(todo, s.motion, s.a, middle, s.distanceA, d);
      push(todo, s.motion, middle, s.b, d, s.distanceB);
    }
    si->freeState(work);
  };
  // Each thread searches every `threads`-th motion, with a queue of its own; a thread that stopped
  // before another found a smaller distance may have stopped early, so what is left of the queues is
  // searched once more, as one.
  std::vector<Queue> queues(threads);
  onThreads(threads, threads, [&](std::size_t t) {
    for (std::size_t i = t; i < motions; i += threads)
      push(queues[t], i, 0.0, 1.0, waypoint[i], waypoint[i + 1]);
    search(queues[t]);
  });
  Queue& todo = queues.front();
  for (std::size_t t = 1; t < queues.size(); ++t)
    for (; !queues[t].empty(); queues[t].pop()) todo.push(queues[t].top());
  search(todo);

  PathClearance result;
  result.value = smallest.load();
  result.queries = queries.load();
  // Every state not yet looked at lies in a stretch still to do, none of which comes closer than the
  // top's bound.
  result.lowerBound = todo.empty() ? result.value : std::min(result.value, todo.top().bound);
  return result;
}

}  // namespace rmpd
