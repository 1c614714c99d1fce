#include "server/FleetView.h"

#include <algorithm>

namespace rmpd {

FleetView::FleetView(Timing timing) : timing_(timing) {}

void FleetView::seen(const msg::ServerStatus& status, Clock::time_point now) {
  auto [it, added] = members_.try_emplace(status.serverId, Member{status, now, now, std::nullopt});
  Member& member = it->second;
  if (!added) {
    const bool restarted = member.status.incarnation != status.incarnation;
    if (restarted && !member.lostAt) member.lostAt = now;
    if (member.lostAt) {
      // Back (a restart, or liveliness regained): a new member that joins from now on.
      member.joined = now;
      member.lostAt.reset();
    }
    member.status = status;
    member.lastSeen = now;
  }
}

void FleetView::lost(const std::string& serverId, Clock::time_point now) {
  if (const auto it = members_.find(serverId); it != members_.end() && !it->second.lostAt) it->second.lostAt = now;
}

bool FleetView::live(const Member& member, Clock::time_point now) const {
  return !member.lostAt && now - member.lastSeen <= timing_.staleAfter;
}

bool FleetView::isLive(const std::string& serverId, Clock::time_point now) const {
  const auto it = members_.find(serverId);
  return it != members_.end() && live(it->second, now);
}

std::optional<FleetView::Clock::time_point> FleetView::incarnationStart(const std::string& serverId) const {
  const auto it = members_.find(serverId);
  if (it == members_.end()) return std::nullopt;
  return it->second.joined;
}

std::optional<FleetView::Clock::duration> FleetView::lostFor(const std::string& serverId, Clock::time_point now) const {
  const auto it = members_.find(serverId);
  if (it == members_.end()) return std::nullopt;
  const Member& member = it->second;
  if (member.lostAt) return now - *member.lostAt;
  if (now - member.lastSeen > timing_.staleAfter) return now - (member.lastSeen + timing_.staleAfter);
  return std::nullopt;
}

std::vector<std::string> FleetView::candidates(const std::string& scene, Clock::time_point now) const {
  std::vector<std::string> holding, joined, alive;
  for (const auto& [id, member] : members_) {
    if (!live(member, now)) continue;
    alive.push_back(id);
    if (now - member.joined < timing_.joinDelay) continue;
    joined.push_back(id);
    if (std::any_of(member.status.scenes.begin(), member.status.scenes.end(),
                    [&](const msg::SceneInfo& info) { return info.name == scene && info.ready; }))
      holding.push_back(id);
  }
  if (!holding.empty()) return holding;
  return joined.empty() ? alive : joined;
}

std::vector<msg::ServerStatus> FleetView::live(Clock::time_point now) const {
  std::vector<msg::ServerStatus> out;
  for (const auto& [id, member] : members_)
    if (live(member, now)) out.push_back(member.status);
  return out;
}

}  // namespace rmpd
