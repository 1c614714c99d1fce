#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "common/core/Problem.h"
#include "idl/Messages.h"

namespace rmpd {

/** What one SceneStore holds at most (rmpd-server --max-triangles, --max-scenes, --max-scene-bytes):
 * beyond them a scene is REJECTED with a reason that names the limit, before anything is built. */
struct SceneStoreLimits {
  std::size_t maxTriangles = 2'000'000;  ///< environment and robot together
  std::size_t maxScenes = 256;           ///< distinct scene names
  /// One Scene message, serialised: 256 MiB lets through the largest scene maxTriangles allows (6
  /// million unshared vertices and their indices, 168 MB).
  std::size_t maxSceneBytes = 256u << 20;
};

/** One version of a scene, built and ready: what a request plans on. The Problem is shared and
 * read-only; a request holding a snapshot keeps its version alive after a newer one replaced it. */
struct SceneSnapshot {
  std::string name;
  std::uint64_t version = 0;
  ProblemPtr problem;
};

/** The server's scenes, by name and version.
 *
 * offer() validates a received scene at once (cheap) and hands it to one builder thread, off the
 * request path, which builds its Problem (collision structures, clearance field) once, persists it
 * in the state directory (common/files/SceneStoreFile.h) and only then makes it the scene's ready version: a
 * scene reported ready survives a crash. A higher version replaces a lower one; requests already
 * running keep the snapshot they hold. Thread safe. */
class SceneStore {
 public:
  using Clock = std::chrono::steady_clock;
  using Builder = std::function<ProblemPtr(const SceneDescription&)>;

  struct Listeners {
    std::function<void(const msg::Scene&)> ready;  ///< a version became ready (builder thread)
    std::function<void()> changed;                 ///< the scene list or a rejection changed
  };

  enum class Offer { ACCEPTED, STALE, REJECTED };

  using Limits = SceneStoreLimits;

  SceneStore(std::filesystem::path stateDir, Builder builder, Listeners listeners = {}, Limits limits = {});
  ~SceneStore();
  SceneStore(const SceneStore&) = delete;
  SceneStore& operator=(const SceneStore&) = delete;

  /** Queues every scene persisted in the state directory for building; returns how many. Files that
   * cannot be read are logged and skipped. */
  std::size_t loadPersisted();

  /** A scene received from a client. STALE (ignored) when this version or a newer one is already
   * held; REJECTED (recorded in rejections(), reason in *reason) when it is malformed or beyond the
   * Limits. `wireBytes`: the size of the message it came in (0: not from the wire). */
  Offer offer(msg::Scene scene, std::string* reason = nullptr, std::size_t wireBytes = 0);

  /** Records a rejection decided elsewhere (a wire sample that could not even be converted). */
  void reject(const std::string& name, std::uint64_t version, const std::string& reason);

  /** The snapshot a request for `name` at `version` (0 = any) plans on: the ready version, or the
   * version being built, waited for until `deadline` or until `stop()` returns true.
   * Throws UnknownScene, SceneVersionMismatch, DeadlineExpired or Cancelled (idl/RequestFailure.h). */
  SceneSnapshot acquire(const std::string& name, std::uint64_t version, Clock::time_point deadline,
                        const std::function<bool()>& stop) const;

  /** Every scene: its ready version, and a version being built (ready = false) when there is one. */
  std::vector<msg::SceneInfo> infos() const;
  /** The latest rejection per scene name, newest first. */
  std::vector<msg::SceneRejection> rejections() const;

  /** True once `name` has `version` (0 = any) ready; false on timeout. */
  bool waitReady(const std::string& name, std::uint64_t version, std::chrono::milliseconds timeout) const;

  /** Stops the builder (pending builds are abandoned). Called by the destructor. */
  void stop();

  static constexpr std::size_t kMaxRejections = 32;

 private:
  struct Entry {
    SceneSnapshot ready;        // problem == nullptr while no version is ready
    std::uint64_t latest = 0;   // the highest version accepted: ready, or being built
  };
  struct Job {
    msg::Scene scene;
    bool persist = true;  // false for scenes loaded from the state directory
    Clock::time_point accepted;
  };

  void builderLoop();
  void build(Job job);
  void recordRejection(const std::string& name, std::uint64_t version, const std::string& reason);
  bool accept(msg::Scene&& scene, bool persist);

  std::filesystem::path stateDir_;
  Builder builder_;
  Listeners listeners_;

  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;  // a version became ready or was dropped
  std::condition_variable jobsAvailable_;
  std::map<std::string, Entry> entries_;
  Limits limits_;
  std::map<std::string, Job> jobs_;   // at most one pending build per name: the newest version
  std::deque<std::string> jobOrder_;
  std::deque<msg::SceneRejection> rejections_;
  bool stopping_ = false;
  std::thread builderThread_;
};

}  // namespace rmpd
