// Several real rmpd-server processes on one domain: each request planned by exactly one of them,
// a request pinned to a server goes only there, a request whose server dies (kill -9) or does not
// exist is planned by a survivor, and a server that joins under load takes work.
#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <memory>
#include <thread>

#include "client/Client.h"
#include "common/problems/SceneLoader.h"
#include "tests/integration/Service.h"
#include "tests/integration/WalledOffScene.h"

namespace {

using rmpd::msg::PlanStatus;
using rmpd::test::Service;
using rmpd::test::walledOffScene;
using namespace std::chrono_literals;

std::unique_ptr<rmpd::Client> clientOf(const Service& service, bool spreadLoad = true) {
  rmpd::Client::Options options;
  options.domain = service.domain();
  options.discoveryTimeout = 20.0;
  options.replyGrace = 60.0;
  options.spreadLoad = spreadLoad;
  return std::make_unique<rmpd::Client>(options);
}

rmpd::msg::PlanRequest quickRequest(std::uint64_t seed, const std::string& server = "") {
  rmpd::msg::PlanRequest request;
  request.scene = "narrow2d";
  request.planner = "rrtconnect";
  request.timeBudget = 20.0;
  request.seed = seed;
  request.server = server;
  return request;
}

/** Each live server's requests_served, from a status written after every answer so far. */
std::map<std::string, std::uint64_t> servedCounts(const rmpd::Client& client) {
  std::this_thread::sleep_for(1500ms);  // a status period and a half: every server has written since
  std::map<std::string, std::uint64_t> served;
  for (const auto& status : client.servers()) served[status.serverId] = status.requestsServed;
  return served;
}

/** Waits until `client` sees `count` servers live, and a join delay (1 s) more. */
void waitForFleet(const rmpd::Client& client, std::size_t count) {
  const auto deadline = std::chrono::steady_clock::now() + 30s;
  while (client.servers().size() != count && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(100ms);
  ASSERT_EQ(client.servers().size(), count);
  std::this_thread::sleep_for(1500ms);
}

TEST(ServiceFleet, ThreeServersPlanEveryRequestExactlyOnce) {
  Service service(54, "fleet-once");
  for (const auto& id : {"fleet-a", "fleet-b", "fleet-c"}) service.startFleetServer(id, 1);
  ASSERT_EQ(service.cli({"scene", "put", "builtin:narrow2d"}).exitCode, 0) << service.fleetLogs();
  // Both ways of sending: the servers assign (no `server`), and the client picks by load.
  auto assigning = clientOf(service, false);
  auto spreading = clientOf(service, true);
  waitForFleet(*assigning, 3);
  spreading->waitForScene("narrow2d", 1, 30s);
  std::this_thread::sleep_for(1500ms);  // every server's status lists the scene ready

  std::vector<std::pair<rmpd::Client*, rmpd::Client::PendingPlan>> pending;
  for (std::uint64_t i = 0; i < 40; ++i) {
    pending.emplace_back(assigning.get(), assigning->submit(quickRequest(i)));
    pending.emplace_back(spreading.get(), spreading->submit(quickRequest(100 + i)));
  }
  std::map<std::string, int> answeredBy;
  for (auto& [client, plan] : pending) {
    ASSERT_EQ(plan.result.wait_for(60s), std::future_status::ready) << service.fleetLogs();
    const auto result = plan.result.get();
    EXPECT_EQ(result.status, PlanStatus::SOLVED) << result.message;
    ++answeredBy[result.serverId];
  }
  const auto served = servedCounts(*assigning);
  std::uint64_t total = 0;
  for (const auto& [id, n] : served) total += n;
  EXPECT_EQ(total, 80u) << "each request planned by one server only";
  for (const auto& id : {"fleet-a", "fleet-b", "fleet-c"}) EXPECT_GT(answeredBy[id], 0) << id << " took no work";
  for (const auto* client : {assigning.get(), spreading.get()}) {
    EXPECT_EQ(client->statistics().duplicates, 0u);
    EXPECT_EQ(client->statistics().answered, 40u);
  }
}

TEST(ServiceFleet, ARequestPinnedToAServerGoesOnlyThereAndOneNamingNoServerIsPlannedElsewhere) {
  Service service(55, "fleet-pinned");
  for (const auto& id : {"pin-a", "pin-b"}) service.startFleetServer(id, 1);
  ASSERT_EQ(service.cli({"scene", "put", "builtin:narrow2d"}).exitCode, 0) << service.fleetLogs();
  auto client = clientOf(service);
  waitForFleet(*client, 2);
  client->waitForScene("narrow2d", 1, 30s);

  for (std::uint64_t i = 0; i < 6; ++i) {
    const auto result = client->plan(quickRequest(i, "pin-b")).get();
    EXPECT_EQ(result.status, PlanStatus::SOLVED) << result.message;
    EXPECT_EQ(result.serverId, "pin-b");
  }
  const auto served = servedCounts(*client);
  EXPECT_EQ(served.at("pin-a"), 0u);
  EXPECT_EQ(served.at("pin-b"), 6u);

  // No server by that name: after the claim timeout (2 s) a live one plans it, and says why.
  const auto started = std::chrono::steady_clock::now();
  const auto result = client->plan(quickRequest(7, "pin-nobody")).get();
  EXPECT_EQ(result.status, PlanStatus::SOLVED) << result.message;
  EXPECT_TRUE(result.serverId == "pin-a" || result.serverId == "pin-b") << result.serverId;
  EXPECT_NE(result.message.find("the server it names, pin-nobody, is not on the domain"), std::string::npos)
      << result.message;
  EXPECT_LT(std::chrono::steady_clock::now() - started, 10s);
  EXPECT_EQ(client->statistics().duplicates, 0u);
}

TEST(ServiceFleet, TheRequestsOfAServerKilledWhilePlanningArePlannedByASurvivor) {
  Service service(56, "fleet-failover");
  service.startFleetServer("fail-a", 1);
  service.startFleetServer("fail-b", 2);  // takes both over at once
  auto client = clientOf(service);
  waitForFleet(*client, 2);
  const auto scene = walledOffScene();
  client->putScene(scene, 1);
  ASSERT_EQ(service.cli({"scene", "put", "builtin:narrow2d"}).exitCode, 0) << service.fleetLogs();
  client->waitForScene(scene.name, 1, 30s);
  std::this_thread::sleep_for(1500ms);

  // fail-a runs the hopeless request on its one thread; the solvable one waits in its queue.
  rmpd::msg::PlanRequest hopeless;
  hopeless.scene = scene.name;
  hopeless.planner = "rrtconnect";
  hopeless.timeBudget = 8.0;
  hopeless.server = "fail-a";
  auto running = client->submit(hopeless);
  auto queued = client->submit(quickRequest(1, "fail-a"));
  std::this_thread::sleep_for(1000ms);
  const auto killed = std::chrono::steady_clock::now();
  service.killFleetServer("fail-a");

  ASSERT_EQ(queued.result.wait_for(20s), std::future_status::ready) << service.fleetLogs();
  const auto replanned = queued.result.get();
  const double failover = std::chrono::duration<double>(std::chrono::steady_clock::now() - killed).count();
  EXPECT_EQ(replanned.status, PlanStatus::SOLVED) << replanned.message;
  EXPECT_EQ(replanned.serverId, "fail-b");
  EXPECT_NE(replanned.message.find("server fail-a was lost before answering"), std::string::npos) << replanned.message;
  // The liveliness lease (3 s) and the loss settle time (0.5 s), then a planning of milliseconds.
  EXPECT_LT(failover, 8.0);

  // The hopeless one is planned again with what is left of its 8 s: it times out there, answered.
  ASSERT_EQ(running.result.wait_for(30s), std::future_status::ready) << service.fleetLogs();
  const auto timedOut = running.result.get();
  EXPECT_EQ(timedOut.serverId, "fail-b");
  EXPECT_TRUE(timedOut.status == PlanStatus::TIMEOUT || timedOut.status == PlanStatus::NO_SOLUTION)
      << rmpd::msg::toString(timedOut.status) << ": " << timedOut.message;
  EXPECT_LT(timedOut.serverTime, 8.5) << "the budget counts from the first receipt";
  EXPECT_EQ(client->statistics().failed, 0u);
  EXPECT_EQ(client->statistics().duplicates, 0u);
}

TEST(ServiceFleet, AServerStoppedCleanlyHandsItsRequestsToTheOthers) {
  Service service(59, "fleet-handover");
  service.startFleetServer("stop-a", 1);
  service.startFleetServer("stop-b", 2);
  ASSERT_EQ(service.cli({"scene", "put", "builtin:narrow2d"}).exitCode, 0) << service.fleetLogs();
  auto client = clientOf(service);
  waitForFleet(*client, 2);
  client->waitForScene("narrow2d", 1, 30s);
  std::this_thread::sleep_for(1500ms);

  // stop-a plans an RRT* request (it improves until its budget) and has one more queued.
  rmpd::msg::PlanRequest long_ = quickRequest(1, "stop-a");
  long_.planner = "rrtstar";
  long_.timeBudget = 10.0;
  auto running = client->submit(long_);
  auto queued = client->submit(quickRequest(2, "stop-a"));
  std::this_thread::sleep_for(1000ms);
  service.stopFleetServer("stop-a");  // SIGTERM

  for (auto* plan : {&running, &queued}) {
    ASSERT_EQ(plan->result.wait_for(30s), std::future_status::ready) << service.fleetLogs();
    const auto result = plan->result.get();
    EXPECT_EQ(result.status, PlanStatus::SOLVED) << result.message;
    EXPECT_EQ(result.serverId, "stop-b") << result.message;
    EXPECT_NE(result.message.find("server stop-a was lost before answering"), std::string::npos) << result.message;
  }
  EXPECT_NE(service.fleetServerLog("stop-a").find("hands 2 requests to the fleet"), std::string::npos)
      << service.fleetLogs();
  EXPECT_EQ(client->statistics().duplicates, 0u);
}

TEST(ServiceFleet, AServerThatJoinsUnderLoadTakesWork) {
  Service service(57, "fleet-join");
  service.startFleetServer("join-a", 1);
  ASSERT_EQ(service.cli({"scene", "put", "builtin:narrow2d"}).exitCode, 0) << service.fleetLogs();
  auto client = clientOf(service);
  client->waitForScene("narrow2d", 1, 30s);
  std::vector<rmpd::Client::PendingPlan> pending;
  for (std::uint64_t i = 0; i < 10; ++i) pending.push_back(client->submit(quickRequest(i)));
  // join-b gets the scene from join-a's re-publication, then requests.
  service.startFleetServer("join-b", 1);
  const auto deadline = std::chrono::steady_clock::now() + 30s;
  bool ready = false;
  while (!ready && std::chrono::steady_clock::now() < deadline) {
    for (const auto& status : client->servers())
      for (const auto& info : status.scenes) ready |= status.serverId == "join-b" && info.name == "narrow2d" && info.ready;
    std::this_thread::sleep_for(100ms);
  }
  ASSERT_TRUE(ready) << service.fleetLogs();
  for (std::uint64_t i = 10; i < 40; ++i) pending.push_back(client->submit(quickRequest(i)));
  std::map<std::string, int> answeredBy;
  for (auto& plan : pending) {
    ASSERT_EQ(plan.result.wait_for(60s), std::future_status::ready) << service.fleetLogs();
    const auto result = plan.result.get();
    EXPECT_EQ(result.status, PlanStatus::SOLVED) << result.message;
    ++answeredBy[result.serverId];
  }
  EXPECT_GT(answeredBy["join-b"], 0) << "the new server took none of the 30 requests sent after it joined";
  EXPECT_EQ(answeredBy["join-a"] + answeredBy["join-b"], 40);
  EXPECT_EQ(client->statistics().duplicates, 0u);
}

}  // namespace
