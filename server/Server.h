#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "idl/DdsReader.h"
#include "idl/DdsWaitSet.h"
#include "idl/DdsWriter.h"
#include "idl/PublicationPartitions.h"
#include "server/ClaimBook.h"
#include "server/ClaimPublisher.h"
#include "server/FeedbackPublisher.h"
#include "server/FleetView.h"
#include "server/PlanService.h"
#include "server/RequestQueue.h"
#include "server/RequestTracker.h"
#include "server/ResultPublisher.h"
#include "server/SceneStore.h"
#include "server/ServerOptions.h"
#include "server/StatusPublisher.h"
#include "server/WorkerPool.h"

namespace rmpd {

/** rmpd-server: one DDS participant; its receive loop takes scenes (to the SceneStore), requests (to
 * the RequestQueue, or answered at once when malformed or over capacity) and cancels (to the
 * RequestTracker and the queue); the WorkerPool plans; ResultPublisher and StatusPublisher write.
 *
 * In a fleet (several servers on the domain) every server reads every request (each lists the others
 * it sees in its status, and a client waits until it has matched them all) and exactly one plans
 * it: the one named in `server`, else the rendezvous-hash owner among the live servers holding the
 * scene ready (FleetView). The others keep it in their ClaimBook until its planner announces the
 * answer, and the successor plans it again when the planner dies or never claims it.
 * Members are declared in construction order; the destructor shuts down in the right order first. */
class Server {
 public:
  explicit Server(const ServerOptions& options);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  /** Serves until `stop` becomes true (e.g. set by a signal handler), then shuts down: queued
   * requests and those still running are handed to the other live servers (withdrawn, and planned
   * again by a survivor once this server's status is disposed) or, when it is alone, answered
   * SERVER_ERROR "shutting down". */
  void run(const std::atomic<bool>& stop);

  const std::string& serverId() const { return serverId_; }

 private:
  void takeScenes();
  void takeStatuses();
  /** Updates the peers this server's status lists (the other live servers) and publishes the
   * status at once when they changed. */
  void listPeers(FleetView::Clock::time_point now);
  void takeClaims();
  void takeRequests();
  void takeCancels();
  void takeOverLostRequests();
  /** The server that is to plan `request` as this server sees the fleet now. */
  std::string plannerOf(const msg::PlanRequest& request, FleetView::Clock::time_point now) const;
  /** Checks, queues or answers an admitted request (the receive path and the take-over path). */
  void enqueue(PendingRequest pending);
  void republish(const msg::Scene& scene);
  /** Whether the writer of a request or cancel naming `clientId` may act for it (dds::mayActFor);
   * logs the refusal (`what` and `requestId` name the sample) when it may not. */
  bool writtenByItsClient(dds_instance_handle_t publication, const std::string& clientId, const char* what,
                          std::uint64_t requestId);
  msg::ServerStatus status() const;
  void shutdown();

  ServerOptions options_;
  std::string serverId_;
  std::uint64_t incarnation_;
  dds::Participant participant_;
  dds::Topic<msg::Scene> sceneTopic_;
  dds::Topic<msg::PlanRequest> requestTopic_;
  dds::Topic<msg::Cancel> cancelTopic_;
  dds::Topic<msg::Claim> claimTopic_;
  dds::Topic<msg::ServerStatus> statusTopic_;
  dds::PublicationPartitions requestWriters_;  // of requests and cancels: whom each may act for
  dds::Reader<msg::Scene> sceneReader_;
  dds::Reader<msg::PlanRequest> requestReader_;
  dds::Reader<msg::Cancel> cancelReader_;
  dds::Reader<msg::Claim> claimReader_;
  dds::Reader<msg::ServerStatus> statusReader_;
  std::mutex sceneWriterMutex_;
  std::unique_ptr<dds::Writer<msg::Scene>> sceneWriter_;  // only with options.republishScenes
  ResultPublisher results_;
  FeedbackPublisher feedback_;
  ClaimPublisher claimPublisher_;
  FleetView fleet_;
  ClaimBook claims_;
  RequestTracker tracker_;
  ReplyContext context_;
  RequestQueue queue_;
  StatusPublisher status_;
  SceneStore store_;
  PlanService service_;
  WorkerPool pool_;
  dds::WaitSet waitSet_;
  dds::ReadCondition scenesReady_;
  dds::ReadCondition requestsReady_;
  dds::ReadCondition cancelsReady_;
  dds::ReadCondition claimsReady_;
  dds::ReadCondition statusesReady_;
  std::atomic<bool> selfChanged_{true};  // the store's scene list changed (builder thread)
  // The other live servers as the receive thread last saw them; the status thread lists them in
  // this server's status, so that a client that found this server first waits for them too.
  mutable std::mutex peersMutex_;
  std::vector<std::string> peers_;
  FleetView::Clock::time_point lastSelfStatus_{};
  FleetView::Clock::time_point lastTakeOverSweep_{};
  bool shutDown_ = false;
};

}  // namespace rmpd
