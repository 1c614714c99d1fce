#include "client/cli/ResultJson.h"

#include <nlohmann/json.hpp>

namespace rmpd {

namespace {

// Ordered: the keys come in the order the README documents them.
using Json = nlohmann::ordered_json;

Json planJson(const std::string& status, const std::string& message, const std::vector<std::vector<double>>& path,
              double length, double qsmt, std::uint64_t collisionChecks, double planningTime, unsigned instances,
              std::uint64_t sceneVersion, const std::string& server) {
  Json json;
  json["status"] = status;
  json["message"] = message;
  json["path"] = path.empty() ? Json::array() : Json(path);
  json["length"] = length;
  json["qsmt"] = qsmt;
  json["collision_checks"] = collisionChecks;
  json["planning_time_s"] = planningTime;
  json["instances"] = instances;
  json["scene_version"] = sceneVersion;
  json["server"] = server;
  return json;
}

}  // namespace

std::string planResultJson(const msg::PlanResult& result) {
  return planJson(msg::toString(result.status), result.message, result.path, result.length, result.qsmt,
                  result.collisionChecks, result.planningTime, result.instancesRun, result.sceneVersion,
                  result.serverId)
      .dump();
}

std::string planFailureJson(const std::string& status, const std::string& message) {
  return planJson(status, message, {}, 0.0, 0.0, 0, 0.0, 0, 0, "").dump();
}

std::string serversJson(const std::vector<msg::ServerStatus>& servers) {
  Json list = Json::array();
  for (const auto& server : servers) {
    Json entry;
    entry["server_id"] = server.serverId;
    entry["threads"] = server.threads;
    entry["cores"] = server.cores;
    entry["queue_depth"] = server.queueDepth;
    entry["queue_capacity"] = server.queueCapacity;
    entry["active_requests"] = server.activeRequests;
    entry["requests_served"] = server.requestsServed;
    entry["scenes"] = Json::array();
    for (const auto& scene : server.scenes)
      entry["scenes"].push_back(Json{{"name", scene.name}, {"version", scene.version}, {"ready", scene.ready}});
    entry["rejected_scenes"] = Json::array();
    for (const auto& rejection : server.rejectedScenes)
      entry["rejected_scenes"].push_back(
          Json{{"name", rejection.name}, {"version", rejection.version}, {"reason", rejection.reason}});
    list.push_back(std::move(entry));
  }
  return Json{{"servers", std::move(list)}}.dump();
}

}  // namespace rmpd
