#pragma once

#include <chrono>
#include <cstddef>
#include <deque>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "idl/Messages.h"
#include "server/FleetView.h"
#include "server/RequestKey.h"

namespace rmpd {

/** The requests this server received but another server plans: kept until that server announces
 * the answer (a CLAIM_ANSWERED), so that a survivor plans them again when it dies. Every server
 * reads every request, so each survivor holds the same entries and picks the same successor by
 * rendezvous hashing over the live candidates, less the servers that already failed the request.
 *
 * A request changes hands when the server expected to plan it
 * - claimed it and then stopped being live for `lossSettle` (long enough for an answer it published
 *   just before to arrive), or restarted under the same id (a new incarnation knows nothing of it), or
 * - never claimed it within `claimTimeout` of its receipt (the server named in `server` is unknown or
 *   gone, or it never received the request).
 * Claims that arrive before their request (different topics: DDS does not order them) are
 * remembered for `claimMemory`. Bounded: beyond `capacity` entries the oldest is forgotten, with a
 * count (dropped()). Not thread safe: the server's receive thread owns it. */
class ClaimBook {
 public:
  using Clock = std::chrono::steady_clock;

  struct Timing {
    Clock::duration claimTimeout = std::chrono::seconds(2);
    Clock::duration lossSettle = std::chrono::milliseconds(500);
    Clock::duration claimMemory = std::chrono::seconds(60);
  };

  /** A request this server is to plan now, with the servers that failed it. */
  struct TakeOver {
    msg::PlanRequest request;
    Clock::time_point received;
    std::vector<std::string> lost;  ///< the servers that held it before, in order
  };

  ClaimBook(std::string selfId, Timing timing, std::size_t capacity = 100'000);

  /** `request` arrived and `expected` (another server) is to plan it. */
  void watch(msg::PlanRequest request, Clock::time_point received, const std::string& expected);
  /** Another server's claim. */
  void claimed(const msg::Claim& claim, Clock::time_point now);
  /** The request was cancelled (its planner answers CANCELLED) or is planned here now. */
  void forget(const RequestKey& key);
  bool watching(const RequestKey& key) const { return watched_.count(key) > 0; }

  /** The watched requests whose planner was lost and whose successor is this server; they leave the
   * book. Those whose successor is another server wait for its claim, as above. */
  std::vector<TakeOver> takeOvers(const FleetView& fleet, Clock::time_point now);

  std::size_t size() const { return watched_.size(); }
  std::size_t dropped() const { return dropped_; }

 private:
  struct Watched {
    msg::PlanRequest request;
    Clock::time_point received;
    std::string expected;                ///< the server that is to claim it
    std::string claimedBy;               ///< the server that did (empty: none yet)
    Clock::time_point claimedAt;         ///< when its claim arrived
    Clock::time_point claimDeadline;     ///< when `expected` has not claimed it by then, it is passed on
    std::vector<std::string> lost;       ///< servers that failed it, in order
  };
  struct EarlyClaim {
    std::string serverId;
    bool answered = false;
    Clock::time_point at;
  };

  bool plannerLost(const Watched& entry, const FleetView& fleet, Clock::time_point now) const;
  void expireEarlyClaims(Clock::time_point now);

  std::string selfId_;
  Timing timing_;
  std::size_t capacity_;
  std::map<RequestKey, Watched> watched_;
  std::deque<RequestKey> arrivalOrder_;  // for the capacity bound; may hold keys no longer watched
  std::map<RequestKey, EarlyClaim> early_;
  std::deque<std::pair<Clock::time_point, RequestKey>> earlyOrder_;
  std::size_t dropped_ = 0;
};

}  // namespace rmpd
