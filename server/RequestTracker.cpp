#include "server/RequestTracker.h"

namespace rmpd {

RequestTracker::RequestTracker(std::chrono::seconds earlyCancelMemory, std::size_t maxEarlyCancels)
    : earlyCancelMemory_(earlyCancelMemory), maxEarlyCancels_(maxEarlyCancels) {}

bool RequestTracker::admit(const RequestKey& key, std::shared_ptr<RequestControl> control) {
  const std::lock_guard lock(mutex_);
  if (!inFlight_.emplace(key, std::move(control)).second) return false;
  ++perClient_[key.clientId];
  return true;
}

void RequestTracker::release(const RequestKey& key) {
  const std::lock_guard lock(mutex_);
  if (inFlight_.erase(key) == 0) return;
  if (const auto it = perClient_.find(key.clientId); it != perClient_.end() && --it->second == 0) perClient_.erase(it);
}

std::size_t RequestTracker::inFlightFor(const std::string& clientId) const {
  const std::lock_guard lock(mutex_);
  const auto it = perClient_.find(clientId);
  return it == perClient_.end() ? 0 : it->second;
}

bool RequestTracker::cancel(const RequestKey& key) {
  const std::lock_guard lock(mutex_);
  if (const auto it = inFlight_.find(key); it != inFlight_.end()) {
    it->second->cancelled = true;
    return true;
  }
  const auto now = Clock::now();
  expireEarlyCancels(now);
  if (earlyCancels_.emplace(key, now).second) earlyCancelOrder_.emplace_back(now, key);
  // Bounded: a client cancelling requests it never sends must not grow the server without limit.
  while (earlyCancelOrder_.size() > maxEarlyCancels_) {
    const auto& [time, oldest] = earlyCancelOrder_.front();
    if (const auto it = earlyCancels_.find(oldest); it != earlyCancels_.end() && it->second == time)
      earlyCancels_.erase(it);
    earlyCancelOrder_.pop_front();
  }
  return false;
}

bool RequestTracker::takeEarlyCancel(const RequestKey& key) {
  const std::lock_guard lock(mutex_);
  expireEarlyCancels(Clock::now());
  return earlyCancels_.erase(key) > 0;
}

void RequestTracker::shutdownAll(bool handOver) {
  const std::lock_guard lock(mutex_);
  for (auto& [key, control] : inFlight_) {
    control->handedOver = handOver;
    control->shuttingDown = true;
  }
}

std::size_t RequestTracker::inFlight() const {
  const std::lock_guard lock(mutex_);
  return inFlight_.size();
}

void RequestTracker::expireEarlyCancels(Clock::time_point now) {
  while (!earlyCancelOrder_.empty() && now - earlyCancelOrder_.front().first > earlyCancelMemory_) {
    const auto& [time, key] = earlyCancelOrder_.front();
    // Only drop the map entry if it is this one (a taken-then-re-added cancel has a newer time).
    if (const auto it = earlyCancels_.find(key); it != earlyCancels_.end() && it->second == time) earlyCancels_.erase(it);
    earlyCancelOrder_.pop_front();
  }
}

}  // namespace rmpd
