// The real rmpd-server as a separate process on a loopback domain of each test's own, driven by a
// tiny client written directly on rmpd::idl (the product client, rmpd::Client, is tested by the
// integration tests). Domains 20..35 belong to these tests.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <optional>
#include <thread>

#include "common/problems/SceneLoader.h"
#include "idl/DdsReader.h"
#include "idl/DdsWaitSet.h"
#include "idl/DdsWriter.h"
#include "tests/server/ServerProcess.h"

namespace rmpd {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

/** A minimal client: topics, a request writer, a result reader in its own partition, a status reader. */
class TestClient {
 public:
  TestClient(int domain, std::string clientId)
      : clientId_(std::move(clientId)),
        participant_(domain),
        sceneTopic_(participant_),
        requestTopic_(participant_),
        resultTopic_(participant_),
        cancelTopic_(participant_),
        statusTopic_(participant_),
        results_(participant_, resultTopic_, partitionOf(clientId_)),
        status_(participant_, statusTopic_),
        requests_(participant_, requestTopic_),
        cancels_(participant_, cancelTopic_) {}

  static dds::ReaderOptions partitionOf(const std::string& clientId) {
    dds::ReaderOptions options;
    options.partitions = {dds::resultPartition(clientId)};
    return options;
  }

  const dds::Participant& participant() const { return participant_; }
  const dds::Topic<msg::Scene>& sceneTopic() const { return sceneTopic_; }

  /** The latest status of every server seen, until `predicate` holds or the timeout passes. */
  std::optional<msg::ServerStatus> waitStatus(const std::function<bool(const msg::ServerStatus&)>& predicate,
                                              std::chrono::milliseconds timeout) {
    const auto deadline = Clock::now() + timeout;
    while (Clock::now() < deadline) {
      for (auto& sample : status_.take()) {
        if (!sample.validData) {
          lastInstanceState_ = sample.instanceState;
          continue;
        }
        if (predicate(sample.message)) return sample.message;
      }
      std::this_thread::sleep_for(5ms);
    }
    return std::nullopt;
  }

  bool waitSceneReady(const std::string& name, std::uint64_t version, std::chrono::milliseconds timeout) {
    return waitStatus(
               [&](const msg::ServerStatus& s) {
                 for (const auto& info : s.scenes)
                   if (info.name == name && info.version == version && info.ready) return true;
                 return false;
               },
               timeout)
        .has_value();
  }

  void send(msg::PlanRequest request) {
    request.clientId = clientId_;
    if (!requestsMatched_) {
      ASSERT_TRUE(requests_.waitForReaders(1, std::chrono::seconds(10))) << "no server matched the request writer";
      requestsMatched_ = true;
    }
    requests_.write(request);
  }

  void cancel(std::uint64_t requestId) {
    ASSERT_TRUE(cancels_.waitForReaders(1, std::chrono::seconds(10)));
    cancels_.write(msg::Cancel{clientId_, requestId});
  }

  /** Results received within `timeout`, until `count` have arrived. */
  std::vector<msg::PlanResult> receive(std::size_t count, std::chrono::milliseconds timeout) {
    std::vector<msg::PlanResult> received;
    dds::WaitSet waitSet(participant_);
    dds::ReadCondition ready(results_);
    waitSet.attach(ready.handle(), 1);
    const auto deadline = Clock::now() + timeout;
    while (received.size() < count && Clock::now() < deadline) {
      waitSet.wait(std::chrono::milliseconds(50));
      for (auto& sample : results_.take())
        if (sample.validData) received.push_back(std::move(sample.message));
    }
    return received;
  }

  msg::PlanResult plan(msg::PlanRequest request, std::chrono::milliseconds timeout = 30s) {
    send(request);
    auto results = receive(1, timeout);
    EXPECT_EQ(results.size(), 1u) << "no result for request " << request.requestId;
    return results.empty() ? msg::PlanResult{} : results.front();
  }

  std::optional<dds::InstanceState> lastInstanceState_;

 private:
  std::string clientId_;
  dds::Participant participant_;
  dds::Topic<msg::Scene> sceneTopic_;
  dds::Topic<msg::PlanRequest> requestTopic_;
  dds::Topic<msg::PlanResult> resultTopic_;
  dds::Topic<msg::Cancel> cancelTopic_;
  dds::Topic<msg::ServerStatus> statusTopic_;
  dds::Reader<msg::PlanResult> results_;
  dds::Reader<msg::ServerStatus> status_;
  dds::Writer<msg::PlanRequest> requests_;
  dds::Writer<msg::Cancel> cancels_;
  bool requestsMatched_ = false;
};

class ServerProcessTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // The test's own participants use the same loopback configuration the server is given.
    ::setenv("CYCLONEDDS_URI", ("file://" + std::string(RMPD_LOOPBACK_CONFIG)).c_str(), 1);
  }

  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    work = fs::temp_directory_path() / ("rmpd-server-test-" + std::string(info->name()) + "-" +
                                        std::to_string(::getpid()));
    fs::remove_all(work);
    fs::create_directories(work);
  }
  void TearDown() override {
    server.reset();
    if (!HasFailure()) fs::remove_all(work);
    else std::cerr << "server log and state kept in " << work << "\n";
  }

  void startServer(int domain, std::vector<std::string> extra = {}) {
    std::vector<std::string> args{"--domain", std::to_string(domain), "--threads", "2", "--state-dir",
                                  (work / "state").string(), "--config", RMPD_LOOPBACK_CONFIG,
                                  "--server-id", "test-server-" + std::to_string(domain)};
    args.insert(args.end(), extra.begin(), extra.end());
    server = std::make_unique<test::ServerProcess>(RMPD_SERVER_BINARY, args, (work / "server.log").string());
  }

  static msg::PlanRequest request(std::uint64_t id, const std::string& scene, double budget = 10.0) {
    msg::PlanRequest r;
    r.requestId = id;
    r.scene = scene;
    r.timeBudget = budget;
    r.instances = 2;
    r.seed = id;
    return r;
  }

  /** Publishes a scene through a writer that lives as long as the returned object. */
  static std::unique_ptr<dds::Writer<msg::Scene>> publishScene(TestClient& client, const msg::Scene& scene) {
    auto writer = std::make_unique<dds::Writer<msg::Scene>>(client.participant(), client.sceneTopic());
    writer->write(scene);
    return writer;
  }

  fs::path work;
  std::unique_ptr<test::ServerProcess> server;
};

TEST_F(ServerProcessTest, UploadsAndPlansOnABuiltinSceneAndKeepsResultsPrivate) {
  startServer(20);
  TestClient client(20, "alice");
  TestClient other(20, "bob");
  const auto writer = publishScene(client, msg::Scene{builtinScene("narrow2d"), 1});
  ASSERT_TRUE(client.waitSceneReady("narrow2d", 1, 60s));
  const msg::PlanResult result = client.plan(request(1, "narrow2d"));
  EXPECT_EQ(result.status, msg::PlanStatus::SOLVED) << result.message;
  EXPECT_EQ(result.clientId, "alice");
  EXPECT_EQ(result.requestId, 1u);
  EXPECT_GE(result.path.size(), 2u);
  EXPECT_EQ(result.path.front().size(), 2u);
  EXPECT_GT(result.length, 0.0);
  EXPECT_GT(result.collisionChecks, 0u);
  EXPECT_EQ(result.instancesRun, 2u);
  EXPECT_EQ(result.sceneVersion, 1u);
  EXPECT_EQ(result.serverId, "test-server-20");
  EXPECT_GE(result.serverTime, result.planningTime);
  EXPECT_TRUE(other.receive(1, 300ms).empty()) << "bob received alice's result";

  // A request addressed to another server is that server's to answer; one addressed here is ours.
  msg::PlanRequest elsewhere = request(2, "narrow2d");
  elsewhere.server = "some-other-server";
  client.send(elsewhere);
  EXPECT_TRUE(client.receive(1, 500ms).empty()) << "answered a request addressed to another server";
  msg::PlanRequest here = request(3, "narrow2d");
  here.server = "test-server-20";
  EXPECT_EQ(client.plan(here).status, msg::PlanStatus::SOLVED);
}

TEST_F(ServerProcessTest, AnswersEveryBadInputWithItsStatusAndKeepsServing) {
  startServer(21);
  TestClient client(21, "fuzzer");
  const auto writer = publishScene(client, msg::Scene{builtinScene("narrow2d"), 2});
  ASSERT_TRUE(client.waitSceneReady("narrow2d", 2, 60s));
  const auto nan = std::numeric_limits<double>::quiet_NaN();

  struct Case {
    const char* what;
    std::function<void(msg::PlanRequest&)> spoil;
    msg::PlanStatus expected;
  };
  const std::vector<Case> cases{
      {"unknown scene", [](auto& r) { r.scene = "atlantis"; }, msg::PlanStatus::UNKNOWN_SCENE},
      {"version mismatch", [](auto& r) { r.sceneVersion = 1; }, msg::PlanStatus::SCENE_VERSION_MISMATCH},
      {"wrong dimension", [](auto& r) { r.start = {1, 2, 3}; r.goal = {4, 5, 6}; }, msg::PlanStatus::BAD_REQUEST},
      {"NaN", [nan](auto& r) { r.start = {nan, 1}; r.goal = {1, 1}; }, msg::PlanStatus::BAD_REQUEST},
      {"start out of bounds", [](auto& r) { r.start = {-1e6, 0}; r.goal = {1, 1}; }, msg::PlanStatus::INVALID_START},
      {"goal out of bounds", [](auto& r) { r.start = {1, 1}; r.goal = {1, 1e6}; }, msg::PlanStatus::INVALID_GOAL},
      {"unknown planner", [](auto& r) { r.planner = "teleport"; }, msg::PlanStatus::BAD_REQUEST},
      {"zero budget", [](auto& r) { r.timeBudget = 0.0; }, msg::PlanStatus::BAD_REQUEST},
      {"negative budget", [](auto& r) { r.timeBudget = -3.0; }, msg::PlanStatus::BAD_REQUEST},
      {"too many instances", [](auto& r) { r.instances = 100000; }, msg::PlanStatus::BAD_REQUEST},
      {"negative margin", [](auto& r) { r.clearanceMargin = -0.1; }, msg::PlanStatus::BAD_REQUEST},
      {"NaN margin", [nan](auto& r) { r.clearanceMargin = nan; }, msg::PlanStatus::BAD_REQUEST},
      {"margin on a bitmap", [](auto& r) { r.clearanceMargin = 0.01; }, msg::PlanStatus::BAD_REQUEST},
  };
  std::uint64_t id = 10;
  for (const auto& c : cases) {
    SCOPED_TRACE(c.what);
    msg::PlanRequest r = request(++id, "narrow2d");
    c.spoil(r);
    const msg::PlanResult result = client.plan(r);
    EXPECT_EQ(result.status, c.expected) << msg::toString(result.status) << ": " << result.message;
    EXPECT_FALSE(result.message.empty());
    EXPECT_TRUE(result.path.empty());
  }

  // A malformed scene is rejected with its reason in the status, and nothing else changes.
  msg::Scene empty{builtinScene("wallhole"), 1};
  empty.description.name = "hollow";
  empty.description.environment = TriangleMesh{};
  const auto badWriter = publishScene(client, empty);
  const auto status = client.waitStatus(
      [](const msg::ServerStatus& s) {
        for (const auto& r : s.rejectedScenes)
          if (r.name == "hollow") return true;
        return false;
      },
      10s);
  ASSERT_TRUE(status);

  const msg::PlanResult fine = client.plan(request(99, "narrow2d"));
  EXPECT_EQ(fine.status, msg::PlanStatus::SOLVED) << fine.message;
}

TEST_F(ServerProcessTest, KeepsTheRequestedMarginAndReportsThePathsClearance) {
  startServer(27);
  TestClient client(27, "careful");
  const auto writer = publishScene(client, msg::Scene{builtinScene("wallhole"), 1});
  ASSERT_TRUE(client.waitSceneReady("wallhole", 1, 60s));
  const msg::PlanResult plain = client.plan(request(1, "wallhole", 20.0));
  ASSERT_EQ(plain.status, msg::PlanStatus::SOLVED) << plain.message;
  EXPECT_GE(plain.clearance, 0.0) << "a mesh scene's result reports its clearance";
  EXPECT_GT(plain.postProcessingChecks, 0u);
  EXPECT_LT(plain.postProcessingChecks, plain.collisionChecks);

  msg::PlanRequest padded = request(2, "wallhole", 20.0);
  padded.clearanceMargin = 0.03;
  const msg::PlanResult kept = client.plan(padded);
  ASSERT_EQ(kept.status, msg::PlanStatus::SOLVED) << kept.message;
  EXPECT_GT(kept.clearance, 0.03) << "the path comes closer to the walls than the margin asked";
}

TEST_F(ServerProcessTest, RunsNoMoreInstancesThanItHasCoresAndSaysSo) {
  startServer(28, {"--cores", "1"});
  TestClient client(28, "greedy");
  const auto status = client.waitStatus([](const msg::ServerStatus& s) { return s.cores > 0; }, 10s);
  ASSERT_TRUE(status);
  EXPECT_EQ(status->cores, 1u) << "rmpd status shows the cores the server plans with";
  const auto writer = publishScene(client, msg::Scene{builtinScene("narrow2d"), 1});
  ASSERT_TRUE(client.waitSceneReady("narrow2d", 1, 60s));
  msg::PlanRequest r = request(1, "narrow2d");
  r.instances = 3;
  const msg::PlanResult result = client.plan(r);
  ASSERT_EQ(result.status, msg::PlanStatus::SOLVED) << result.message;
  EXPECT_EQ(result.instancesRun, 1u);
  EXPECT_NE(result.message.find("3 instances asked, 1 run: this server plans with 1 cores"), std::string::npos)
      << result.message;
}

TEST_F(ServerProcessTest, CancelStopsARunningRequestPromptly) {
  startServer(22);
  TestClient client(22, "impatient");
  const auto writer = publishScene(client, msg::Scene{builtinScene("narrow2d"), 1});
  ASSERT_TRUE(client.waitSceneReady("narrow2d", 1, 60s));
  // RRT* keeps improving its path until the budget ends: a request that runs for 30 s unless stopped.
  msg::PlanRequest r = request(1, "narrow2d", 30.0);
  r.planner = "rrtstar";
  client.send(r);
  std::this_thread::sleep_for(500ms);
  const auto cancelled = Clock::now();
  client.cancel(1);
  const auto results = client.receive(1, 10s);
  ASSERT_EQ(results.size(), 1u);
  EXPECT_EQ(results[0].status, msg::PlanStatus::CANCELLED) << results[0].message;
  EXPECT_LT(Clock::now() - cancelled, 5s);
  EXPECT_LT(results[0].serverTime, 10.0);
}

TEST_F(ServerProcessTest, ServesStoredScenesAfterAKillAndRestart) {
  startServer(23);
  {
    TestClient uploader(23, "uploader");
    const auto writer = publishScene(uploader, msg::Scene{builtinScene("narrow2d"), 4});
    ASSERT_TRUE(uploader.waitSceneReady("narrow2d", 4, 60s));
  }  // the uploader and its durable scene sample are gone
  TestClient watcher(23, "watcher");
  ASSERT_TRUE(watcher.waitSceneReady("narrow2d", 4, 10s));
  EXPECT_EQ(server->stop(SIGKILL), 128 + SIGKILL);
  // A dead server loses its status liveliness within the lease: clients see it go.
  const auto killed = Clock::now();
  while (watcher.lastInstanceState_ != dds::InstanceState::NO_WRITERS && Clock::now() - killed < 10s)
    watcher.waitStatus([](const msg::ServerStatus&) { return false; }, 100ms);
  EXPECT_EQ(watcher.lastInstanceState_, dds::InstanceState::NO_WRITERS);
  EXPECT_LT(Clock::now() - killed, dds::kStatusLease + 2s);
  startServer(23);
  TestClient client(23, "after-restart");
  ASSERT_TRUE(client.waitSceneReady("narrow2d", 4, 60s));
  const msg::PlanResult result = client.plan(request(1, "narrow2d"));
  EXPECT_EQ(result.status, msg::PlanStatus::SOLVED) << result.message;
  EXPECT_EQ(result.sceneVersion, 4u);
}

TEST_F(ServerProcessTest, AServerStartedLaterReceivesScenesAlreadyPublished) {
  TestClient client(24, "early-bird");
  const auto writer = publishScene(client, msg::Scene{builtinScene("narrow2d"), 1});
  std::this_thread::sleep_for(300ms);
  startServer(24);
  ASSERT_TRUE(client.waitSceneReady("narrow2d", 1, 60s));
  EXPECT_EQ(client.plan(request(1, "narrow2d")).status, msg::PlanStatus::SOLVED);
}

TEST_F(ServerProcessTest, AnswersOverloadedBeyondCapacityAndEveryRequestOnce) {
  startServer(25, {"--queue-capacity", "1", "--threads", "1"});
  TestClient client(25, "flood");
  const auto writer = publishScene(client, msg::Scene{builtinScene("narrow2d"), 1});
  ASSERT_TRUE(client.waitSceneReady("narrow2d", 1, 60s));
  constexpr std::uint64_t kRequests = 6;
  for (std::uint64_t id = 1; id <= kRequests; ++id) {
    msg::PlanRequest r = request(id, "narrow2d", 1.0);
    r.planner = "rrtstar";  // runs its whole budget: the queue fills
    r.instances = 1;
    client.send(r);
  }
  const auto results = client.receive(kRequests, 30s);
  ASSERT_EQ(results.size(), kRequests);
  std::set<std::uint64_t> ids;
  int overloaded = 0;
  for (const auto& result : results) {
    ids.insert(result.requestId);
    if (result.status == msg::PlanStatus::OVERLOADED) ++overloaded;
    else EXPECT_EQ(result.status, msg::PlanStatus::SOLVED) << result.message;
  }
  EXPECT_EQ(ids.size(), kRequests) << "a request was answered twice or not at all";
  EXPECT_GE(overloaded, 1);
  EXPECT_TRUE(client.receive(1, 500ms).empty()) << "more results than requests";
}

TEST_F(ServerProcessTest, StopsCleanlyOnSigtermAndSaysGoodbye) {
  startServer(26);
  TestClient client(26, "watcher");
  ASSERT_TRUE(client.waitStatus([](const msg::ServerStatus& s) { return s.serverId == "test-server-26"; }, 10s));
  EXPECT_EQ(server->stop(SIGTERM), 0);
  client.waitStatus([](const msg::ServerStatus&) { return false; }, 1s);
  ASSERT_TRUE(client.lastInstanceState_);
  EXPECT_EQ(*client.lastInstanceState_, dds::InstanceState::DISPOSED);
}

}  // namespace
}  // namespace rmpd
