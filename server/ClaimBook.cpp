#include "server/ClaimBook.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

#include "server/Rendezvous.h"

namespace rmpd {

ClaimBook::ClaimBook(std::string selfId, Timing timing, std::size_t capacity)
    : selfId_(std::move(selfId)), timing_(timing), capacity_(std::max<std::size_t>(capacity, 1)) {}

void ClaimBook::watch(msg::PlanRequest request, Clock::time_point received, const std::string& expected) {
  const RequestKey key{request.clientId, request.requestId};
  std::string claimedBy;
  Clock::time_point claimedAt = received;
  if (const auto it = early_.find(key); it != early_.end()) {
    const EarlyClaim early = it->second;
    early_.erase(it);
    if (early.answered) return;  // answered before it reached this server: nothing to watch
    claimedBy = early.serverId;
    claimedAt = early.at;
  }
  Watched entry{std::move(request), received, expected, claimedBy, claimedAt, received + timing_.claimTimeout, {}};
  if (!watched_.insert_or_assign(key, std::move(entry)).second) return;  // a re-sent key: the latest counts
  arrivalOrder_.push_back(key);
  while (watched_.size() > capacity_ && !arrivalOrder_.empty()) {
    if (watched_.erase(arrivalOrder_.front()) > 0) ++dropped_;
    arrivalOrder_.pop_front();
  }
  // Keys answered long ago pile up behind a long-running one: rebuild now and then.
  if (arrivalOrder_.size() > 2 * capacity_) {
    std::deque<RequestKey> kept;
    for (const auto& k : arrivalOrder_)
      if (watched_.count(k) > 0) kept.push_back(k);
    arrivalOrder_.swap(kept);
  }
}

void ClaimBook::claimed(const msg::Claim& claim, Clock::time_point now) {
  const RequestKey key{claim.clientId, claim.requestId};
  const bool answered = claim.state == msg::Claim::State::ANSWERED;
  if (const auto it = watched_.find(key); it != watched_.end()) {
    if (answered)
      watched_.erase(it);
    else {
      it->second.claimedBy = claim.serverId;
      it->second.claimedAt = now;
    }
    return;
  }
  expireEarlyClaims(now);
  auto [it, added] = early_.insert_or_assign(key, EarlyClaim{claim.serverId, answered, now});
  (void)it;
  if (added) earlyOrder_.emplace_back(now, key);
  while (early_.size() > capacity_ && !earlyOrder_.empty()) {
    early_.erase(earlyOrder_.front().second);
    earlyOrder_.pop_front();
  }
}

void ClaimBook::forget(const RequestKey& key) { watched_.erase(key); }

bool ClaimBook::plannerLost(const Watched& entry, const FleetView& fleet, Clock::time_point now) const {
  if (entry.claimedBy.empty()) return now >= entry.claimDeadline;
  if (const auto lostFor = fleet.lostFor(entry.claimedBy, now)) return *lostFor >= timing_.lossSettle;
  const auto incarnation = fleet.incarnationStart(entry.claimedBy);
  return incarnation && *incarnation > entry.claimedAt;
}

std::vector<ClaimBook::TakeOver> ClaimBook::takeOvers(const FleetView& fleet, Clock::time_point now) {
  std::vector<TakeOver> mine;
  for (auto it = watched_.begin(); it != watched_.end();) {
    Watched& entry = it->second;
    // Its planner had the whole budget and a claim memory more: the answer's claim passed this server
    // by (it joined between the two), and the request was answered.
    const double budget = std::isfinite(entry.request.timeBudget) ? std::max(entry.request.timeBudget, 0.0) : 0.0;
    if (now - entry.received > std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(budget)) +
                                   timing_.claimMemory) {
      it = watched_.erase(it);
      continue;
    }
    if (!plannerLost(entry, fleet, now)) {
      ++it;
      continue;
    }
    const std::string failed = entry.claimedBy.empty() ? entry.expected : entry.claimedBy;
    if (std::find(entry.lost.begin(), entry.lost.end(), failed) == entry.lost.end()) entry.lost.push_back(failed);
    std::vector<std::string> candidates = fleet.candidates(entry.request.scene, now);
    std::erase_if(candidates, [&](const std::string& id) {
      return std::find(entry.lost.begin(), entry.lost.end(), id) != entry.lost.end();
    });
    // This server is always live to itself; it is never among the lost (it never claimed the request).
    if (std::find(candidates.begin(), candidates.end(), selfId_) == candidates.end()) candidates.push_back(selfId_);
    const std::string successor = rendezvousOwner(it->first, candidates);
    if (successor == selfId_) {
      mine.push_back(TakeOver{std::move(entry.request), entry.received, std::move(entry.lost)});
      it = watched_.erase(it);
      continue;
    }
    spdlog::debug("request {}: {} lost it, {} is to plan it", it->first.str(), failed, successor);
    entry.expected = successor;
    entry.claimedBy.clear();
    entry.claimDeadline = now + timing_.claimTimeout;
    ++it;
  }
  return mine;
}

void ClaimBook::expireEarlyClaims(Clock::time_point now) {
  while (!earlyOrder_.empty() && now - earlyOrder_.front().first > timing_.claimMemory) {
    const auto& [time, key] = earlyOrder_.front();
    if (const auto it = early_.find(key); it != early_.end() && it->second.at == time) early_.erase(it);
    earlyOrder_.pop_front();
  }
}

}  // namespace rmpd
