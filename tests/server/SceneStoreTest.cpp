#include "server/SceneStore.h"

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <thread>

#include "common/problems/ProblemBuilder.h"
#include "common/problems/SceneLoader.h"
#include "idl/RequestFailure.h"
#include "common/files/SceneStoreFile.h"

namespace rmpd {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

/** A fresh state directory per test, removed afterwards. */
class SceneStoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() /
          ("rmpd-scene-store-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
  }
  void TearDown() override { fs::remove_all(dir); }

  static msg::Scene scene(const std::string& builtin, std::uint64_t version, const std::string& name = "") {
    msg::Scene s;
    s.description = builtinScene(builtin);
    if (!name.empty()) s.description.name = name;
    s.version = version;
    return s;
  }
  static auto forever() { return SceneStore::Clock::now() + 60s; }

  fs::path dir;
};

TEST_F(SceneStoreTest, BuildsPersistsAndServesAScene) {
  std::atomic<int> ready{0};
  SceneStore store(dir, buildProblem, {[&](const msg::Scene&) { ++ready; }, {}});
  EXPECT_EQ(store.offer(scene("narrow2d", 3)), SceneStore::Offer::ACCEPTED);
  ASSERT_TRUE(store.waitReady("narrow2d", 3, 60s));
  // The listener runs after waiters are woken (it re-publishes the scene, which takes a while).
  for (int i = 0; i < 12000 && ready.load() == 0; ++i) std::this_thread::sleep_for(5ms);  // up to 60 s on a loaded machine
  EXPECT_EQ(ready.load(), 1);
  const SceneSnapshot snapshot = store.acquire("narrow2d", 0, forever(), {});
  ASSERT_TRUE(snapshot.problem);
  EXPECT_EQ(snapshot.version, 3u);
  EXPECT_EQ(snapshot.problem->space(), SpaceKind::R2);
  EXPECT_TRUE(fs::exists(storedScenePath(dir, "narrow2d")));
  const auto infos = store.infos();
  ASSERT_EQ(infos.size(), 1u);
  EXPECT_TRUE(infos[0].ready);
  EXPECT_EQ(infos[0].version, 3u);
}

TEST_F(SceneStoreTest, ARestartedStoreServesWhatWasPersisted) {
  {
    SceneStore store(dir, buildProblem);
    ASSERT_EQ(store.offer(scene("narrow2d", 5, "map")), SceneStore::Offer::ACCEPTED);
    ASSERT_TRUE(store.waitReady("map", 5, 60s));
  }
  SceneStore restarted(dir, buildProblem);
  EXPECT_EQ(restarted.loadPersisted(), 1u);
  ASSERT_TRUE(restarted.waitReady("map", 5, 60s));
  const SceneSnapshot snapshot = restarted.acquire("map", 5, forever(), {});
  EXPECT_EQ(snapshot.version, 5u);
  // The rebuilt problem is the same problem.
  const SceneDescription original = builtinScene("narrow2d");
  EXPECT_EQ(snapshot.problem->defaultQuery()->start, original.defaultQuery->start);
  // The same version arriving again (the uploader's durable sample) is not rebuilt.
  EXPECT_EQ(restarted.offer(scene("narrow2d", 5, "map")), SceneStore::Offer::STALE);
}

TEST_F(SceneStoreTest, ANewVersionReplacesTheOldWithoutDisturbingItsHolders) {
  SceneStore store(dir, buildProblem);
  ASSERT_EQ(store.offer(scene("narrow2d", 1, "s")), SceneStore::Offer::ACCEPTED);
  ASSERT_TRUE(store.waitReady("s", 1, 60s));
  const SceneSnapshot old = store.acquire("s", 1, forever(), {});
  EXPECT_EQ(store.offer(scene("narrow2d", 1, "s")), SceneStore::Offer::STALE);
  ASSERT_EQ(store.offer(scene("narrow2d", 2, "s")), SceneStore::Offer::ACCEPTED);
  // A request for version 2 waits for its build.
  const SceneSnapshot fresh = store.acquire("s", 2, forever(), {});
  EXPECT_EQ(fresh.version, 2u);
  EXPECT_NE(fresh.problem, old.problem);
  ASSERT_TRUE(old.problem);  // still alive for whoever holds it
  EXPECT_EQ(old.problem->stateDimension(), 2u);
  EXPECT_THROW(store.acquire("s", 1, forever(), {}), SceneVersionMismatch);
  EXPECT_EQ(store.acquire("s", 0, forever(), {}).version, 2u);
  EXPECT_EQ(store.offer(scene("narrow2d", 1, "s")), SceneStore::Offer::STALE);
}

TEST_F(SceneStoreTest, RejectsMalformedScenesWithTheReason) {
  SceneStore store(dir, buildProblem);
  msg::Scene empty = scene("wallhole", 1, "empty");
  empty.description.environment = TriangleMesh{};
  std::string reason;
  EXPECT_EQ(store.offer(empty, &reason), SceneStore::Offer::REJECTED);
  EXPECT_FALSE(reason.empty());

  msg::Scene badIndex = scene("wallhole", 1, "bad-index");
  badIndex.description.robot[0].triangles[0][1] = 1'000'000;
  EXPECT_EQ(store.offer(badIndex, &reason), SceneStore::Offer::REJECTED);

  msg::Scene versionZero = scene("narrow2d", 0, "zero");
  EXPECT_EQ(store.offer(versionZero, &reason), SceneStore::Offer::REJECTED);
  EXPECT_NE(reason.find("version 0"), std::string::npos);

  const auto rejections = store.rejections();
  ASSERT_EQ(rejections.size(), 3u);
  EXPECT_EQ(rejections[0].name, "zero");  // newest first
  EXPECT_EQ(rejections[2].name, "empty");
  EXPECT_TRUE(store.infos().empty());
  EXPECT_FALSE(fs::exists(storedScenePath(dir, "empty")));
  try {
    store.acquire("bad-index", 0, forever(), {});
    FAIL() << "a rejected scene must be unknown";
  } catch (const UnknownScene& e) {
    EXPECT_NE(std::string(e.what()).find("was rejected"), std::string::npos) << e.what();
  }
}

TEST_F(SceneStoreTest, AcquireFailsClearlyForUnknownScenesAndStopsOnRequest) {
  SceneStore store(dir, buildProblem);
  EXPECT_THROW(store.acquire("nowhere", 0, forever(), {}), UnknownScene);
  // A build in progress is waited for only until the stop condition fires.
  ASSERT_EQ(store.offer(scene("wallhole", 1)), SceneStore::Offer::ACCEPTED);
  try {
    store.acquire("wallhole", 1, forever(), [] { return true; });
  } catch (const Cancelled&) {
    // expected unless the build was already done
  }
  ASSERT_TRUE(store.waitReady("wallhole", 1, 120s));
  EXPECT_EQ(store.acquire("wallhole", 1, SceneStore::Clock::now(), {}).version, 1u);
}

TEST_F(SceneStoreTest, SkipsAndReportsUnreadableStoredFiles) {
  fs::create_directories(dir);
  std::ofstream(dir / ("junk" + std::string(kStoredSceneExtension))) << "not a protobuf at all";
  SceneStore store(dir, buildProblem);
  EXPECT_EQ(store.loadPersisted(), 0u);
  EXPECT_TRUE(store.infos().empty());
}

}  // namespace
}  // namespace rmpd
