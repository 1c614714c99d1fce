#include "server/Server.h"

#include <spdlog/spdlog.h>

#include <filesystem>
#include <fstream>

#include "common/problems/ProblemBuilder.h"
#include "idl/CoreConversions.h"
#include "idl/RequestFailure.h"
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

constexpr dds_attach_t kScenes = 1;
constexpr dds_attach_t kRequests = 2;
constexpr dds_attach_t kCancels = 3;

std::size_t triangles(const SceneDescription& d) {
  std::size_t n = d.environment.triangles.size();
  for (const auto& part : d.robot) n += part.triangles.size();
  return n;
}

}  // namespace

Server::Server(const ServerOptions& options)
    : options_(options),
      serverId_(options.serverId.empty() ? persistentServerId(options.stateDir) : options.serverId),
      participant_(options.domain, options.configFile),
      sceneTopic_(participant_),
      requestTopic_(participant_),
      cancelTopic_(participant_),
      // A server's own re-published scenes must not come back to it as new offers.
      sceneReader_(participant_, sceneTopic_, ignoringLocal()),
      requestReader_(participant_, requestTopic_),
      cancelReader_(participant_, cancelTopic_),
      sceneWriter_(options.republishScenes ? std::make_unique<dds::Writer<msg::Scene>>(participant_, sceneTopic_)
                                           : nullptr),
      results_(participant_),
      context_{serverId_, results_, tracker_},
      queue_(options.queueCapacity),
      status_(participant_, [this] { return status(); }),
      store_(usableStateDir(options.stateDir), buildProblem,
             SceneStore::Listeners{[this](const msg::Scene& scene) { republish(scene); }, [this] { status_.poke(); }}),
      service_(store_, requestLimits(options)),
      pool_(options.threads, queue_, service_),
      waitSet_(participant_),
      scenesReady_(sceneReader_),
      requestsReady_(requestReader_),
      cancelsReady_(cancelReader_) {
  waitSet_.attach(scenesReady_.handle(), kScenes);
  waitSet_.attach(requestsReady_.handle(), kRequests);
  waitSet_.attach(cancelsReady_.handle(), kCancels);
  const std::size_t stored = store_.loadPersisted();
  status_.start();
  spdlog::info("{} serving on domain {}: {} worker threads planning on {} cores, queue capacity {}, state dir '{}' ({} stored scenes), {}",
               serverId_, options.domain, options.threads, options.cores, options.queueCapacity, options.stateDir, stored,
               options.configFile.empty() ? "Cyclone config from CYCLONEDDS_URI" : "Cyclone config " + options.configFile);
}

Server::~Server() { shutdown(); }

void Server::run(const std::atomic<bool>& stop) {
  while (!stop.load()) {
    // A short timeout rather than a guard condition: the stop flag is set from a signal handler,
    // where no Cyclone call is allowed.
    waitSet_.wait(DDS_MSECS(100));
    takeScenes();
    takeRequests();
    takeCancels();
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
    switch (store_.offer(std::move(sample.message), &reason)) {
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

void Server::takeRequests() {
  for (auto& sample : requestReader_.take(64)) {
    if (!sample.validData) continue;  // instance-state changes carry no request
    // Addressed to another server: that one answers.
    if (!sample.message.server.empty() && sample.message.server != serverId_) continue;
    const auto received = PendingRequest::Clock::now();
    const RequestKey key{sample.message.clientId, sample.message.requestId};
    auto control = std::make_shared<RequestControl>();
    if (!tracker_.admit(key, control)) {
      spdlog::warn("request {} ignored: a request with this key is still in flight", key.str());
      continue;
    }
    results_.prepare(key.clientId);
    PendingRequest pending(std::move(sample.message), received, std::move(control), context_);
    if (!sample.error.empty()) {
      pending.answer(resultOf(pending.request(), {msg::PlanStatus::BAD_REQUEST, "malformed request: " + sample.error}));
      continue;
    }
    if (tracker_.takeEarlyCancel(key)) {
      pending.answer(resultOf(pending.request(), {msg::PlanStatus::CANCELLED, "cancelled before the request arrived"}));
      continue;
    }
    // Requests that are wrong whatever the scene are answered now, without taking a queue slot.
    try {
      checkRequestFields(pending.request(), requestLimits(options_));
    } catch (...) {
      pending.answer(resultOf(pending.request(), statusOf(std::current_exception())));
      continue;
    }
    if (auto refused = queue_.push(std::move(pending))) {
      refused->answer(resultOf(refused->request(),
                               {msg::PlanStatus::OVERLOADED, "the request queue is full (" +
                                                                 std::to_string(queue_.capacity()) +
                                                                 " requests waiting); retry later"}));
    }
  }
}

void Server::takeCancels() {
  for (const auto& sample : cancelReader_.take(64)) {
    if (!sample.validData || !sample.error.empty()) continue;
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
  s.threads = options_.threads;
  s.cores = options_.cores;
  s.queueDepth = static_cast<unsigned>(queue_.size());
  s.queueCapacity = static_cast<unsigned>(queue_.capacity());
  s.activeRequests = pool_.active();
  s.requestsServed = context_.served.load();
  s.scenes = store_.infos();
  s.rejectedScenes = store_.rejections();
  return s;
}

void Server::shutdown() {
  if (shutDown_) return;
  shutDown_ = true;
  tracker_.shutdownAll();  // running requests stop through their termination conditions
  for (auto& pending : queue_.close())
    pending.answer(resultOf(pending.request(), {msg::PlanStatus::SERVER_ERROR, "the server is shutting down"}));
  pool_.join();
  store_.stop();
  status_.stop();
  spdlog::info("{} stopped after {} requests", serverId_, context_.served.load());
}

}  // namespace rmpd
