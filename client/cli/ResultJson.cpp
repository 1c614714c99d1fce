#include "client/cli/ResultJson.h"

#include "client/json/JsonWriter.h"

namespace rmpd {

std::string planResultJson(const msg::PlanResult& result) {
  JsonWriter json;
  json.beginObject();
  json.key("status").value(msg::toString(result.status));
  json.key("message").value(result.message);
  json.key("path").beginArray();
  for (const auto& state : result.path) {
    json.beginArray();
    for (const double v : state) json.value(v);
    json.endArray();
  }
  json.endArray();
  json.key("length").value(result.length);
  json.key("qsmt").value(result.qsmt);
  json.key("collision_checks").value(result.collisionChecks);
  json.key("planning_time_s").value(result.planningTime);
  json.key("instances").value(result.instancesRun);
  json.key("scene_version").value(result.sceneVersion);
  json.key("server").value(result.serverId);
  json.endObject();
  return json.str();
}

std::string planFailureJson(const std::string& status, const std::string& message) {
  JsonWriter json;
  json.beginObject();
  json.key("status").value(status);
  json.key("message").value(message);
  json.key("path").beginArray().endArray();
  json.key("length").value(0.0);
  json.key("qsmt").value(0.0);
  json.key("collision_checks").value(0);
  json.key("planning_time_s").value(0.0);
  json.key("instances").value(0);
  json.key("scene_version").value(0);
  json.key("server").value("");
  json.endObject();
  return json.str();
}

std::string serversJson(const std::vector<msg::ServerStatus>& servers) {
  JsonWriter json;
  json.beginObject();
  json.key("servers").beginArray();
  for (const auto& server : servers) {
    json.beginObject();
    json.key("server_id").value(server.serverId);
    json.key("threads").value(server.threads);
    json.key("cores").value(server.cores);
    json.key("queue_depth").value(server.queueDepth);
    json.key("queue_capacity").value(server.queueCapacity);
    json.key("active_requests").value(server.activeRequests);
    json.key("requests_served").value(server.requestsServed);
    json.key("scenes").beginArray();
    for (const auto& scene : server.scenes) {
      json.beginObject();
      json.key("name").value(scene.name);
      json.key("version").value(scene.version);
      json.key("ready").value(scene.ready);
      json.endObject();
    }
    json.endArray();
    json.key("rejected_scenes").beginArray();
    for (const auto& rejection : server.rejectedScenes) {
      json.beginObject();
      json.key("name").value(rejection.name);
      json.key("version").value(rejection.version);
      json.key("reason").value(rejection.reason);
      json.endObject();
    }
    json.endArray();
    json.endObject();
  }
  json.endArray();
  json.endObject();
  return json.str();
}

}  // namespace rmpd
