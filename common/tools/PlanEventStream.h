#pragma once

#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "common/tools/Objective.h"
#include "common/tools/PlanEvent.h"

namespace rmpd {

/** planParallel()'s side of PlanOptions::observer: turns what the instances report into PlanEvents,
 * one at a time, and attaches a path only when it is better by the objective than every path sent
 * before (so a caller's best-so-far only ever improves). Thread safe; with no observer every call
 * does nothing. */
class PlanEventStream {
 public:
  using Clock = std::chrono::steady_clock;
  using Path = std::vector<std::vector<double>>;

  PlanEventStream(PlanObserver observer, Objective objective, unsigned instances, Clock::time_point begin);

  /// Whether anyone listens: the instances need not prepare paths otherwise.
  bool active() const { return static_cast<bool>(observer_); }

  void firstSolution(unsigned instance, std::uint64_t collisionChecks);
  /** A post-processing stage ended with `path` (proved), of the given length and q_smt. */
  void stageDone(unsigned instance, const std::string& stage, Path path, double length, double qsmt,
                 std::uint64_t collisionChecks);
  void finished(unsigned instance, std::uint64_t collisionChecks);
  void failed(unsigned instance, const std::string& message, std::uint64_t collisionChecks);

 private:
  /** Fills the shared fields and calls the observer, under the lock. An observer that throws loses
   * its event, not the plan. */
  void emit(PlanEvent& event);

  PlanObserver observer_;
  Objective objective_;
  unsigned instances_;
  Clock::time_point begin_;
  std::mutex mutex_;
  unsigned solved_ = 0;
  double best_;  ///< the objective's value of the last path sent
};

}  // namespace rmpd
