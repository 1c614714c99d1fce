#include "client/Client.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <deque>
#include <condition_variable>
#include <map>
#include <mutex>
#include <random>
#include <set>
#include <sstream>
#include <thread>
#include <unordered_map>

#include "idl/DdsReader.h"
#include "idl/DdsSecurity.h"
#include "idl/DdsWaitSet.h"
#include "idl/DdsWriter.h"
#include "idl/Topics.h"

namespace rmpd {

namespace {

using Clock = std::chrono::steady_clock;

constexpr std::chrono::milliseconds kPollPeriod{100};  // the event loop's wake-up for deadlines
// A server whose status went quiet for this long is presumed dead even without a liveliness event
// (it writes every kStatusPeriod; its lease is kStatusLease).
constexpr auto kStaleStatus = 3 * dds::kStatusLease;
// With every server gone, pending requests fail after this: a restart within it keeps them alive.
constexpr auto kServerLossGrace = dds::kStatusLease;
// How long a client waits for every live server's request reader to match before it sends anyway.
constexpr auto kAllServersMatchWait = std::chrono::seconds(2);
// Failed request ids remembered, to tell a late result from a duplicate.
constexpr std::size_t kFailedMemory = 4096;
// Budgets beyond this are the server's BAD_REQUEST; the client just must not overflow its deadline.
constexpr double kMaxReplyWait = 24.0 * 3600.0;

std::string describeServers(const std::map<std::string, msg::ServerStatus>& servers,
                            const std::string& scene) {
  if (servers.empty()) return "no server is alive";
  std::ostringstream text;
  for (const auto& [id, status] : servers) {
    text << (text.tellp() > 0 ? "; " : "") << "server " << id << " lists ";
    bool any = false;
    for (const auto& info : status.scenes) {
      if (info.name != scene) continue;
      text << scene << '@' << info.version << (info.ready ? " ready" : " not ready yet");
      any = true;
    }
    if (!any) text << "no scene '" << scene << "'";
  }
  return text.str();
}

const std::string& checkedClientId(const std::string& id) {
  if (dds::hasPartitionWildcard(id))
    throw std::invalid_argument("client id '" + id + "' holds a partition wildcard ('*', '?' or '['); give a literal id");
  return id;
}

}  // namespace

std::string makeClientId() {
  char host[256] = {0};
  if (gethostname(host, sizeof host - 1) != 0 || host[0] == '\0') std::snprintf(host, sizeof host, "host");
  std::string hostName(host);
  // Partition names treat '*' and '?' as wildcards: keep the id literal.
  std::replace_if(
      hostName.begin(), hostName.end(), [](char c) { return c == '*' || c == '?' || c == '[' || c == ' '; }, '_');
  std::random_device entropy;
  char suffix[16];
  std::snprintf(suffix, sizeof suffix, "%08x", static_cast<unsigned>(entropy()));
  return hostName + "-" + std::to_string(getpid()) + "-" + suffix;
}

class Client::Impl {
 public:
  explicit Impl(Options options)
      : options_(std::move(options)),
        clientId_(checkedClientId(!options_.clientId.empty()     ? options_.clientId
                                  : !options_.securityDir.empty() ? dds::identityName(options_.securityDir)
                                                                  : makeClientId())),
        participant_(options_.domain, options_.configFile, options_.securityDir),
        requestTopic_(participant_),
        resultTopic_(participant_),
        cancelTopic_(participant_),
        statusTopic_(participant_),
        // Results first: the reader must exist before any request can be answered.
        resultReader_(participant_, resultTopic_,
                      {.partition = dds::resultPartition(clientId_), .ignoreLocal = false}),
        statusReader_(participant_, statusTopic_),
        requestWriter_(participant_, requestTopic_, {.partition = "", .autoDispose = false}),
        cancelWriter_(participant_, cancelTopic_, {.partition = "", .autoDispose = false}),
        waitSet_(participant_),
        wake_(participant_),
        resultsReady_(resultReader_),
        statusReady_(statusReader_) {
    waitSet_.attach(resultsReady_.handle(), kResultToken);
    waitSet_.attach(statusReady_.handle(), kStatusToken);
    waitSet_.attach(wake_.handle(), kWakeToken);
    loop_ = std::thread([this] { run(); });
  }

  ~Impl() {
    stop_.store(true);
    try {
      wake_.trigger();
    } catch (const std::exception&) {
      // The loop still ends at its next poll.
    }
    loop_.join();
    std::lock_guard lock(mutex_);
    for (auto& [id, pending] : pending_)
      pending.promise.set_exception(std::make_exception_ptr(
          ServiceUnavailable("client shut down before request " + std::to_string(id) + " was answered")));
  }

  const std::string& clientId() const { return clientId_; }

  std::vector<msg::ServerStatus> servers() const {
    std::lock_guard lock(mutex_);
    std::vector<msg::ServerStatus> out;
    for (const auto& [id, entry] : servers_) out.push_back(entry.status);
    return out;
  }

  std::vector<msg::ServerStatus> waitForServers(std::chrono::duration<double> timeout) const {
    const auto start = Clock::now();
    const auto deadline = start + std::chrono::duration_cast<Clock::duration>(timeout);
    std::unique_lock lock(mutex_);
    while (true) {
      // Matching is polled: Cyclone reports it as a status on the writers, not to our loop. A server
      // seen alive whose readers are not yet matched would make the first write vanish (VOLATILE).
      // Every live server must read the request, not only the one that plans it: the others plan it
      // again if that one dies. A server whose reader stays unmatched (another configuration) is not
      // waited for beyond kAllServersMatchWait.
      const auto matched = static_cast<std::size_t>(std::max(requestWriter_.matchedReaders(), 0));
      const bool allMatched = matched >= servers_.size() || Clock::now() - start > kAllServersMatchWait;
      if (!servers_.empty() && matched > 0 && allMatched && cancelWriter_.matchedReaders() > 0) {
        std::vector<msg::ServerStatus> out;
        for (const auto& [id, entry] : servers_) out.push_back(entry.status);
        return out;
      }
      if (Clock::now() >= deadline) {
        std::ostringstream text;
        text << "no rmpd server found on DDS domain " << options_.domain << " within " << timeout.count()
             << " s";
        if (!servers_.empty()) text << " (a server's status was seen, but its readers did not match)";
        text << "; is rmpd-server running with --domain " << options_.domain
             << " and the same Cyclone configuration (CYCLONEDDS_URI)?";
        throw ServiceUnavailable(text.str());
      }
      changed_.wait_for(lock, std::chrono::milliseconds(10));
    }
  }

  void putScene(const SceneDescription& scene, std::uint64_t version) {
    scene.validate();
    if (version == 0)
      throw std::invalid_argument("scene version 0 means 'any' on the wire: give a positive version");
    sceneWriter().write(msg::Scene{scene, version});
  }

  msg::ServerStatus waitForScene(const std::string& name, std::uint64_t version,
                                 std::chrono::duration<double> timeout) const {
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(timeout);
    std::unique_lock lock(mutex_);
    while (true) {
      for (const auto& [id, entry] : servers_)
        for (const auto& info : entry.status.scenes)
          if (info.name == name && info.version >= version && info.ready) return entry.status;
      for (const auto& [id, entry] : servers_)
        for (const auto& rejection : entry.status.rejectedScenes)
          if (rejection.name == name && rejection.version == version)
            throw SceneRejected("server " + id + " rejected scene " + name + "@" + std::to_string(version) +
                                ": " + rejection.reason);
      if (changed_.wait_until(lock, deadline) == std::cv_status::timeout) {
        std::ostringstream text;
        text << "no server reported scene " << name << '@' << version << " ready within " << timeout.count()
             << " s: " << describeServers(currentServers(), name);
        throw ServiceUnavailable(text.str());
      }
    }
  }

  std::uint64_t nextSceneVersion(const std::string& name) const {
    const auto now = std::chrono::system_clock::now().time_since_epoch();
    std::uint64_t version =
        static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::milliseconds>(now).count());
    std::lock_guard lock(mutex_);
    for (const auto& [id, entry] : servers_)
      for (const auto& info : entry.status.scenes)
        if (info.name == name) version = std::max(version, info.version + 1);
    return version;
  }

  PendingPlan submit(msg::PlanRequest request, FeedbackCallback onFeedback) {
    waitForServers(std::chrono::duration<double>(options_.discoveryTimeout));
    request.streamFeedback = static_cast<bool>(onFeedback);
    if (request.streamFeedback) subscribeToFeedback();
    request.clientId = clientId_;
    request.requestId = nextRequestId_.fetch_add(1);
    if (request.server.empty() && options_.spreadLoad) request.server = pickServer(request);
    double wait = std::isfinite(request.timeBudget) && request.timeBudget > 0.0 ? request.timeBudget : 0.0;
    wait = std::min(wait + options_.replyGrace, kMaxReplyWait);

    PendingPlan out;
    out.requestId = request.requestId;
    {
      // Registered before the write: the answer may come back before write() returns.
      std::lock_guard lock(mutex_);
      Pending& pending = pending_[request.requestId];
      pending.deadline =
          Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(wait));
      pending.key.clientId = clientId_;
      pending.key.requestId = request.requestId;
      pending.onFeedback = std::move(onFeedback);
      out.result = pending.promise.get_future();
      ++stats_.submitted;
    }
    try {
      requestWriter_.write(request);
    } catch (const std::exception& e) {
      std::lock_guard lock(mutex_);
      fail(request.requestId, std::string("sending request failed: ") + e.what());
    }
    return out;
  }

  void cancel(std::uint64_t requestId) {
    waitForServers(std::chrono::duration<double>(options_.discoveryTimeout));
    const msg::Cancel message{clientId_, requestId};
    cancelWriter_.write(message);
    // Reliable delivery of the sample survives the unregister; the instance need not linger.
    cancelWriter_.unregisterInstance(message);
  }

  Statistics statistics() const {
    std::lock_guard lock(mutex_);
    return stats_;
  }

 private:
  static constexpr dds::WaitToken kResultToken = 1;
  static constexpr dds::WaitToken kStatusToken = 2;
  static constexpr dds::WaitToken kWakeToken = 3;
  static constexpr dds::WaitToken kFeedbackToken = 4;

  struct Pending {
    std::promise<msg::PlanResult> promise;
    Clock::time_point deadline;
    msg::PlanRequest key;  ///< for unregistering the request's instance once answered
    FeedbackCallback onFeedback;
  };

  /** Creates the feedback reader on the first streaming request: a client that never streams does
   * not subscribe. */
  void subscribeToFeedback() {
    const std::lock_guard lock(feedbackMutex_);
    if (feedbackOn_.load(std::memory_order_acquire)) return;
    feedbackTopic_ = std::make_unique<dds::Topic<msg::PlanFeedback>>(participant_);
    feedbackReader_ = std::make_unique<dds::Reader<msg::PlanFeedback>>(
        participant_, *feedbackTopic_, dds::ReaderOptions{.partition = dds::resultPartition(clientId_), .ignoreLocal = false});
    feedbackReady_ = std::make_unique<dds::ReadCondition>(*feedbackReader_);
    waitSet_.attach(feedbackReady_->handle(), kFeedbackToken);
    feedbackOn_.store(true, std::memory_order_release);
  }

  /** Hands each feedback sample to its pending request's callback, outside the lock. */
  void takeFeedback() {
    if (!feedbackOn_.load(std::memory_order_acquire)) return;
    for (auto samples = feedbackReader_->take(); !samples.empty(); samples = feedbackReader_->take()) {
      for (auto& sample : samples) {
        if (!sample.validData || !sample.error.empty()) continue;
        FeedbackCallback callback;
        {
          std::lock_guard lock(mutex_);
          const auto it = pending_.find(sample.message.requestId);
          if (sample.message.clientId != clientId_ || it == pending_.end()) continue;  // answered already
          callback = it->second.onFeedback;
        }
        if (!callback) continue;
        try {
          callback(sample.message);
        } catch (...) {
          // The caller's callback failed; the request and the loop go on.
        }
      }
    }
  }

  struct ServerEntry {
    msg::ServerStatus status;
    Clock::time_point lastSeen;
    unsigned sentSinceStatus = 0;  ///< requests this client sent the server since `status`
  };

  /** "Power of two choices" (Mitzenmacher 2001): of two servers drawn at random among those holding
   * the request's scene ready, the one with fewer requests per worker thread, counting those this
   * client sent it since its last status. Empty when no server holds the scene: the servers then
   * assign the request among themselves (and answer UNKNOWN_SCENE). */
  std::string pickServer(const msg::PlanRequest& request) {
    std::lock_guard lock(mutex_);
    std::vector<ServerEntry*> holding;
    for (auto& [id, entry] : servers_)
      for (const auto& info : entry.status.scenes)
        if (info.name == request.scene && info.ready && info.version >= request.sceneVersion) {
          holding.push_back(&entry);
          break;
        }
    if (holding.empty()) return {};
    const auto load = [](const ServerEntry* entry) {
      const auto& s = entry->status;
      return static_cast<double>(s.queueDepth + s.activeRequests + entry->sentSinceStatus) / std::max(s.threads, 1u);
    };
    std::uniform_int_distribution<std::size_t> draw(0, holding.size() - 1);
    ServerEntry* first = holding[draw(random_)];
    ServerEntry* second = holding[draw(random_)];
    ServerEntry* chosen = load(second) < load(first) ? second : first;
    ++chosen->sentSinceStatus;
    return chosen->status.serverId;
  }

  /** Created on the first upload: most clients never publish a scene, and under DDS Security only
   * an identity allowed to (the operator) may create the topic's writer. */
  dds::Writer<msg::Scene>& sceneWriter() {
    const std::lock_guard lock(sceneMutex_);
    if (!sceneWriter_) {
      try {
        sceneTopic_ = std::make_unique<dds::Topic<msg::Scene>>(participant_);
        // A scene outlives its uploader in the servers' stores: deleting this writer must not dispose it.
        sceneWriter_ = std::make_unique<dds::Writer<msg::Scene>>(participant_, *sceneTopic_,
                                                                 dds::WriterOptions{.partition = "", .autoDispose = false});
      } catch (const std::exception& e) {
        sceneTopic_.reset();
        if (options_.securityDir.empty()) throw;
        throw std::runtime_error("the identity " + clientId_ +
                                 " may not publish scenes (its DDS Security permissions do not allow it; the operator's "
                                 "do): " + e.what());
      }
      // Matched before the first write: a TRANSIENT_LOCAL sample reaches late readers, but a server
      // present now should not wait for a retransmission.
      sceneWriter_->waitForReaders(1, std::chrono::seconds(2));
    }
    return *sceneWriter_;
  }

  std::map<std::string, msg::ServerStatus> currentServers() const {
    std::map<std::string, msg::ServerStatus> out;
    for (const auto& [id, entry] : servers_) out[id] = entry.status;
    return out;
  }

  void run() {
    while (!stop_.load()) {
      try {
        waitSet_.wait(kPollPeriod);
        wake_.take();
        takeStatus();
        takeFeedback();
        takeResults();
        expire();
      } catch (const std::exception&) {
        // A DDS failure here (e.g. out of resources) must not end the loop that answers futures;
        // requests then expire with ServiceUnavailable at their deadline.
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
    }
  }

  void takeStatus() {
    for (auto samples = statusReader_.take(); !samples.empty(); samples = statusReader_.take()) {
      std::lock_guard lock(mutex_);
      for (auto& sample : samples) {
        const std::string id = sample.message.serverId;
        if (sample.instanceState != dds::InstanceState::ALIVE) {
          servers_.erase(id);
        } else if (sample.validData && sample.error.empty()) {
          servers_[id] = ServerEntry{std::move(sample.message), Clock::now()};
        }
      }
      changed_.notify_all();
    }
  }

  void takeResults() {
    std::vector<msg::PlanRequest> answered;
    for (auto samples = resultReader_.take(); !samples.empty(); samples = resultReader_.take()) {
      std::lock_guard lock(mutex_);
      for (auto& sample : samples) {
        if (!sample.validData) continue;  // an instance-state change, not an answer
        msg::PlanResult result = std::move(sample.message);
        if (!sample.error.empty()) {
          // Keep the key, report the rest: the request is answered, just not readably.
          result.status = msg::PlanStatus::SERVER_ERROR;
          result.message = "malformed result from the server: " + sample.error;
        }
        const auto it = pending_.find(result.requestId);
        if (result.clientId != clientId_ || it == pending_.end()) {
          if (result.clientId == clientId_ && result.requestId >= firstRequestId_ &&
              result.requestId < nextRequestId_.load())
            ++(failed_.count(result.requestId) ? stats_.late : stats_.duplicates);
          else
            ++stats_.strays;
          continue;
        }
        it->second.promise.set_value(std::move(result));
        answered.push_back(it->second.key);
        pending_.erase(it);
        ++stats_.answered;
      }
    }
    // Outside the lock: the writer may block briefly.
    for (const auto& key : answered) requestWriter_.unregisterInstance(key);
  }

  void expire() {
    const auto now = Clock::now();
    std::vector<msg::PlanRequest> expiredKeys;
    {
      std::lock_guard lock(mutex_);
      for (auto it = servers_.begin(); it != servers_.end();)
        it = now - it->second.lastSeen > kStaleStatus ? servers_.erase(it) : std::next(it);
      if (servers_.empty()) {
        if (!noServerSince_) noServerSince_ = now;
      } else {
        noServerSince_.reset();
      }
      const bool serversLost = noServerSince_ && now - *noServerSince_ > kServerLossGrace;
      std::vector<std::uint64_t> expired;
      for (const auto& [id, pending] : pending_)
        if (serversLost || now >= pending.deadline) expired.push_back(id);
      for (const auto id : expired) {
        expiredKeys.push_back(pending_.at(id).key);
        std::ostringstream why;
        if (serversLost)
          why << "every rmpd server disappeared before request " << id << " was answered";
        else
          why << "no result for request " << id << " within its time budget plus " << options_.replyGrace
              << " s";
        fail(id, why.str());
      }
    }
    for (const auto& key : expiredKeys) requestWriter_.unregisterInstance(key);
  }

  /** Completes request `id` with ServiceUnavailable. Holds mutex_. */
  void fail(std::uint64_t id, const std::string& why) {
    const auto it = pending_.find(id);
    if (it == pending_.end()) return;
    it->second.promise.set_exception(std::make_exception_ptr(ServiceUnavailable(why)));
    pending_.erase(it);
    // Bounded: a long-lived client must not grow with every request that ever failed. A result that
    // comes later than the last kFailedMemory failures is counted as a duplicate instead of late.
    if (failed_.insert(id).second) failedOrder_.push_back(id);
    while (failedOrder_.size() > kFailedMemory) {
      failed_.erase(failedOrder_.front());
      failedOrder_.pop_front();
    }
    ++stats_.failed;
  }

  Options options_;
  std::string clientId_;
  dds::Participant participant_;  // first: deleting it deletes everything below, so it must outlive them
  dds::Topic<msg::PlanRequest> requestTopic_;
  dds::Topic<msg::PlanResult> resultTopic_;
  dds::Topic<msg::Cancel> cancelTopic_;
  dds::Topic<msg::ServerStatus> statusTopic_;
  dds::Reader<msg::PlanResult> resultReader_;
  dds::Reader<msg::ServerStatus> statusReader_;
  dds::Writer<msg::PlanRequest> requestWriter_;
  dds::Writer<msg::Cancel> cancelWriter_;
  dds::WaitSet waitSet_;
  dds::GuardCondition wake_;
  dds::ReadCondition resultsReady_;
  dds::ReadCondition statusReady_;

  std::mutex feedbackMutex_;  // creating the feedback subscription
  std::atomic<bool> feedbackOn_{false};
  std::unique_ptr<dds::Topic<msg::PlanFeedback>> feedbackTopic_;
  std::unique_ptr<dds::Reader<msg::PlanFeedback>> feedbackReader_;
  std::unique_ptr<dds::ReadCondition> feedbackReady_;
  std::mutex sceneMutex_;
  std::unique_ptr<dds::Topic<msg::Scene>> sceneTopic_;    // with sceneWriter_, on the first upload
  std::unique_ptr<dds::Writer<msg::Scene>> sceneWriter_;
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::map<std::string, ServerEntry> servers_;
  std::optional<Clock::time_point> noServerSince_;
  std::unordered_map<std::uint64_t, Pending> pending_;
  std::set<std::uint64_t> failed_;
  std::deque<std::uint64_t> failedOrder_;
  // Ids are never reused under one client id (rmpd.idl): they start at the construction time in
  // microseconds, so a client restarted under the same id (a secured robot's identity name) does not
  // repeat the ids of its previous run.
  const std::uint64_t firstRequestId_ = static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
  std::atomic<std::uint64_t> nextRequestId_{firstRequestId_};
  std::mt19937_64 random_{std::random_device{}()};
  Statistics stats_;
  std::atomic<bool> stop_{false};
  std::thread loop_;  // last: started once every member above exists
};

Client::Client(Options options) : impl_(std::make_unique<Impl>(std::move(options))) {}
Client::~Client() = default;
const std::string& Client::clientId() const {
  return impl_->clientId();
}
std::vector<msg::ServerStatus> Client::servers() const {
  return impl_->servers();
}
std::vector<msg::ServerStatus> Client::waitForServers(std::chrono::duration<double> timeout) const {
  return impl_->waitForServers(timeout);
}
void Client::putScene(const SceneDescription& scene, std::uint64_t version) {
  impl_->putScene(scene, version);
}
msg::ServerStatus Client::waitForScene(const std::string& name, std::uint64_t version,
                                       std::chrono::duration<double> timeout) const {
  return impl_->waitForScene(name, version, timeout);
}
std::uint64_t Client::nextSceneVersion(const std::string& name) const {
  return impl_->nextSceneVersion(name);
}
Client::PendingPlan Client::submit(msg::PlanRequest request, FeedbackCallback onFeedback) {
  return impl_->submit(std::move(request), std::move(onFeedback));
}
void Client::cancel(std::uint64_t requestId) {
  impl_->cancel(requestId);
}
Client::Statistics Client::statistics() const {
  return impl_->statistics();
}

}  // namespace rmpd
