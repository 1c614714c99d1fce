#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "idl/Messages.h"

namespace rmpd {

/** The servers a client knows of, as their ServerStatus samples tell: which are alive, which scenes
 * each holds, how loaded each is. Not thread safe: the Client guards it with its own mutex. */
class ServerDirectory {
 public:
  using Clock = std::chrono::steady_clock;

  /** A status sample of a live server, received at `now`. */
  void seen(msg::ServerStatus status, Clock::time_point now);
  /** The server's instance is gone (disposed, or its writer lost its liveliness). */
  void lost(const std::string& serverId);
  /** Forgets the servers whose last status is older than `staleAfter` at `now`. */
  void forgetStale(Clock::time_point now, Clock::duration staleAfter);

  bool empty() const { return servers_.empty(); }
  std::size_t size() const { return servers_.size(); }
  /** Whether a known server lists a peer whose status this client has not seen (nor seen lost):
   * a server it has not discovered yet, which would miss a request written now. */
  bool hasUndiscoveredPeers() const;
  /** Every known server's last status, ordered by server id. */
  std::vector<msg::ServerStatus> statuses() const;

  /** The status of a server that lists `scene` at `version` or above, ready; nothing when none does. */
  std::optional<msg::ServerStatus> holdingReady(const std::string& scene, std::uint64_t version) const;
  /** When a server reported it refused `scene`@`version`: which one, and its reason, in words. */
  std::optional<std::string> rejection(const std::string& scene, std::uint64_t version) const;
  /** The larger of `atLeast` and one more than the highest version any server lists for `scene`. */
  std::uint64_t nextSceneVersion(const std::string& scene, std::uint64_t atLeast) const;

  /** "Power of two choices" (Mitzenmacher 2001): of two servers drawn at random among those holding
   * the request's scene ready, the one with fewer requests per worker thread, counting those this
   * client sent it since its last status (which this call counts for the one it picks). Empty when
   * no server holds the scene: the servers then assign the request among themselves. */
  std::string pick(const msg::PlanRequest& request, std::mt19937_64& random);

  /** What each server lists for `scene`, in words, for an error message. */
  std::string describe(const std::string& scene) const;

 private:
  struct Entry {
    msg::ServerStatus status;
    Clock::time_point lastSeen;
    unsigned sentSinceStatus = 0;  ///< requests this client sent the server since `status`
  };
  std::map<std::string, Entry> servers_;
  std::set<std::string> lost_;  ///< servers seen leaving, not back since and still listed as a peer
};

}  // namespace rmpd
