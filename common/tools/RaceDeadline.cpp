#include "common/tools/RaceDeadline.h"

#include <cmath>

namespace rmpd {

void RaceDeadline::finished(double value) {
  double best = best_.load(std::memory_order_relaxed);
  while (value < best && !best_.compare_exchange_weak(best, value, std::memory_order_relaxed)) {
  }
  if (!std::isfinite(grace_)) return;
  const std::chrono::duration<double> first = Clock::now() - begin_;
  const auto deadline = begin_ + std::chrono::duration_cast<Clock::duration>(first * (1.0 + grace_));
  Clock::rep expected = kNone;
  deadline_.compare_exchange_strong(expected, deadline.time_since_epoch().count());
}

bool RaceDeadline::over() const {
  const Clock::rep deadline = deadline_.load(std::memory_order_relaxed);
  return deadline != kNone && Clock::now().time_since_epoch().count() >= deadline;
}

}  // namespace rmpd
