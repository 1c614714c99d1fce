#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "idl/Messages.h"

namespace rmpd {

/** The servers of the fleet as this server sees them, from their ServerStatus samples (its own
 * included, fed directly): who is live, since when, and which scenes each holds ready. The
 * assignment of requests (rendezvous hashing) runs over `candidates()`, so every server that sees
 * the same statuses picks the same server for a request.
 *
 * A server counts as a candidate only once it has been live for `joinDelay`: a server that has just
 * started may not yet have matched every client's request writer, and a request it never received
 * must not be assigned to it. A server is live from its first status until its instance is disposed
 * (clean exit), loses liveliness (death), goes quiet for `staleAfter`, or reappears with another
 * incarnation (a restart within the lease: what the old one held is lost). Not thread safe: the
 * server's receive thread owns it. */
class FleetView {
 public:
  using Clock = std::chrono::steady_clock;

  struct Timing {
    Clock::duration joinDelay = std::chrono::seconds(1);
    Clock::duration staleAfter = std::chrono::seconds(9);
  };

  explicit FleetView(Timing timing);

  /** A live status (this server's own too). */
  void seen(const msg::ServerStatus& status, Clock::time_point now);
  /** The server's status instance was disposed or lost its writer. */
  void lost(const std::string& serverId, Clock::time_point now);

  bool isLive(const std::string& serverId, Clock::time_point now) const;
  /** When the server's current incarnation was first seen (a restart under the same id begins a
   * new one); nullopt when it was never seen. */
  std::optional<Clock::time_point> incarnationStart(const std::string& serverId) const;
  /** How long ago the server stopped being live; nullopt while it is live or when it was never seen. */
  std::optional<Clock::duration> lostFor(const std::string& serverId, Clock::time_point now) const;

  /** The servers a request on `scene` may be assigned to, ordered by id: the joined live servers
   * that hold `scene` ready; when none does, every joined live server (one of them answers
   * UNKNOWN_SCENE or waits for the scene); when none has joined yet, every live one. */
  std::vector<std::string> candidates(const std::string& scene, Clock::time_point now) const;

  /** The live servers' latest statuses, ordered by id. */
  std::vector<msg::ServerStatus> live(Clock::time_point now) const;

 private:
  struct Member {
    msg::ServerStatus status;
    Clock::time_point joined;    ///< first status of this incarnation
    Clock::time_point lastSeen;
    std::optional<Clock::time_point> lostAt;
  };

  bool live(const Member& member, Clock::time_point now) const;

  Timing timing_;
  std::map<std::string, Member> members_;
};

}  // namespace rmpd
