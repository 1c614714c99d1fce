#pragma once

#include <atomic>
#include <chrono>
#include <limits>

namespace rmpd {

/** The end of the parallel runner's race (PlanOptions::raceGrace): no deadline until the first
 * instance has its post-processed path, after t seconds; then (1 + grace) t for the instances that
 * are post-processing, while those still planning stop at once (decided()). An infinite grace sets no
 * deadline: every instance finishes. Also the best objective value finished so far (best()), so that
 * an instance that can no longer win stops before the deadline. Shared by the instances' threads;
 * lock-free. */
class RaceDeadline {
 public:
  using Clock = std::chrono::steady_clock;

  RaceDeadline(Clock::time_point begin, double grace) : begin_(begin), grace_(grace) {}

  /** Called by an instance that has its post-processed path, of objective value `value` (lower is
   * better): the first one sets the deadline. */
  void finished(double value);
  /** The deadline has passed. */
  bool over() const;
  /** An instance has its path (with a finite grace): planning that has not found one yet stops. */
  bool decided() const { return deadline_.load(std::memory_order_relaxed) != kNone; }
  /** The lowest objective value finished so far; infinity before the first. */
  double best() const { return best_.load(std::memory_order_relaxed); }

 private:
  static constexpr Clock::rep kNone = std::numeric_limits<Clock::rep>::max();
  Clock::time_point begin_;
  double grace_;
  std::atomic<Clock::rep> deadline_{kNone};
  std::atomic<double> best_{std::numeric_limits<double>::infinity()};
};

}  // namespace rmpd
