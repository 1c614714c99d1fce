#pragma once

#include <string>
#include <vector>

#include "idl/Messages.h"

namespace rmpd {

/** `rmpd plan --json`: exactly the object the acceptance checks parse,
 * {"status", "message", "path", "length", "qsmt", "collision_checks", "planning_time_s", "instances",
 *  "scene_version", "server"}; "instances" is the number of instances the server ran. */
std::string planResultJson(const msg::PlanResult& result);

/** The same object for a request that never reached a server's answer: `status` is the CLI's own
 * "UNAVAILABLE" (no server, no answer in time), `message` says why, every number is 0. */
std::string planFailureJson(const std::string& status, const std::string& message);

/** `rmpd status --json`: {"servers": [{"server_id", "threads", "queue_depth", "queue_capacity",
 * "active_requests", "requests_served", "scenes": [{"name", "version", "ready"}],
 * "rejected_scenes": [{"name", "version", "reason"}]}]}. */
std::string serversJson(const std::vector<msg::ServerStatus>& servers);

}  // namespace rmpd
