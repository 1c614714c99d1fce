// Every class of malformed input gets its status and a message naming the problem, and the server
// goes on serving: after each bad request or scene, a good request is SOLVED.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <thread>

#include "client/Client.h"
#include "common/problems/SceneLoader.h"
#include "idl/DdsParticipant.h"
#include "idl/DdsWriter.h"
#include "idl/Topics.h"
#include "tests/integration/Service.h"
#include "tests/integration/WalledOffScene.h"

namespace {

using rmpd::msg::PlanRequest;
using rmpd::msg::PlanResult;
using rmpd::msg::PlanStatus;
using rmpd::test::Service;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

class ServiceBadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    service_ = std::make_unique<Service>(47, "badinput");
    service_->startServer(2);
    ASSERT_EQ(service_->cli({"scene", "put", "builtin:wallhole"}).exitCode, 0) << service_->serverLog();
    ASSERT_EQ(service_->cli({"scene", "put", "builtin:narrow2d"}).exitCode, 0) << service_->serverLog();
    rmpd::Client::Options options;
    options.domain = service_->domain();
    client_ = std::make_unique<rmpd::Client>(options);
    client_->waitForServers(std::chrono::seconds(20));
    scene_ = rmpd::builtinScene("wallhole");
  }

  PlanRequest good() const {
    PlanRequest r;
    r.scene = "wallhole";
    r.start = scene_.defaultQuery->start;
    r.goal = scene_.defaultQuery->goal;
    r.instances = 1;
    r.timeBudget = 2.0;  // its bad variants are refused before planning; it need not be solved
    r.seed = 3;
    return r;
  }

  /** A request the server solves in milliseconds: the proof that it goes on serving. */
  PlanRequest healthy() const {
    PlanRequest r;
    r.scene = "narrow2d";
    r.timeBudget = 10.0;
    r.seed = 5;
    return r;
  }

  std::string solvedOrWhy(const PlanRequest& request) {
    const PlanResult result = plan(request);
    return result.status == PlanStatus::SOLVED ? "SOLVED"
                                               : rmpd::msg::toString(result.status) + ": " + result.message;
  }

  PlanResult plan(const PlanRequest& request) {
    auto future = client_->plan(request);
    if (future.wait_for(std::chrono::seconds(60)) != std::future_status::ready) {
      ADD_FAILURE() << "no answer\n" << service_->serverLog();
      return {};
    }
    return future.get();
  }

  /** `request` gets `status` with a message containing `words`; then a good request is SOLVED. */
  void expectStatus(const PlanRequest& request, PlanStatus status, const std::string& words) {
    const PlanResult result = plan(request);
    EXPECT_EQ(rmpd::msg::toString(result.status), rmpd::msg::toString(status)) << result.message;
    EXPECT_NE(result.message.find(words), std::string::npos)
        << "message '" << result.message << "' should mention '" << words << "'";
    EXPECT_EQ(solvedOrWhy(healthy()), "SOLVED") << "the server must go on serving";
  }

  std::unique_ptr<Service> service_;
  std::unique_ptr<rmpd::Client> client_;
  rmpd::SceneDescription scene_;
};

TEST_F(ServiceBadInput, EachBadRequestGetsItsStatusAndTheServerGoesOn) {
  ASSERT_EQ(solvedOrWhy(healthy()), "SOLVED");
  // The well-formed SE(3) request the bad ones below are made from is at least answered.
  EXPECT_NE(plan(good()).serverId, "");
  const auto& lo = scene_.lowerBounds.empty() ? std::vector<double>{-1e3, -1e3, -1e3} : scene_.lowerBounds;

  auto r = good();
  r.start.pop_back();
  expectStatus(r, PlanStatus::BAD_REQUEST, "start");

  r = good();
  r.goal.push_back(1.0);
  expectStatus(r, PlanStatus::BAD_REQUEST, "goal");

  r = good();
  r.start[0] = kNaN;
  expectStatus(r, PlanStatus::BAD_REQUEST, "finite");

  r = good();
  r.goal[1] = kInf;
  expectStatus(r, PlanStatus::BAD_REQUEST, "finite");

  r = good();
  r.start[0] = lo[0] - 1000.0;
  expectStatus(r, PlanStatus::INVALID_START, "start");

  r = good();
  r.goal[0] = lo[0] - 1000.0;
  expectStatus(r, PlanStatus::INVALID_GOAL, "goal");

  r = good();
  r.planner = "warp-drive";
  expectStatus(r, PlanStatus::BAD_REQUEST, "warp-drive");

  r = good();
  r.scene = "no-such-scene";
  expectStatus(r, PlanStatus::UNKNOWN_SCENE, "no-such-scene");

  r = good();
  r.sceneVersion = 1;  // versions are milliseconds since 1970: 1 is long gone
  expectStatus(r, PlanStatus::SCENE_VERSION_MISMATCH, "version");

  r = good();
  r.timeBudget = 0.0;
  expectStatus(r, PlanStatus::BAD_REQUEST, "budget");

  r = good();
  r.timeBudget = -5.0;
  expectStatus(r, PlanStatus::BAD_REQUEST, "budget");

  r = good();
  r.timeBudget = kNaN;
  expectStatus(r, PlanStatus::BAD_REQUEST, "budget");

  r = good();
  r.instances = 100000;
  expectStatus(r, PlanStatus::BAD_REQUEST, "instances");

  r = good();
  r.goal.clear();
  expectStatus(r, PlanStatus::BAD_REQUEST, "goal");
}

TEST_F(ServiceBadInput, MalformedScenesAreRejectedAndTheServerGoesOn) {
  // Client::putScene validates; a broken or hostile publisher would not, so publish raw.
  rmpd::dds::Participant participant(service_->domain());
  rmpd::dds::Topic<rmpd::msg::Scene> topic(participant);
  rmpd::dds::Writer<rmpd::msg::Scene> writer(participant, topic, {.partition = "", .autoDispose = false});
  ASSERT_TRUE(writer.waitForReaders(1, std::chrono::seconds(10)));

  std::vector<rmpd::msg::Scene> bad;
  {
    rmpd::msg::Scene s{scene_, 1};
    s.description.name = "bad-empty-mesh";
    s.description.environment = {};
    bad.push_back(s);
  }
  {
    rmpd::msg::Scene s{scene_, 1};
    s.description.name = "bad-index";
    s.description.environment.triangles[0][1] = 1 << 30;
    bad.push_back(s);
  }
  {
    rmpd::msg::Scene s{scene_, 1};
    s.description.name = "bad-no-robot";
    s.description.robot.clear();
    bad.push_back(s);
  }
  {
    rmpd::msg::Scene s;
    s.version = 1;
    s.description.name = "bad-absurd-bitmap";
    s.description.space = rmpd::SpaceKind::R2;
    s.description.bitmap.width = 1 << 30;
    s.description.bitmap.height = 1 << 30;
    s.description.bitmap.occupied.assign(16, 0);
    bad.push_back(s);
  }
  {
    rmpd::msg::Scene s{scene_, 1};
    s.description.name = "bad-nan-vertex";
    s.description.environment.vertices[0].x() = kNaN;
    bad.push_back(s);
  }
  for (const auto& s : bad) writer.write(s);

  // Each is reported rejected, with a reason, and never listed as a scene.
  for (const auto& s : bad) {
    try {
      client_->waitForScene(s.description.name, 1, std::chrono::seconds(15));
      ADD_FAILURE() << s.description.name << " was accepted";
    } catch (const rmpd::SceneRejected& e) {
      EXPECT_NE(std::string(e.what()).find(s.description.name), std::string::npos) << e.what();
    } catch (const rmpd::ServiceUnavailable& e) {
      ADD_FAILURE() << s.description.name << " was neither accepted nor reported rejected: " << e.what();
    }
  }
  for (const auto& server : client_->servers())
    for (const auto& info : server.scenes)
      EXPECT_NE(info.name.rfind("bad-", 0), 0u) << info.name << " was accepted";
  for (const auto& s : bad) {
    SCOPED_TRACE(s.description.name);
    auto r = good();
    r.scene = s.description.name;
    expectStatus(r, PlanStatus::UNKNOWN_SCENE, s.description.name);
  }
}

TEST_F(ServiceBadInput, TheCliShowsTheServersVerdict) {
  const auto unknown = service_->cli({"plan", "--scene", "nowhere", "--json"});
  EXPECT_EQ(unknown.exitCode, 1);
  EXPECT_NE(unknown.out.find("\"status\":\"UNKNOWN_SCENE\""), std::string::npos) << unknown.out;
  const auto dimension = service_->cli({"plan", "--scene", "wallhole", "--start", "0 0", "--goal", "1 1"});
  EXPECT_EQ(dimension.exitCode, 1);
  EXPECT_NE(dimension.out.find("BAD_REQUEST"), std::string::npos) << dimension.out;
  const auto usage = service_->cli({"plan", "--scene", "wallhole", "--time", "soon"});
  EXPECT_EQ(usage.exitCode, 2);
  EXPECT_NE(usage.err.find("--time: expects a number, got 'soon'"), std::string::npos) << usage.err;
}

}  // namespace

namespace {

TEST(ServiceLimits, AScenePastATriangleByteOrSceneLimitAndRequestsPastTheClientLimitAreRefusedByName) {
  Service service(63, "limits");
  service.startServer(1, {"--max-triangles", "100", "--max-scene-bytes", "4500", "--max-scenes", "2",
                          "--max-client-requests", "2"});
  // corridor has 132 triangles in 4,020 bytes, wallhole 84 in 2,676, cage 5,024 bytes (each 40 of them
  // the arm's members, empty here).
  const auto big = service.cli({"scene", "put", "builtin:corridor", "--wait", "20"});
  EXPECT_EQ(big.exitCode, 2) << big.out << big.err;
  EXPECT_NE(big.err.find("over this server's limit of 100 (rmpd-server --max-triangles)"), std::string::npos) << big.err;
  const auto heavy = service.cli({"scene", "put", "builtin:cage", "--wait", "20"});
  EXPECT_EQ(heavy.exitCode, 2) << heavy.out << heavy.err;
  EXPECT_NE(heavy.err.find("is 5024 bytes on the wire, over this server's limit of 4500 (rmpd-server --max-scene-bytes)"),
            std::string::npos)
      << heavy.err;
  ASSERT_EQ(service.cli({"scene", "put", "builtin:wallhole"}).exitCode, 0) << service.serverLog();

  rmpd::Client::Options options;
  options.domain = service.domain();
  options.discoveryTimeout = 20.0;
  rmpd::Client client(options);
  const auto walled = rmpd::test::walledOffScene();  // a request on it runs its whole budget
  client.putScene(walled, 1);
  client.waitForScene(walled.name, 1, std::chrono::seconds(30));
  const auto third = service.cli({"scene", "put", "builtin:narrow2d", "--wait", "20"});
  EXPECT_EQ(third.exitCode, 2) << third.out << third.err;
  EXPECT_NE(third.err.find("--max-scenes 2"), std::string::npos) << third.err;

  std::vector<rmpd::Client::PendingPlan> pending;
  for (int i = 0; i < 4; ++i) {
    rmpd::msg::PlanRequest request;
    request.scene = walled.name;
    request.planner = "rrtconnect";
    request.timeBudget = 2.0;
    pending.push_back(client.submit(request));
  }
  int overloaded = 0;
  for (auto& plan : pending) {
    const auto result = plan.result.get();
    if (result.status == PlanStatus::OVERLOADED) {
      ++overloaded;
      EXPECT_NE(result.message.find("per client (rmpd-server --max-client-requests)"), std::string::npos)
          << result.message;
    }
  }
  EXPECT_EQ(overloaded, 2) << "two in flight (one running, one queued), two beyond the limit";
}

}  // namespace
