#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <future>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "client/RequestCounts.h"
#include "common/core/SceneDescription.h"
#include "idl/Messages.h"

namespace rmpd {

/** No server was discovered, or none did what was asked (acknowledge a scene, answer a request)
 * in time. Its message says what was waited for and for how long. */
class ServiceUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/** A server refused a scene upload (malformed, or its collision structures could not be built);
 * the message is the server's reason. */
class SceneRejected : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/** A client of rmpd servers on one DDS domain: what robots and the `rmpd` CLI link.
 *
 * - Results: the client subscribes to PlanResult in its own partition "rmpd.client.<clientId>", so it
 *   receives only its own results, and writes its requests and cancels in "rmpd.request.<clientId>"
 *   (with DDS Security the only one its permissions grant, so servers know who sent them). Request
 *   ids increase monotonically from the construction time in microseconds: never reused under one
 *   client id, even by a client restarted under it.
 * - Discovery: nothing is sent before a server is known (its ServerStatus seen alive and the
 *   request reader matched, and every live server's request reader within 2 s more, so that each
 *   can take the request over); that wait is bounded by Options::discoveryTimeout and ends with
 *   ServiceUnavailable.
 * - Fleet: a request without `server` goes to the less loaded of two servers holding its scene
 *   (Options::spreadLoad). When its server dies, another plans it (rmpd.idl, "Fleet"): the future
 *   just completes later, with that server's result.
 * - Every submitted request's future becomes ready exactly once: with a server's PlanResult, or
 *   with ServiceUnavailable when no result came within the request's budget plus Options::replyGrace
 *   or when every server died meanwhile. A result that arrives twice is dropped and counted
 *   (statistics().duplicates) — the load generator checks that it stays 0.
 *
 * Thread safe: every method may be called from any thread. */
class Client {
 public:
  struct Options {
    int domain = 0;
    std::string clientId;            ///< empty = host name, process id and a random suffix
    std::string configFile;          ///< a Cyclone XML file; empty = CYCLONEDDS_URI as usual
    /// A DDS Security identity directory (deploy/security/make-pki.sh); the client id is then the
    /// identity's name unless clientId says otherwise. Empty = no security.
    std::string securityDir;
    double discoveryTimeout = 10.0;  ///< seconds to wait for a server before sending
    double replyGrace = 10.0;        ///< seconds beyond a request's budget before giving up on it
    /// A request without `server` goes to the less loaded of two servers drawn among those holding
    /// its scene (by their ServerStatus); false leaves `server` empty and the servers assign it.
    bool spreadLoad = true;
  };

  using Statistics = RequestCounts;

  struct PendingPlan {
    std::uint64_t requestId = 0;
    std::future<msg::PlanResult> result;
  };

  explicit Client(Options options);
  ~Client();
  Client(const Client&) = delete;
  Client& operator=(const Client&) = delete;

  const std::string& clientId() const;

  /** The servers alive now (possibly none), ordered by server id. */
  std::vector<msg::ServerStatus> servers() const;

  /** Blocks until at least one server is alive and the request path to it is matched; returns the
   * servers alive then. Throws ServiceUnavailable after `timeout`. */
  std::vector<msg::ServerStatus> waitForServers(std::chrono::duration<double> timeout) const;

  /** Validates `scene` (std::invalid_argument naming the problem) and publishes it as `version` on
   * the TRANSIENT_LOCAL Scene topic. Does not wait for a server: one that starts later while this
   * client lives still receives it. The sample stays available only while this client lives, so a
   * short-lived publisher calls waitForScene() before it exits (a server then holds it durably). */
  void putScene(const SceneDescription& scene, std::uint64_t version);

  /** Blocks until some server lists `name` at `version` or above, ready; returns that server's
   * status. Throws SceneRejected as soon as a server reports it refused `name`@`version` (with its
   * reason), and ServiceUnavailable after `timeout`, saying what the servers do list for `name`. */
  msg::ServerStatus waitForScene(const std::string& name, std::uint64_t version,
                                 std::chrono::duration<double> timeout) const;

  /** The version scheme of `scene put`: the current time in milliseconds since the Unix epoch, or
   * one more than the highest version any alive server lists for `name` when that is larger. So a
   * re-put always replaces the scene, even right after a server restart from its state dir, and
   * versions stay readable as dates. */
  std::uint64_t nextSceneVersion(const std::string& name) const;

  /** Told each PlanFeedback event of a streaming request while it is planned: on the client's
   * receive thread, in order, never after the request's result; it should return quickly and not
   * wait on this client. */
  using FeedbackCallback = std::function<void(const msg::PlanFeedback&)>;

  /** Sends `request` with this client's id and the next request id (both overwritten). Waits for a
   * server first; throws ServiceUnavailable when none appears. With `onFeedback`, the request asks
   * for streaming (streamFeedback) and the client subscribes to its feedback on first use: events
   * published before that subscription is discovered are missed (rmpd.idl), the result never is. */
  PendingPlan submit(msg::PlanRequest request, FeedbackCallback onFeedback = {});
  std::future<msg::PlanResult> plan(msg::PlanRequest request, FeedbackCallback onFeedback = {}) {
    return submit(std::move(request), std::move(onFeedback)).result;
  }

  /** Asks the servers to stop request `requestId` of this client; its future then completes with
   * CANCELLED (or with the result it had already reached). Unknown ids are ignored by the server. */
  void cancel(std::uint64_t requestId);

  Statistics statistics() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

/** host name, process id and 8 random hex digits: unique per process, readable in server logs. */
std::string makeClientId();

}  // namespace rmpd
