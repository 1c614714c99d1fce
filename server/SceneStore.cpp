#include "server/SceneStore.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <stdexcept>

#include "idl/RequestFailure.h"
#include "common/files/SceneStoreFile.h"

namespace rmpd {

namespace {

double secondsSince(SceneStore::Clock::time_point start) {
  return std::chrono::duration<double>(SceneStore::Clock::now() - start).count();
}

}  // namespace

SceneStore::SceneStore(std::filesystem::path stateDir, Builder builder, Listeners listeners, Limits limits)
    : stateDir_(std::move(stateDir)), builder_(std::move(builder)), listeners_(std::move(listeners)), limits_(limits) {
  if (!builder_) throw std::invalid_argument("SceneStore needs a problem builder");
  builderThread_ = std::thread([this] { builderLoop(); });
}

SceneStore::~SceneStore() { stop(); }

void SceneStore::stop() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  jobsAvailable_.notify_all();
  changed_.notify_all();
  if (builderThread_.joinable()) builderThread_.join();
}

std::size_t SceneStore::loadPersisted() {
  std::size_t queued = 0;
  auto scenes = loadStoredScenes(stateDir_, [](const std::filesystem::path& file, const std::string& reason) {
    spdlog::error("scene store: skipping '{}': {}", file.string(), reason);
  });
  for (auto& scene : scenes) {
    const std::string name = scene.description.name;
    const std::uint64_t version = scene.version;
    try {
      scene.description.validate();
    } catch (const std::exception& e) {
      spdlog::error("scene store: stored scene '{}'@{} is invalid, skipped: {}", name, version, e.what());
      continue;
    }
    if (accept(std::move(scene), /*persist=*/false)) {
      spdlog::info("scene store: loaded '{}'@{} from {}", name, version, stateDir_.string());
      ++queued;
    }
  }
  return queued;
}

SceneStore::Offer SceneStore::offer(msg::Scene scene, std::string* reason, std::size_t wireBytes) {
  const std::string name = scene.description.name;
  const std::uint64_t version = scene.version;
  std::string why;
  if (version == 0) {
    why = "scene '" + name + "': version 0 is reserved (a request's \"any version\"); versions start at 1";
  } else {
    {
      const std::lock_guard lock(mutex_);
      const auto it = entries_.find(name);
      if (it != entries_.end() && version <= it->second.latest) return Offer::STALE;
      if (it == entries_.end() && entries_.size() >= limits_.maxScenes)
        why = "scene '" + name + "': this server holds " + std::to_string(entries_.size()) +
              " scenes, its limit (rmpd-server --max-scenes " + std::to_string(limits_.maxScenes) +
              "); replace one by publishing a new version of it";
    }
    if (why.empty() && wireBytes > limits_.maxSceneBytes)
      why = "scene '" + name + "'@" + std::to_string(version) + " is " + std::to_string(wireBytes) +
            " bytes on the wire, over this server's limit of " + std::to_string(limits_.maxSceneBytes) +
            " (rmpd-server --max-scene-bytes)";
    std::size_t triangles = scene.description.environment.triangles.size();
    for (const auto& part : scene.description.robot) triangles += part.triangles.size();
    if (why.empty() && triangles > limits_.maxTriangles)
      why = "scene '" + name + "'@" + std::to_string(version) + " has " + std::to_string(triangles) +
            " triangles, over this server's limit of " + std::to_string(limits_.maxTriangles) +
            " (rmpd-server --max-triangles)";
    if (why.empty()) {
      try {
        scene.description.validate();  // outside the lock: linear in the mesh size
      } catch (const std::exception& e) {
        why = e.what();
      }
    }
  }
  if (!why.empty()) {
    recordRejection(name, version, why);
    if (reason != nullptr) *reason = why;
    return Offer::REJECTED;
  }
  return accept(std::move(scene), /*persist=*/true) ? Offer::ACCEPTED : Offer::STALE;
}

bool SceneStore::accept(msg::Scene&& scene, bool persist) {
  const std::string name = scene.description.name;
  {
    const std::lock_guard lock(mutex_);
    Entry& entry = entries_[name];
    if (scene.version <= entry.latest) return false;  // re-checked: another offer may have won the race
    entry.latest = scene.version;
    if (jobs_.find(name) == jobs_.end()) jobOrder_.push_back(name);
    // A newer version waiting for the builder replaces an older one that has not started.
    jobs_[name] = Job{std::move(scene), persist, Clock::now()};
  }
  jobsAvailable_.notify_one();
  if (listeners_.changed) listeners_.changed();
  return true;
}

void SceneStore::builderLoop() {
  for (;;) {
    Job job;
    {
      std::unique_lock lock(mutex_);
      jobsAvailable_.wait(lock, [this] { return stopping_ || !jobOrder_.empty(); });
      if (stopping_) return;
      const std::string name = jobOrder_.front();
      jobOrder_.pop_front();
      auto it = jobs_.find(name);
      job = std::move(it->second);
      jobs_.erase(it);
    }
    build(std::move(job));
  }
}

void SceneStore::build(Job job) {
  const std::string name = job.scene.description.name;
  const std::uint64_t version = job.scene.version;
  const auto start = Clock::now();
  ProblemPtr problem;
  std::string failure;
  try {
    problem = builder_(job.scene.description);
    if (!problem) throw std::runtime_error("the problem builder returned nothing");
    // Persisted before it is reported ready, so that a ready scene survives a crash of the server.
    if (job.persist) saveStoredScene(stateDir_, job.scene);
  } catch (const std::exception& e) {
    failure = e.what();
  }
  const double buildTime = secondsSince(start);
  bool becameReady = false;
  {
    const std::lock_guard lock(mutex_);
    Entry& entry = entries_[name];
    if (failure.empty() && entry.latest == version) {
      entry.ready = SceneSnapshot{name, version, std::move(problem)};
      becameReady = true;
    } else if (!failure.empty() && entry.latest == version) {
      // Fall back to the version still ready, if any; a newer accepted version would have its own job.
      entry.latest = entry.ready.version;
      if (!entry.ready.problem) entries_.erase(name);
    }
  }
  if (!failure.empty()) {
    spdlog::error("scene '{}'@{} rejected after {:.3f} s: {}", name, version, buildTime, failure);
    recordRejection(name, version, failure);  // notifies `changed`
  } else if (becameReady) {
    spdlog::info("scene '{}'@{} ready: built in {:.3f} s, {:.3f} s after it was received", name, version, buildTime,
                 secondsSince(job.accepted));
  } else {
    spdlog::info("scene '{}'@{} built but already superseded", name, version);
  }
  changed_.notify_all();
  if (becameReady && listeners_.changed) listeners_.changed();
  if (becameReady && listeners_.ready) {
    try {
      listeners_.ready(job.scene);
    } catch (const std::exception& e) {
      spdlog::warn("scene '{}'@{}: ready listener failed: {}", name, version, e.what());
    }
  }
}

void SceneStore::reject(const std::string& name, std::uint64_t version, const std::string& reason) {
  recordRejection(name, version, reason);
}

void SceneStore::recordRejection(const std::string& name, std::uint64_t version, const std::string& reason) {
  {
    const std::lock_guard lock(mutex_);
    std::erase_if(rejections_, [&name](const msg::SceneRejection& r) { return r.name == name; });
    rejections_.push_front(msg::SceneRejection{name, version, reason});
    if (rejections_.size() > kMaxRejections) rejections_.pop_back();
  }
  changed_.notify_all();
  if (listeners_.changed) listeners_.changed();
}

SceneSnapshot SceneStore::acquire(const std::string& name, std::uint64_t version, Clock::time_point deadline,
                                  const std::function<bool()>& stop) const {
  std::unique_lock lock(mutex_);
  for (;;) {
    const auto it = entries_.find(name);
    if (it == entries_.end()) {
      std::string message = "scene '" + name + "' is not known to this server";
      for (const auto& r : rejections_)
        if (r.name == name) message += " (version " + std::to_string(r.version) + " was rejected: " + r.reason + ")";
      throw UnknownScene(message);
    }
    const Entry& entry = it->second;
    const bool readyMatches = entry.ready.problem && (version == 0 || version == entry.ready.version);
    if (readyMatches) return entry.ready;
    const bool pendingMatches = version == 0 || version == entry.latest;
    if (!pendingMatches) {
      std::string held = "version " + std::to_string(entry.latest);
      if (entry.ready.problem && entry.ready.version != entry.latest)
        held += " (version " + std::to_string(entry.ready.version) + " ready)";
      throw SceneVersionMismatch("scene '" + name + "' is at " + held + ", the request planned against version " +
                                 std::to_string(version));
    }
    // The requested version is being built: wait, within the request's own budget.
    if (stopping_) throw std::runtime_error("the scene store is stopping");
    if (stop && stop()) throw Cancelled("cancelled while scene '" + name + "' was being built");
    const auto now = Clock::now();
    if (now >= deadline)
      throw DeadlineExpired("the time budget ran out while scene '" + name + "'@" + std::to_string(entry.latest) +
                            " was still being built");
    // Short waits: the stop condition (a Cancel) is not a notifier of changed_.
    changed_.wait_until(lock, std::min(deadline, now + std::chrono::milliseconds(20)));
  }
}

std::vector<msg::SceneInfo> SceneStore::infos() const {
  const std::lock_guard lock(mutex_);
  std::vector<msg::SceneInfo> list;
  for (const auto& [name, entry] : entries_) {
    if (entry.ready.problem) list.push_back(msg::SceneInfo{name, entry.ready.version, true});
    if (entry.latest != entry.ready.version || !entry.ready.problem)
      list.push_back(msg::SceneInfo{name, entry.latest, false});
  }
  return list;
}

std::vector<msg::SceneRejection> SceneStore::rejections() const {
  const std::lock_guard lock(mutex_);
  return {rejections_.begin(), rejections_.end()};
}

bool SceneStore::waitReady(const std::string& name, std::uint64_t version, std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  return changed_.wait_for(lock, timeout, [&] {
    const auto it = entries_.find(name);
    return it != entries_.end() && it->second.ready.problem && (version == 0 || it->second.ready.version >= version);
  });
}

}  // namespace rmpd
