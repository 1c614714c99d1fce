#pragma once

#include <string>

namespace rmpd {

/** The server's id when --server-id does not give one: kept in the state directory (file
 * "server-id"), so that a server restarted on its state directory keeps its id and requests pinned
 * to it (PlanRequest.server) still reach it. The first start writes "rmpd-server@HOST-XXXXXXXX"
 * (eight random hex digits, so that two servers on one host differ). Two servers must not share a
 * state directory (they would share the id, as they would share the scene store). Throws
 * std::runtime_error when the file can be neither read nor written. */
std::string persistentServerId(const std::string& stateDir);

}  // namespace rmpd
