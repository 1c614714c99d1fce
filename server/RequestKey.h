#pragma once

#include <atomic>
#include <compare>
#include <cstdint>
#include <string>

namespace rmpd {

/** A request's identity on the wire: the PlanRequest topic's key. */
struct RequestKey {
  std::string clientId;
  std::uint64_t requestId = 0;

  auto operator<=>(const RequestKey&) const = default;
  /** "client#42", as the log lines print it. */
  std::string str() const { return clientId + "#" + std::to_string(requestId); }
};

/** Why a request should stop early; shared by the receive thread (Cancel, shutdown) and the worker
 * that plans it, whose PlannerTerminationCondition reads it from every planner thread. */
struct RequestControl {
  std::atomic<bool> cancelled{false};     ///< the client sent a Cancel
  std::atomic<bool> shuttingDown{false};  ///< the server is stopping
  /// The server is stopping and other servers are live: the request is withdrawn, not answered,
  /// and a survivor plans it (shuttingDown is set too).
  std::atomic<bool> handedOver{false};

  bool stopRequested() const { return cancelled.load() || shuttingDown.load(); }
};

}  // namespace rmpd
