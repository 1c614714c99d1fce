// 4 clients x 25 requests at once against one server: every request answered exactly once, every
// path collision-free when re-checked locally with the planning core.
#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <memory>
#include <set>
#include <thread>

#include "client/Client.h"
#include "common/problems/ProblemBuilder.h"
#include "common/problems/SceneLoader.h"
#include "tests/integration/PathCheck.h"
#include "tests/integration/Service.h"

namespace {

using rmpd::test::Service;

constexpr int kClients = 4;
constexpr int kRequestsPerClient = 25;

TEST(ServiceConcurrency, FourClientsTimesTwentyFiveRequestsAllAnsweredOnceAndCollisionFree) {
  Service service(46, "concurrency");
  service.startServer(2, {"--queue-capacity", "128"});  // all 100 fit: each must be SOLVED
  // narrow2d: solved in milliseconds, so the test is about the service, not the planner's luck.
  ASSERT_EQ(service.cli({"scene", "put", "builtin:narrow2d"}).exitCode, 0) << service.serverLog();
  const rmpd::SceneDescription scene = rmpd::builtinScene("narrow2d");
  const auto problem = rmpd::buildProblem(scene);

  std::vector<std::unique_ptr<rmpd::Client>> clients;
  for (int c = 0; c < kClients; ++c) {
    rmpd::Client::Options options;
    options.domain = service.domain();
    options.discoveryTimeout = 20.0;
    options.replyGrace = 60.0;  // 100 requests on 2 threads: the last ones wait in the queue
    clients.push_back(std::make_unique<rmpd::Client>(options));
    clients.back()->waitForServers(std::chrono::seconds(20));
  }

  // All 100 in flight at once: each client submits its 25 from its own thread.
  std::vector<std::vector<rmpd::Client::PendingPlan>> pending(kClients);
  std::vector<std::thread> senders;
  for (int c = 0; c < kClients; ++c) {
    senders.emplace_back([&, c] {
      for (int i = 0; i < kRequestsPerClient; ++i) {
        rmpd::msg::PlanRequest request;
        request.scene = "narrow2d";
        request.instances = 1;
        request.timeBudget = 30.0;
        request.seed = static_cast<std::uint64_t>(c * 1000 + i);
        pending[c].push_back(clients[c]->submit(request));
      }
    });
  }
  for (auto& t : senders) t.join();

  std::map<std::string, int> statuses;
  for (int c = 0; c < kClients; ++c) {
    std::set<std::uint64_t> ids;
    for (auto& p : pending[c]) {
      EXPECT_TRUE(ids.insert(p.requestId).second) << "request id " << p.requestId << " used twice";
      ASSERT_EQ(p.result.wait_for(std::chrono::seconds(120)), std::future_status::ready)
          << "request " << p.requestId << " of client " << c << " never answered\n"
          << service.serverLog();
      rmpd::msg::PlanResult result;
      try {
        result = p.result.get();
      } catch (const std::exception& e) {
        ADD_FAILURE() << "request " << p.requestId << ": " << e.what();
        continue;
      }
      EXPECT_EQ(result.requestId, p.requestId);
      EXPECT_EQ(result.clientId, clients[c]->clientId()) << "a client received another client's result";
      ++statuses[rmpd::msg::toString(result.status)];
      if (result.status == rmpd::msg::PlanStatus::SOLVED) {
        EXPECT_EQ(rmpd::test::checkPath(*problem, result.path, scene.defaultQuery->start,
                                        scene.defaultQuery->goal, 4, 1e-4),
                  "")
            << "request " << p.requestId;
      }
    }
  }
  // Stragglers: a duplicate would arrive after its request's first answer.
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  for (const auto& client : clients) {
    const auto stats = client->statistics();
    EXPECT_EQ(stats.submitted, static_cast<std::uint64_t>(kRequestsPerClient));
    EXPECT_EQ(stats.answered, static_cast<std::uint64_t>(kRequestsPerClient));
    EXPECT_EQ(stats.duplicates, 0u);
    EXPECT_EQ(stats.late, 0u);
    EXPECT_EQ(stats.strays, 0u);
  }
  // OVERLOADED would be an answer too, but the server's queue is meant to hold this load.
  EXPECT_EQ(statuses["SOLVED"], kClients * kRequestsPerClient) << [&] {
    std::string text;
    for (const auto& [s, n] : statuses) text += s + " " + std::to_string(n) + "; ";
    return text;
  }();
}

TEST(ServiceConcurrency, BeyondTheQueueRequestsAreAnsweredOverloadedNeverDropped) {
  Service service(51, "overload");
  service.startServer(1, {"--queue-capacity", "2"});
  rmpd::Client::Options options;
  options.domain = service.domain();
  options.replyGrace = 30.0;
  rmpd::Client client(options);
  client.waitForServers(std::chrono::seconds(20));
  // The cage, not narrow2d: a narrow2d request is planned in about a millisecond, so under load the one
  // thread could drain the queue as fast as the requests arrived and turn none away (it did, in CI).
  // A cage request keeps the thread for tens of milliseconds at least, while the rest arrive.
  ASSERT_EQ(service.cli({"scene", "put", "builtin:cage"}).exitCode, 0) << service.serverLog();

  // Ten requests at once on one thread and two queue slots: most must be turned away, explicitly.
  std::vector<rmpd::Client::PendingPlan> pending;
  for (int i = 0; i < 10; ++i) {
    rmpd::msg::PlanRequest request;
    request.scene = "cage";
    request.timeBudget = 2.0;
    request.seed = static_cast<std::uint64_t>(i);
    pending.push_back(client.submit(request));
  }
  int overloaded = 0;
  for (auto& p : pending) {
    ASSERT_EQ(p.result.wait_for(std::chrono::seconds(60)), std::future_status::ready) << service.serverLog();
    const auto result = p.result.get();
    if (result.status == rmpd::msg::PlanStatus::OVERLOADED) {
      ++overloaded;
      EXPECT_FALSE(result.message.empty());
    }
  }
  EXPECT_GE(overloaded, 1);
  EXPECT_EQ(client.statistics().duplicates, 0u);
  EXPECT_EQ(client.statistics().answered, 10u);
}

}  // namespace
