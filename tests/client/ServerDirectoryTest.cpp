#include <gtest/gtest.h>

#include <map>

#include "client/ServerDirectory.h"

namespace rmpd {
namespace {

using Clock = ServerDirectory::Clock;

msg::ServerStatus server(const std::string& id, unsigned queued, unsigned threads,
                         std::vector<msg::SceneInfo> scenes = {}) {
  msg::ServerStatus status;
  status.serverId = id;
  status.queueDepth = queued;
  status.threads = threads;
  status.scenes = std::move(scenes);
  return status;
}

TEST(ServerDirectory, KeepsTheLastStatusOfEachLiveServer) {
  ServerDirectory servers;
  const auto now = Clock::now();
  servers.seen(server("b", 0, 1), now);
  servers.seen(server("a", 0, 1), now);
  servers.seen(server("b", 3, 1), now);
  ASSERT_EQ(servers.size(), 2u);
  const auto statuses = servers.statuses();
  EXPECT_EQ(statuses[0].serverId, "a");  // ordered by id
  EXPECT_EQ(statuses[1].queueDepth, 3u);
  servers.lost("a");
  EXPECT_EQ(servers.size(), 1u);
  servers.forgetStale(now + std::chrono::seconds(10), std::chrono::seconds(5));
  EXPECT_TRUE(servers.empty());
}

// Discovery finds the servers one at a time: a request written when only the first is known would
// reach no other, and none could plan it again if that one died.
TEST(ServerDirectory, AServerListingAPeerNotYetSeenMeansDiscoveryIsNotDone) {
  ServerDirectory servers;
  const auto now = Clock::now();
  auto a = server("a", 0, 1);
  a.peers = {"b", "c"};
  servers.seen(a, now);
  EXPECT_TRUE(servers.hasUndiscoveredPeers());
  servers.seen(server("b", 0, 1), now);
  EXPECT_TRUE(servers.hasUndiscoveredPeers());
  servers.lost("c");  // seen leaving: not waited for, though a's status still lists it
  EXPECT_FALSE(servers.hasUndiscoveredPeers());
  a.peers = {"b"};
  servers.seen(a, now);  // a no longer lists c: forgotten, so a status listing it again is waited for
  auto stale = server("b", 0, 1);
  stale.peers = {"c"};
  servers.seen(stale, now);
  EXPECT_TRUE(servers.hasUndiscoveredPeers());
  servers.seen(server("c", 0, 1), now);
  servers.forgetStale(now + std::chrono::seconds(10), std::chrono::seconds(5));
  servers.seen(a, now + std::chrono::seconds(10));  // b and c went quiet: gone, not undiscovered
  EXPECT_FALSE(servers.hasUndiscoveredPeers());
}

TEST(ServerDirectory, FindsTheServerHoldingAReadySceneAndTheOneThatRefusedIt) {
  ServerDirectory servers;
  const auto now = Clock::now();
  servers.seen(server("a", 0, 1, {{"apartment", 4, false}}), now);
  EXPECT_FALSE(servers.holdingReady("apartment", 4));
  EXPECT_EQ(servers.describe("apartment"), "server a lists apartment@4 not ready yet");
  EXPECT_EQ(servers.describe("cage"), "server a lists no scene 'cage'");
  servers.seen(server("b", 0, 1, {{"apartment", 5, true}}), now);
  ASSERT_TRUE(servers.holdingReady("apartment", 4));
  EXPECT_EQ(servers.holdingReady("apartment", 4)->serverId, "b");
  EXPECT_FALSE(servers.holdingReady("apartment", 6));

  auto refusing = server("c", 0, 1);
  refusing.rejectedScenes.push_back({"cage", 7, "no triangles"});
  servers.seen(refusing, now);
  EXPECT_EQ(servers.rejection("cage", 7), "server c rejected scene cage@7: no triangles");
  EXPECT_FALSE(servers.rejection("cage", 8));
  EXPECT_EQ(ServerDirectory().describe("cage"), "no server is alive");
}

TEST(ServerDirectory, NextSceneVersionPassesEveryListedVersion) {
  ServerDirectory servers;
  servers.seen(server("a", 0, 1, {{"apartment", 900, true}}), Clock::now());
  EXPECT_EQ(servers.nextSceneVersion("apartment", 100), 901u);
  EXPECT_EQ(servers.nextSceneVersion("apartment", 2000), 2000u);
  EXPECT_EQ(servers.nextSceneVersion("cage", 100), 100u);
}

TEST(ServerDirectory, PicksTheLessLoadedOfTwoServersHoldingTheScene) {
  ServerDirectory servers;
  const auto now = Clock::now();
  servers.seen(server("busy", 8, 2, {{"apartment", 1, true}}), now);
  servers.seen(server("idle", 0, 2, {{"apartment", 1, true}}), now);
  servers.seen(server("elsewhere", 0, 8), now);  // does not hold the scene
  msg::PlanRequest request;
  request.scene = "apartment";
  std::mt19937_64 random(7);
  std::map<std::string, int> picked;
  for (int i = 0; i < 200; ++i) ++picked[servers.pick(request, random)];
  EXPECT_EQ(picked.count("elsewhere"), 0u);
  // "idle" wins every draw that includes it until the requests sent it (counted since its status)
  // make it busier than "busy" (8 per 2 threads): 16 of them; then they share.
  EXPECT_GT(picked["idle"], picked["busy"]);
  request.scene = "cage";
  EXPECT_EQ(servers.pick(request, random), "");
}

}  // namespace
}  // namespace rmpd
