#include "server/Server.h"

#include <spdlog/spdlog.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "common/problems/ProblemBuilder.h"
#include "idl/CoreConversions.h"
#include "idl/RequestFailure.h"
#include "server/Rendezvous.h"
#include "server/ServerIdentity.h"

namespace rmpd {

namespace {

/** The state directory must be usable before anything is accepted: a scene that cannot be
 * persisted would be refused later, for a reason that is not the client's. */
const std::string& usableStateDir(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw std::runtime_error("state directory '" + dir + "' cannot be created: " + ec.message());
  const auto probe = std::filesystem::path(dir) / ".rmpd-write-probe";
  if (!std::ofstream(probe).put('x')) throw std::runtime_error("state directory '" + dir + "' is not writable");
  std::filesystem::remove(probe, ec);
  return dir;
}

dds::ReaderOptions ignoringLocal() {
  dds::ReaderOptions options;
  options.ignoreLocal = true;
  return options;
}

/** Every client's request partition; and, without DDS Security, the default partition of clients
 * built before request partitions (a secured server's permissions grant it no reader there). */
dds::ReaderOptions everyClientsRequests(bool secured) {
  dds::ReaderOptions options;
  options.partitions = {dds::kEveryRequestPartition};
  if (!secured) options.partitions.emplace_back("");
  return options;
}

std::string listed(const std::vector<std::string>& partitions) {
  std::string out;
  for (const auto& partition : partitions) out += (out.empty() ? "'" : ", '") + partition + "'";
  return out;
}

constexpr dds::WaitToken kScenes = 1;
constexpr dds::WaitToken kRequests = 2;
constexpr dds::WaitToken kCancels = 3;
constexpr dds::WaitToken kClaims = 4;
constexpr dds::WaitToken kStatuses = 5;

// How often the watched requests are checked for a lost planner: well below the claim timeout and
// the loss settle time, so that a take-over is late by at most this.
constexpr auto kTakeOverSweepPeriod = std::chrono::milliseconds(100);

// Below this much of its budget left, a request taken over from a lost server is answered
// SERVER_LOST rather than planned: no planner finds and post-processes a path in less.
constexpr double kMinReplanSeconds = 0.25;

std::uint64_t randomIncarnation() {
  std::random_device entropy;
  return (static_cast<std::uint64_t>(entropy()) << 32) ^ entropy();
}

FleetView::Timing fleetTiming() {
  FleetView::Timing timing;
  // Quiet for three leases: gone even if no liveliness event came (the client uses the same).
  timing.staleAfter = 3 * dds::kStatusLease;
  return timing;
}

std::string joined(const std::vector<std::string>& ids) {
  std::string out;
  for (const auto& id : ids) out += (out.empty() ? "" : ", ") + id;
  return out;
}

std::size_t triangles(const SceneDescription& d) {
  std::size_t n = d.environment.triangles.size();
  for (const auto& part : d.robot) n += part.triangles.size();
  return n;
}

}  // namespace

Server::Server(const ServerOptions& options)
    : options_(options),
      serverId_(options.serverId.empty() ? persistentServerId(options.stateDir) : options.serverId),
      incarnation_(randomIncarnation()),
      participant_(options.domain, options.configFile, options.securityDir),
      sceneTopic_(participant_),
      requestTopic_(participant_),
      cancelTopic_(participant_),
      claimTopic_(participant_),
      statusTopic_(participant_),
      requestWriters_(participant_, {requestTopic_.name(), cancelTopic_.name()}),
      // A server's own re-published scenes must not come back to it as new offers.
      sceneReader_(participant_, sceneTopic_, ignoringLocal()),
      requestReader_(participant_, requestTopic_, everyClientsRequests(!options.securityDir.empty())),
      cancelReader_(participant_, cancelTopic_, everyClientsRequests(!options.securityDir.empty())),
      claimReader_(participant_, claimTopic_, ignoringLocal()),
      statusReader_(participant_, statusTopic_, ignoringLocal()),
      sceneWriter_(options.republishScenes ? std::make_unique<dds::Writer<msg::Scene>>(participant_, sceneTopic_)
                                           : nullptr),
      results_(participant_),
      feedback_(participant_, serverId_),
      claimPublisher_(participant_, serverId_, results_),
      fleet_(fleetTiming()),
      claims_(serverId_, ClaimBook::Timing{}),
      context_{serverId_, claimPublisher_, tracker_},
      queue_(options.queueCapacity),
      status_(participant_, [this] { return status(); }),
      store_(usableStateDir(options.stateDir), buildProblem,
             SceneStore::Listeners{[this](const msg::Scene& scene) { republish(scene); },
                                   [this] {
                                     selfChanged_ = true;
                                     status_.poke();
                                   }},
             SceneStore::Limits{options.maxTriangles, options.maxScenes, options.maxSceneBytes}),
      service_(store_, requestLimits(options), &feedback_),
      pool_(options.threads, queue_, service_),
      waitSet_(participant_),
      scenesReady_(sceneReader_),
      requestsReady_(requestReader_),
      cancelsReady_(cancelReader_),
      claimsReady_(claimReader_),
      statusesReady_(statusReader_) {
  waitSet_.attach(scenesReady_.handle(), kScenes);
  waitSet_.attach(requestsReady_.handle(), kRequests);
  waitSet_.attach(cancelsReady_.handle(), kCancels);
  waitSet_.attach(claimsReady_.handle(), kClaims);
  waitSet_.attach(statusesReady_.handle(), kStatuses);
  const std::size_t stored = store_.loadPersisted();
  status_.start();
  spdlog::info("{} serving on domain {}: {} worker threads planning on {} cores, queue capacity {}, state dir '{}' ({} stored scenes), {}, {}",
               serverId_, options.domain, options.threads, options.cores, options.queueCapacity, options.stateDir, stored,
               options.configFile.empty() ? "Cyclone config from CYCLONEDDS_URI" : "Cyclone config " + options.configFile,
               options.securityDir.empty() ? "no DDS Security" : "DDS Security as " + options.securityDir);
}

Server::~Server() { shutdown(); }

void Server::run(const std::atomic<bool>& stop) {
  while (!stop.load()) {
    // A short timeout rather than a guard condition: the stop flag is set from a signal handler,
    // where no Cyclone call is allowed.
    waitSet_.wait(std::chrono::milliseconds(100));
    takeScenes();
    takeStatuses();
    takeClaims();
    takeRequests();
    takeCancels();
    // A sweep of every watched request: on a clock, not on every wake of a loaded receive loop.
    if (const auto now = FleetView::Clock::now(); now - lastTakeOverSweep_ >= kTakeOverSweepPeriod) {
      lastTakeOverSweep_ = now;
      takeOverLostRequests();
    }
  }
  spdlog::info("{} stopping", serverId_);
  shutdown();
}

void Server::takeScenes() {
  for (auto& sample : sceneReader_.take(8)) {
    if (!sample.validData) continue;  // a publisher left or disposed: the server keeps what it has
    const std::string name = sample.message.description.name;
    const std::uint64_t version = sample.message.version;
    if (!sample.error.empty()) {
      spdlog::warn("scene '{}'@{} rejected: {}", name, version, sample.error);
      store_.reject(name, version, sample.error);
      continue;
    }
    const std::size_t count = triangles(sample.message.description);
    std::string reason;
    switch (store_.offer(std::move(sample.message), &reason, sample.wireBytes)) {
      case SceneStore::Offer::ACCEPTED:
        spdlog::info("scene '{}'@{} received ({} triangles), building", name, version, count);
        break;
      case SceneStore::Offer::STALE:
        spdlog::debug("scene '{}'@{} ignored: this version or a newer one is held", name, version);
        break;
      case SceneStore::Offer::REJECTED:
        spdlog::warn("scene '{}'@{} rejected: {}", name, version, reason);
        break;
    }
  }
}

void Server::takeStatuses() {
  const auto now = FleetView::Clock::now();
  bool fleetChanged = false;
  for (const auto& sample : statusReader_.take(64)) {
    fleetChanged = true;
    // Its own status comes from status() below; another process under the same id (a configuration
    // error) cannot be told apart on the wire.
    if (sample.message.serverId == serverId_) continue;
    if (sample.instanceState != dds::InstanceState::ALIVE) {
      fleet_.lost(sample.message.serverId, now);
      spdlog::info("server {} left the fleet ({})", sample.message.serverId,
                   sample.instanceState == dds::InstanceState::DISPOSED ? "stopped" : "lost");
    } else if (sample.validData && sample.error.empty()) {
      if (!fleet_.isLive(sample.message.serverId, now)) spdlog::info("server {} joined the fleet", sample.message.serverId);
      fleet_.seen(sample.message, now);
    }
  }
  // This server is always live to itself, with the scenes it holds: refreshed when the store says
  // they changed (the view uses only the scene list and the incarnation), and once a status period.
  if (selfChanged_.exchange(false) || now - lastSelfStatus_ >= dds::kStatusPeriod) {
    lastSelfStatus_ = now;
    fleet_.seen(status(), now);
    fleetChanged = true;  // also: a server gone quiet is no longer live, with no sample to say so
  }
  if (fleetChanged) listPeers(now);
}

void Server::listPeers(FleetView::Clock::time_point now) {
  std::vector<std::string> peers;
  for (const msg::ServerStatus& member : fleet_.live(now))
    if (member.serverId != serverId_) peers.push_back(member.serverId);
  {
    const std::lock_guard lock(peersMutex_);
    if (peers == peers_) return;
    peers_ = std::move(peers);
  }
  status_.poke();
}

void Server::takeClaims() {
  const auto now = FleetView::Clock::now();
  for (const auto& sample : claimReader_.take(256)) {
    if (!sample.validData || !sample.error.empty()) continue;
    const msg::Claim& claim = sample.message;
    if (claim.serverId == serverId_) continue;
    const RequestKey key{claim.clientId, claim.requestId};
    // Two servers took the same request (they saw the fleet differently for a moment): the one the
    // request names, else the higher rendezvous weight keeps it; the other withdraws it while it is
    // still queued (once running, both answer and the client keeps the first).
    if (claim.state == msg::Claim::State::PLANNING) {
      const auto yields = [&](const PendingRequest& mine) {
        const std::string& named = mine.request().server;
        return named == claim.serverId ||
               (named != serverId_ && rendezvousWeight(key, claim.serverId) > rendezvousWeight(key, serverId_));
      };
      if (auto queued = queue_.remove(key, yields)) {
        claims_.watch(queued->request(), queued->received(), claim.serverId);
        queued->withdraw();
      }
    }
    claims_.claimed(claim, now);
  }
}

std::string Server::plannerOf(const msg::PlanRequest& request, FleetView::Clock::time_point now) const {
  if (!request.server.empty()) return request.server;
  return rendezvousOwner({request.clientId, request.requestId}, fleet_.candidates(request.scene, now));
}

bool Server::writtenByItsClient(dds_instance_handle_t publication, const std::string& clientId, const char* what,
                                std::uint64_t requestId) {
  const std::vector<std::string>* partitions = requestWriters_.of(publication);
  if (partitions == nullptr) {  // discovered after the last refresh (always before its samples arrive)
    requestWriters_.refresh();
    partitions = requestWriters_.of(publication);
  }
  if (partitions != nullptr && dds::mayActFor(*partitions, clientId)) return true;
  spdlog::warn("{} {} for client '{}' ignored: {}", what, requestId, clientId,
               partitions == nullptr ? std::string("its writer was never discovered")
                                     : "it was written in partition " + listed(*partitions) + ", not in '" +
                                           dds::requestPartition(clientId) + "'");
  return false;
}

void Server::takeRequests() {
  requestWriters_.refresh();
  for (auto& sample : requestReader_.take(64)) {
    if (!sample.validData) continue;  // instance-state changes carry no request
    if (!writtenByItsClient(sample.publication, sample.message.clientId, "request", sample.message.requestId)) continue;
    const auto received = PendingRequest::Clock::now();
    // Another server plans it: watched, so that it is planned again if that server is lost. A
    // malformed request is answered BAD_REQUEST at once by its planner; there is nothing to re-plan.
    if (const std::string planner = plannerOf(sample.message, received); planner != serverId_) {
      if (sample.error.empty()) claims_.watch(std::move(sample.message), received, planner);
      continue;
    }
    const RequestKey key{sample.message.clientId, sample.message.requestId};
    claims_.forget(key);
    auto control = std::make_shared<RequestControl>();
    if (!tracker_.admit(key, control)) {
      spdlog::warn("request {} ignored: a request with this key is still in flight", key.str());
      continue;
    }
    claimPublisher_.planning(key);
    results_.prepare(key.clientId);
    if (sample.message.streamFeedback) feedback_.prepare(key.clientId);
    PendingRequest pending(std::move(sample.message), received, std::move(control), context_);
    if (!sample.error.empty()) {
      pending.answer(resultOf(pending.request(), {msg::PlanStatus::BAD_REQUEST, "malformed request: " + sample.error}));
      continue;
    }
    enqueue(std::move(pending));
  }
}

void Server::enqueue(PendingRequest pending) {
  if (tracker_.takeEarlyCancel(pending.key())) {
    pending.answer(resultOf(pending.request(), {msg::PlanStatus::CANCELLED, "cancelled before the request arrived"}));
    return;
  }
  if (const std::size_t mine = tracker_.inFlightFor(pending.key().clientId); mine > options_.maxClientRequests) {
    pending.answer(resultOf(pending.request(), {msg::PlanStatus::OVERLOADED,
                                                "client " + pending.key().clientId + " has " + std::to_string(mine) +
                                                    " requests in flight here, over this server's limit of " +
                                                    std::to_string(options_.maxClientRequests) +
                                                    " per client (rmpd-server --max-client-requests); retry later"}));
    return;
  }
  // Requests that are wrong whatever the scene are answered now, without taking a queue slot.
  try {
    checkRequestFields(pending.request(), requestLimits(options_));
  } catch (...) {
    pending.answer(resultOf(pending.request(), statusOf(std::current_exception())));
    return;
  }
  if (auto refused = queue_.push(std::move(pending))) {
    refused->answer(resultOf(refused->request(),
                             {msg::PlanStatus::OVERLOADED, "the request queue is full (" +
                                                               std::to_string(queue_.capacity()) +
                                                               " requests waiting); retry later"}));
  }
}

void Server::takeOverLostRequests() {
  const auto now = PendingRequest::Clock::now();
  for (auto& takeOver : claims_.takeOvers(fleet_, now)) {
    const RequestKey key{takeOver.request.clientId, takeOver.request.requestId};
    auto control = std::make_shared<RequestControl>();
    if (!tracker_.admit(key, control)) continue;  // it reached this server again meanwhile
    claimPublisher_.planning(key);
    results_.prepare(key.clientId);
    if (takeOver.request.streamFeedback) feedback_.prepare(key.clientId);
    const std::string& named = takeOver.request.server;
    const bool neverSeen = !named.empty() && takeOver.lost.front() == named && !fleet_.lostFor(named, now) &&
                           !fleet_.isLive(named, now);
    const std::string why = neverSeen ? "the server it names, " + named + ", is not on the domain"
                                      : "server " + joined(takeOver.lost) + " was lost before answering";
    PendingRequest pending(std::move(takeOver.request), takeOver.received, std::move(control), context_);
    const double left = std::chrono::duration<double>(pending.deadline() - now).count();
    spdlog::warn("request {} taken over: {}; {:.2f} s of its budget left", key.str(), why, left);
    if (left < kMinReplanSeconds) {
      pending.answer(resultOf(pending.request(), {msg::PlanStatus::SERVER_LOST,
                                                  why + ", with " + std::to_string(std::max(left, 0.0)) +
                                                      " s of the time budget left: too little to plan it again"}));
      continue;
    }
    pending.setNote("planned by " + serverId_ + ": " + why);
    enqueue(std::move(pending));
  }
}

void Server::takeCancels() {
  requestWriters_.refresh();
  for (const auto& sample : cancelReader_.take(64)) {
    if (!sample.validData || !sample.error.empty()) continue;
    if (!writtenByItsClient(sample.publication, sample.message.clientId, "cancel of request",
                            sample.message.requestId))
      continue;
    const RequestKey key{sample.message.clientId, sample.message.requestId};
    const bool inFlight = tracker_.cancel(key);
    // A queued request is answered at once; a running one stops through its termination condition.
    if (auto queued = queue_.remove(key)) {
      queued->answer(resultOf(queued->request(), {msg::PlanStatus::CANCELLED, "cancelled while queued"}));
    } else if (!inFlight) {
      spdlog::debug("cancel {}: no such request in flight (already answered, or not yet arrived)", key.str());
    }
  }
}

void Server::republish(const msg::Scene& scene) {
  if (!sceneWriter_) return;
  const std::lock_guard lock(sceneWriterMutex_);
  sceneWriter_->write(scene);
}

msg::ServerStatus Server::status() const {
  msg::ServerStatus s;
  s.serverId = serverId_;
  s.incarnation = incarnation_;
  s.threads = options_.threads;
  s.cores = options_.cores;
  s.queueDepth = static_cast<unsigned>(queue_.size());
  s.queueCapacity = static_cast<unsigned>(queue_.capacity());
  s.activeRequests = pool_.active();
  s.requestsServed = context_.served.load();
  s.scenes = store_.infos();
  s.rejectedScenes = store_.rejections();
  const std::lock_guard lock(peersMutex_);
  s.peers = peers_;
  return s;
}

void Server::shutdown() {
  if (shutDown_) return;
  shutDown_ = true;
  // With other servers live, what this one holds is withdrawn and they plan it again once its
  // status is disposed (below); alone, it answers every request SERVER_ERROR.
  const bool handOver = fleet_.live(FleetView::Clock::now()).size() > 1;
  if (handOver) spdlog::info("{} hands {} requests to the fleet", serverId_, tracker_.inFlight());
  tracker_.shutdownAll(handOver);  // running requests stop through their termination conditions
  for (auto& pending : queue_.close())
    pending.answer(resultOf(pending.request(), {msg::PlanStatus::SERVER_ERROR, "the server is shutting down"}));
  pool_.join();
  store_.stop();
  status_.stop();
  spdlog::info("{} stopped after {} requests", serverId_, context_.served.load());
}

}  // namespace rmpd
