#pragma once

#include <ompl/geometric/PathGeometric.h>

#include <atomic>
#include <chrono>
#include <limits>
#include <mutex>
#include <optional>

namespace rmpd {

/** The parallel runner's race (PlanOptions::raceGrace) as its instances' threads share it.
 *
 * Its end: no deadline until the first instance has its post-processed path, after t seconds; then
 * (1 + grace) t for the instances that are post-processing, while those still planning stop at once
 * (decided()). An infinite grace sets no deadline: every instance finishes.
 *
 * Its leader: the best path finished so far by the objective (lower is better), kept as a copy of its
 * own, so that the instances whose work is over can polish it while its instance goes on (leader());
 * and its objective value (best()), so that an instance that can no longer win stops before the
 * deadline. Thread safe: the deadline and best() are lock-free, the leading path is behind a lock. */
class InstanceRace {
 public:
  using Clock = std::chrono::steady_clock;

  /** The leading path, the instance that finished it and its objective value. The race's own copy
   * of the path is on the finishing instance's SpaceInformation, which outlives the race. */
  struct Leader {
    unsigned instance = 0;
    double value = std::numeric_limits<double>::infinity();
    ompl::geometric::PathGeometric path;
    /// Seconds the improvement that made the path took (its post-processing after the proof, or the
    /// polish): about what one more pass on it costs.
    double improvementSeconds = 0.0;
  };

  InstanceRace(Clock::time_point begin, double grace) : begin_(begin), grace_(grace) {}

  /** Called by an instance that has a post-processed path, of objective value `value`: the first one
   * sets the deadline; the path leads when its value is lower than the leader's (ties keep the
   * leader). Every motion of `path` must be proved free, as post-processing leaves it. */
  void finished(unsigned instance, double value, const ompl::geometric::PathGeometric& path,
                double improvementSeconds);
  /** The deadline has passed. */
  bool over() const;
  /** Seconds until the deadline: infinity before the first path (or with an infinite grace), 0 once over. */
  double secondsLeft() const;
  /** An instance has its path (with a finite grace): planning that has not found one yet stops. */
  bool decided() const { return deadline_.load(std::memory_order_relaxed) != kNone; }
  /** The lowest objective value finished so far; infinity before the first. */
  double best() const { return best_.load(std::memory_order_relaxed); }
  /** A copy of the leader, its path's states allocated by `si` (the caller's: another instance's
   * SpaceInformation of the same problem, whose space is alike) and copied exactly, so that the
   * leader's proof holds for them; empty before the first. */
  std::optional<Leader> leader(const ompl::base::SpaceInformationPtr& si) const;

 private:
  static constexpr Clock::rep kNone = std::numeric_limits<Clock::rep>::max();
  Clock::time_point begin_;
  double grace_;
  std::atomic<Clock::rep> deadline_{kNone};
  std::atomic<double> best_{std::numeric_limits<double>::infinity()};
  mutable std::mutex mutex_;
  std::optional<Leader> leader_;  ///< under mutex_; its value is best_'s
};

}  // namespace rmpd
