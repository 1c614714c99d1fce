#include "client/Client.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <random>
#include <sstream>
#include <thread>

#include "client/PendingRequests.h"
#include "client/ServerDirectory.h"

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
// Budgets beyond this are the server's BAD_REQUEST; the client just must not overflow its deadline.
constexpr double kMaxReplyWait = 24.0 * 3600.0;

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
                      {.partitions = {dds::resultPartition(clientId_)}, .ignoreLocal = false}),
        statusReader_(participant_, statusTopic_),
        requestWriter_(participant_, requestTopic_, {.partition = dds::requestPartition(clientId_), .autoDispose = false}),
        cancelWriter_(participant_, cancelTopic_, {.partition = dds::requestPartition(clientId_), .autoDispose = false}),
        waitSet_(participant_),
        wake_(participant_),
        resultsReady_(resultReader_),
        statusReady_(statusReader_),
        pending_(clientId_, firstRequestId_) {
    waitSet_.attach(resultsReady_.handle(), kResultToken);
    waitSet_.attach(statusReady_.handle(), kStatusToken);
    waitSet_.attach(wake_.handle(), kWakeToken);
    // The writers trigger the loop when their readers match or unmatch, so that waitForServers()
    // waits for an event instead of polling Cyclone.
    requestWriter_.notifyMatches();
    cancelWriter_.notifyMatches();
    waitSet_.attach(requestWriter_.handle(), kMatchToken);
    waitSet_.attach(cancelWriter_.handle(), kMatchToken);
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
    pending_.abandonAll();
  }

  const std::string& clientId() const { return clientId_; }

  std::vector<msg::ServerStatus> servers() const {
    std::lock_guard lock(mutex_);
    return servers_.statuses();
  }

  std::vector<msg::ServerStatus> waitForServers(std::chrono::duration<double> timeout) const {
    const auto start = Clock::now();
    const auto deadline = start + std::chrono::duration_cast<Clock::duration>(timeout);
    const auto allMatchedBy = start + std::chrono::duration_cast<Clock::duration>(kAllServersMatchWait);
    std::unique_lock lock(mutex_);
    while (true) {
      // A server seen alive whose readers are not yet matched would make the first write vanish
      // (VOLATILE). Every live server must read the request, not only the one that plans it: the
      // others plan it again if that one dies. So the client also waits for the peers the servers
      // it found list (discovery finds servers one at a time). A server whose reader stays
      // unmatched (another configuration) is not waited for beyond kAllServersMatchWait.
      const auto now = Clock::now();
      const bool allMatched =
          (requestMatches_ >= servers_.size() && !servers_.hasUndiscoveredPeers()) || now >= allMatchedBy;
      if (!servers_.empty() && requestMatches_ > 0 && allMatched && cancelMatches_ > 0) return servers_.statuses();
      if (now >= deadline) {
        std::ostringstream text;
        text << "no rmpd server found on DDS domain " << options_.domain << " within " << timeout.count()
             << " s";
        if (!servers_.empty()) text << " (a server's status was seen, but its readers did not match)";
        text << "; is rmpd-server running with --domain " << options_.domain
             << " and the same Cyclone configuration (CYCLONEDDS_URI)?";
        throw ServiceUnavailable(text.str());
      }
      // Woken by a status or a match; the match wait's end is a deadline of its own.
      changed_.wait_until(lock, now < allMatchedBy ? std::min(deadline, allMatchedBy) : deadline);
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
      if (auto holder = servers_.holdingReady(name, version)) return std::move(*holder);
      if (auto rejection = servers_.rejection(name, version)) throw SceneRejected(*rejection);
      if (changed_.wait_until(lock, deadline) == std::cv_status::timeout) {
        std::ostringstream text;
        text << "no server reported scene " << name << '@' << version << " ready within " << timeout.count()
             << " s: " << servers_.describe(name);
        throw ServiceUnavailable(text.str());
      }
    }
  }

  std::uint64_t nextSceneVersion(const std::string& name) const {
    const auto now = std::chrono::system_clock::now().time_since_epoch();
    const auto milliseconds =
        static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::milliseconds>(now).count());
    std::lock_guard lock(mutex_);
    return servers_.nextSceneVersion(name, milliseconds);
  }

  PendingPlan submit(msg::PlanRequest request, FeedbackCallback onFeedback) {
    waitForServers(std::chrono::duration<double>(options_.discoveryTimeout));
    request.streamFeedback = static_cast<bool>(onFeedback);
    if (request.streamFeedback) subscribeToFeedback();
    request.clientId = clientId_;
    request.requestId = nextRequestId_.fetch_add(1);
    double wait = std::isfinite(request.timeBudget) && request.timeBudget > 0.0 ? request.timeBudget : 0.0;
    wait = std::min(wait + options_.replyGrace, kMaxReplyWait);
    const auto deadline =
        Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(wait));

    PendingPlan out;
    out.requestId = request.requestId;
    {
      // Registered before the write: the answer may come back before write() returns.
      std::lock_guard lock(mutex_);
      if (request.server.empty() && options_.spreadLoad) request.server = servers_.pick(request, random_);
      out.result = pending_.add(request, deadline, std::move(onFeedback));
    }
    try {
      requestWriter_.write(request);
    } catch (const std::exception& e) {
      std::lock_guard lock(mutex_);
      pending_.fail(request.requestId, std::string("sending request failed: ") + e.what());
    }
    return out;
  }

  void cancel(std::uint64_t requestId) {
    waitForServers(std::chrono::duration<double>(options_.discoveryTimeout));
    const msg::Cancel message{clientId_, requestId};
    cancelWriter_.write(message);
  }

  Statistics statistics() const {
    std::lock_guard lock(mutex_);
    return pending_.counts();
  }

 private:
  static constexpr dds::WaitToken kResultToken = 1;
  static constexpr dds::WaitToken kStatusToken = 2;
  static constexpr dds::WaitToken kWakeToken = 3;
  static constexpr dds::WaitToken kFeedbackToken = 4;
  static constexpr dds::WaitToken kMatchToken = 5;

  /** Creates the feedback reader on the first streaming request: a client that never streams does
   * not subscribe. */
  void subscribeToFeedback() {
    const std::lock_guard lock(feedbackMutex_);
    if (feedbackOn_.load(std::memory_order_acquire)) return;
    feedbackTopic_ = std::make_unique<dds::Topic<msg::PlanFeedback>>(participant_);
    feedbackReader_ = std::make_unique<dds::Reader<msg::PlanFeedback>>(
        participant_, *feedbackTopic_, dds::ReaderOptions{.partitions = {dds::resultPartition(clientId_)}, .ignoreLocal = false});
    feedbackReady_ = std::make_unique<dds::ReadCondition>(*feedbackReader_);
    waitSet_.attach(feedbackReady_->handle(), kFeedbackToken);
    feedbackOn_.store(true, std::memory_order_release);
  }

  /** Hands each feedback sample to its pending request's callback, outside the lock. */
  void takeFeedback() {
    if (!feedbackOn_.load(std::memory_order_acquire)) return;
    for (auto samples = feedbackReader_->take(); !samples.empty(); samples = feedbackReader_->take()) {
      for (auto& sample : samples) {
        if (!sample.validData || !sample.error.empty() || sample.message.clientId != clientId_) continue;
        FeedbackCallback callback;
        {
          std::lock_guard lock(mutex_);
          callback = pending_.feedbackFor(sample.message.requestId);  // empty once answered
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

  void run() {
    while (!stop_.load()) {
      try {
        waitSet_.wait(kPollPeriod);
        wake_.take();
        takeMatches();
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

  /** Reads the writers' match counts, which also clears their trigger. */
  void takeMatches() {
    const auto requests = static_cast<std::size_t>(std::max(requestWriter_.matchedReaders(), 0));
    const auto cancels = static_cast<std::size_t>(std::max(cancelWriter_.matchedReaders(), 0));
    std::lock_guard lock(mutex_);
    if (requests == requestMatches_ && cancels == cancelMatches_) return;
    requestMatches_ = requests;
    cancelMatches_ = cancels;
    changed_.notify_all();
  }

  void takeStatus() {
    for (auto samples = statusReader_.take(); !samples.empty(); samples = statusReader_.take()) {
      std::lock_guard lock(mutex_);
      for (auto& sample : samples) {
        if (sample.instanceState != dds::InstanceState::ALIVE)
          servers_.lost(sample.message.serverId);
        else if (sample.validData && sample.error.empty())
          servers_.seen(std::move(sample.message), Clock::now());
      }
      changed_.notify_all();
    }
  }

  void takeResults() {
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
        pending_.answer(std::move(result), nextRequestId_.load());
      }
    }
  }

  void expire() {
    const auto now = Clock::now();
    std::lock_guard lock(mutex_);
    servers_.forgetStale(now, kStaleStatus);
    if (servers_.empty()) {
      if (!noServerSince_) noServerSince_ = now;
    } else {
      noServerSince_.reset();
    }
    const bool serversLost = noServerSince_ && now - *noServerSince_ > kServerLossGrace;
    pending_.expire(now, serversLost, options_.replyGrace);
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

  // Ids are never reused under one client id (rmpd.idl): they start at the construction time in
  // microseconds, so a client restarted under the same id (a secured robot's identity name) does not
  // repeat the ids of its previous run.
  const std::uint64_t firstRequestId_ = static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
  std::atomic<std::uint64_t> nextRequestId_{firstRequestId_};

  mutable std::mutex mutex_;  // guards everything below
  mutable std::condition_variable changed_;  // a server's status, or a writer's matches, changed
  ServerDirectory servers_;
  std::size_t requestMatches_ = 0;
  std::size_t cancelMatches_ = 0;
  std::optional<Clock::time_point> noServerSince_;
  PendingRequests pending_;
  std::mt19937_64 random_{std::random_device{}()};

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
