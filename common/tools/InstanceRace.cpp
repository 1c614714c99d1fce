#include "common/tools/InstanceRace.h"

#include <algorithm>
#include <cmath>

namespace rmpd {

void InstanceRace::finished(unsigned instance, double value, const ompl::geometric::PathGeometric& path,
                            double improvementSeconds) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!leader_ || value < leader_->value) {
      leader_ = Leader{instance, value, path, improvementSeconds};
      best_.store(value, std::memory_order_relaxed);
    }
  }
  if (!std::isfinite(grace_)) return;
  const std::chrono::duration<double> first = Clock::now() - begin_;
  const auto deadline = begin_ + std::chrono::duration_cast<Clock::duration>(first * (1.0 + grace_));
  Clock::rep expected = kNone;
  deadline_.compare_exchange_strong(expected, deadline.time_since_epoch().count());
}

bool InstanceRace::over() const {
  const Clock::rep deadline = deadline_.load(std::memory_order_relaxed);
  return deadline != kNone && Clock::now().time_since_epoch().count() >= deadline;
}

double InstanceRace::secondsLeft() const {
  const Clock::rep deadline = deadline_.load(std::memory_order_relaxed);
  if (deadline == kNone) return std::numeric_limits<double>::infinity();
  const auto left = Clock::time_point(Clock::duration(deadline)) - Clock::now();
  return std::max(0.0, std::chrono::duration<double>(left).count());
}

std::optional<InstanceRace::Leader> InstanceRace::leader(const ompl::base::SpaceInformationPtr& si) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (!leader_) return std::nullopt;
  Leader copy{leader_->instance, leader_->value, ompl::geometric::PathGeometric(si),
              leader_->improvementSeconds};
  for (std::size_t i = 0; i < leader_->path.getStateCount(); ++i) copy.path.append(leader_->path.getState(i));
  return copy;
}

}  // namespace rmpd
