// Requests and scenes across the server's life: cancelling a running request, a server that starts
// after a scene was published, and a server killed with -9 and restarted on its state dir.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include "client/Client.h"
#include "tests/integration/Json.h"
#include "tests/integration/Service.h"
#include "tests/integration/Subprocess.h"
#include "tests/integration/WalledOffScene.h"

namespace {

using Clock = std::chrono::steady_clock;
using rmpd::msg::PlanStatus;
using rmpd::test::Service;
using rmpd::test::walledOffScene;

rmpd::Client::Options clientOptions(const Service& service) {
  rmpd::Client::Options options;
  options.domain = service.domain();
  options.discoveryTimeout = 20.0;
  return options;
}

TEST(ServiceLifecycle, ACancelStopsARunningRequestPromptly) {
  Service service(48, "cancel");
  service.startServer(2);
  rmpd::Client client(clientOptions(service));
  client.waitForServers(std::chrono::seconds(20));
  const auto scene = walledOffScene();
  const auto version = client.nextSceneVersion(scene.name);
  client.putScene(scene, version);
  client.waitForScene(scene.name, version, std::chrono::seconds(30));

  rmpd::msg::PlanRequest request;
  request.scene = scene.name;
  request.planner = "rrtconnect";
  request.instances = 2;
  request.timeBudget = 60.0;
  auto pending = client.submit(request);
  // Long enough to be running, not queued.
  ASSERT_EQ(pending.result.wait_for(std::chrono::milliseconds(1500)), std::future_status::timeout)
      << "the walled-off request must not end on its own";
  const auto cancelled = Clock::now();
  client.cancel(pending.requestId);
  ASSERT_EQ(pending.result.wait_for(std::chrono::seconds(5)), std::future_status::ready)
      << "cancel did not stop the request within 5 s\n"
      << service.serverLog();
  const auto result = pending.result.get();
  const double seconds = std::chrono::duration<double>(Clock::now() - cancelled).count();
  EXPECT_EQ(rmpd::msg::toString(result.status), "CANCELLED") << result.message;
  EXPECT_LT(seconds, 2.0) << "cancel should be prompt";

  // The CLI: Ctrl-C sends a Cancel and still prints the one answer.
  const std::string out = service.workDir() + "/cli-cancel.out";
  rmpd::test::ChildProcess cli({Service::binary("rmpd"), "--domain", std::to_string(service.domain()), "plan",
                                "--scene", scene.name, "--planner", "rrtconnect", "--time", "60", "--json"},
                               service.env(), out);
  std::this_thread::sleep_for(std::chrono::milliseconds(2500));
  kill(cli.pid(), SIGINT);
  const auto deadline = Clock::now() + std::chrono::seconds(10);
  while (cli.running() && Clock::now() < deadline) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_FALSE(cli.running()) << "the CLI did not end after Ctrl-C";
  EXPECT_EQ(cli.stop(), 1);
  std::ifstream in(out);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("\"status\":\"CANCELLED\""), std::string::npos) << text.str();
}

TEST(ServiceLifecycle, AServerStartedAfterASceneWasPublishedStillReceivesIt) {
  Service service(49, "late");
  rmpd::Client client(clientOptions(service));
  const auto scene = walledOffScene();
  client.putScene(scene, 5);  // no server yet
  service.startServer(2);
  const auto server = client.waitForScene(scene.name, 5, std::chrono::seconds(30));
  EXPECT_FALSE(server.serverId.empty());

  rmpd::msg::PlanRequest request;
  request.scene = scene.name;
  request.start = {2.0, 2.0};
  request.goal = {6.0, 12.0};  // same side of the wall
  request.timeBudget = 10.0;
  const auto result = client.plan(request).get();
  EXPECT_EQ(rmpd::msg::toString(result.status), "SOLVED") << result.message;
  EXPECT_EQ(result.sceneVersion, 5u);
}

TEST(ServiceLifecycle, AServerKilledWithSigkillServesItsScenesAgainAfterARestart) {
  Service service(50, "restart");
  service.startServer(2);
  ASSERT_EQ(service.cli({"scene", "put", "builtin:corridor"}).exitCode, 0) << service.serverLog();
  const auto before = rmpd::test::parseJson(service.cli({"plan", "--scene", "corridor", "--json"}).out);
  ASSERT_EQ(before.at("status").get<std::string>(), "SOLVED") << before.at("message").get<std::string>();

  service.killServer();
  // Nobody holds the scene now but the dead server's state dir: the uploading CLI has exited.
  service.startServer(2);
  const auto after = service.cli({"plan", "--scene", "corridor", "--json", "--wait", "20"});
  ASSERT_EQ(after.exitCode, 0) << after.out << after.err << "\nserver log:\n" << service.serverLog();
  const auto json = rmpd::test::parseJson(after.out);
  EXPECT_EQ(json.at("status").get<std::string>(), "SOLVED");
  EXPECT_EQ(json.at("scene_version").get<double>(), before.at("scene_version").get<double>());
  EXPECT_NE(json.at("server").get<std::string>(), "") << "answered by the restarted server";
}

TEST(ServiceLifecycle, TheSceneStoreKeepsAWholeVersionThroughKillsDuringUploads) {
  Service service(62, "store-kills");
  // Each round uploads a new version of "churn" (wallhole and corridor in turn, so that versions
  // differ in size and content) from a CLI that dies with the server: only the state dir remains.
  for (int round = 0; round < 6; ++round) {
    service.startServer(2);
    const std::string log = service.serverLog();
    EXPECT_EQ(log.find("scene store: skipping"), std::string::npos) << "round " << round << ":\n" << log;
    EXPECT_EQ(log.find("is invalid, skipped"), std::string::npos) << "round " << round << ":\n" << log;
    std::vector<std::string> argv{Service::binary("rmpd"), "--domain", std::to_string(service.domain()), "scene",
                                  "put", round % 2 == 0 ? "builtin:wallhole" : "builtin:corridor", "--name", "churn",
                                  "--version", std::to_string(round + 1), "--wait", "30"};
    rmpd::test::ChildProcess upload(argv, service.env(), service.workDir() + "/upload.log");
    if (round == 0) {
      // The first version completes (ready, so persisted): from then on there is an old version to keep.
      while (upload.running()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    } else {
      // Killed at a different moment of the discovery, build and write each round.
      std::this_thread::sleep_for(std::chrono::milliseconds(200 * round));
    }
    service.killServer();
    upload.kill9();
  }
  service.startServer(2);
  EXPECT_EQ(service.serverLog().find("scene store: skipping"), std::string::npos) << service.serverLog();
  const auto status = rmpd::test::parseJson(service.cli({"status", "--json"}).out);
  bool served = false;
  for (const auto& scene : status.at("servers").front().at("scenes"))
    served |= scene.at("name").get<std::string>() == "churn";
  ASSERT_TRUE(served) << "version 1 was ready before the first kill; nothing may lose it:\n" << service.serverLog();
  const auto plan = service.cli({"plan", "--scene", "churn", "--json", "--wait", "20"});
  ASSERT_EQ(plan.exitCode, 0) << plan.out << plan.err << service.serverLog();
  EXPECT_EQ(rmpd::test::parseJson(plan.out).at("status").get<std::string>(), "SOLVED");
}

TEST(ServiceLifecycle, ARequestPendingOnAServerThatDiesFailsClearlyInsteadOfHanging) {
  Service service(53, "death");
  service.startServer(2);
  rmpd::Client client(clientOptions(service));
  client.waitForServers(std::chrono::seconds(20));
  const auto scene = walledOffScene();
  client.putScene(scene, 1);
  client.waitForScene(scene.name, 1, std::chrono::seconds(30));

  rmpd::msg::PlanRequest request;
  request.scene = scene.name;
  request.planner = "rrtconnect";
  request.timeBudget = 120.0;
  auto pending = client.submit(request);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  service.killServer();
  // The server's liveliness lease (3 s) plus the client's grace (3 s), not the 120 s budget.
  ASSERT_EQ(pending.result.wait_for(std::chrono::seconds(15)), std::future_status::ready);
  try {
    pending.result.get();
    FAIL() << "a dead server cannot have answered";
  } catch (const rmpd::ServiceUnavailable& e) {
    EXPECT_NE(std::string(e.what()).find("disappeared"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(client.servers().empty());
  EXPECT_EQ(client.statistics().failed, 1u);
}

}  // namespace
