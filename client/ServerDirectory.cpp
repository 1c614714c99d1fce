#include "client/ServerDirectory.h"

#include <algorithm>
#include <sstream>

namespace rmpd {

namespace {

bool listsReady(const msg::ServerStatus& status, const std::string& scene, std::uint64_t version) {
  return std::any_of(status.scenes.begin(), status.scenes.end(), [&](const msg::SceneInfo& info) {
    return info.name == scene && info.ready && info.version >= version;
  });
}

}  // namespace

void ServerDirectory::seen(msg::ServerStatus status, Clock::time_point now) {
  const std::string id = status.serverId;
  lost_.erase(id);
  servers_[id] = Entry{std::move(status), now};
  // A server gone is remembered only while some status still lists it (ids may be new at every start).
  std::erase_if(lost_, [&](const std::string& gone) {
    return std::none_of(servers_.begin(), servers_.end(), [&](const auto& server) {
      const auto& peers = server.second.status.peers;
      return std::find(peers.begin(), peers.end(), gone) != peers.end();
    });
  });
}

void ServerDirectory::lost(const std::string& serverId) {
  servers_.erase(serverId);
  lost_.insert(serverId);
}

void ServerDirectory::forgetStale(Clock::time_point now, Clock::duration staleAfter) {
  for (auto it = servers_.begin(); it != servers_.end();) {
    if (now - it->second.lastSeen <= staleAfter) {
      ++it;
      continue;
    }
    lost_.insert(it->first);
    it = servers_.erase(it);
  }
}

bool ServerDirectory::hasUndiscoveredPeers() const {
  for (const auto& [id, entry] : servers_)
    for (const std::string& peer : entry.status.peers)
      if (servers_.count(peer) == 0 && lost_.count(peer) == 0) return true;
  return false;
}

std::vector<msg::ServerStatus> ServerDirectory::statuses() const {
  std::vector<msg::ServerStatus> out;
  out.reserve(servers_.size());
  for (const auto& [id, entry] : servers_) out.push_back(entry.status);
  return out;
}

std::optional<msg::ServerStatus> ServerDirectory::holdingReady(const std::string& scene,
                                                               std::uint64_t version) const {
  for (const auto& [id, entry] : servers_)
    if (listsReady(entry.status, scene, version)) return entry.status;
  return std::nullopt;
}

std::optional<std::string> ServerDirectory::rejection(const std::string& scene, std::uint64_t version) const {
  for (const auto& [id, entry] : servers_)
    for (const auto& rejected : entry.status.rejectedScenes)
      if (rejected.name == scene && rejected.version == version)
        return "server " + id + " rejected scene " + scene + "@" + std::to_string(version) + ": " +
               rejected.reason;
  return std::nullopt;
}

std::uint64_t ServerDirectory::nextSceneVersion(const std::string& scene, std::uint64_t atLeast) const {
  std::uint64_t version = atLeast;
  for (const auto& [id, entry] : servers_)
    for (const auto& info : entry.status.scenes)
      if (info.name == scene) version = std::max(version, info.version + 1);
  return version;
}

std::string ServerDirectory::pick(const msg::PlanRequest& request, std::mt19937_64& random) {
  std::vector<Entry*> holding;
  for (auto& [id, entry] : servers_)
    if (listsReady(entry.status, request.scene, request.sceneVersion)) holding.push_back(&entry);
  if (holding.empty()) return {};
  const auto load = [](const Entry* entry) {
    const auto& s = entry->status;
    return static_cast<double>(s.queueDepth + s.activeRequests + entry->sentSinceStatus) /
           std::max(s.threads, 1u);
  };
  std::uniform_int_distribution<std::size_t> draw(0, holding.size() - 1);
  Entry* first = holding[draw(random)];
  Entry* second = holding[draw(random)];
  Entry* chosen = load(second) < load(first) ? second : first;
  ++chosen->sentSinceStatus;
  return chosen->status.serverId;
}

std::string ServerDirectory::describe(const std::string& scene) const {
  if (servers_.empty()) return "no server is alive";
  std::ostringstream text;
  for (const auto& [id, entry] : servers_) {
    text << (text.tellp() > 0 ? "; " : "") << "server " << id << " lists ";
    bool any = false;
    for (const auto& info : entry.status.scenes) {
      if (info.name != scene) continue;
      text << scene << '@' << info.version << (info.ready ? " ready" : " not ready yet");
      any = true;
    }
    if (!any) text << "no scene '" << scene << "'";
  }
  return text.str();
}

}  // namespace rmpd
