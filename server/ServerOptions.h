#pragma once

#include <string>

#include "server/RequestValidator.h"

namespace rmpd {

/** rmpd-server's command line. */
struct ServerOptions {
  int domain = 0;
  unsigned threads = 2;         ///< worker threads: requests planned at once (each runs its own instances)
  std::string stateDir;         ///< where the scene store persists scenes (required)
  std::string configFile;       ///< Cyclone XML; empty = CYCLONEDDS_URI
  std::string securityDir;      ///< a DDS Security identity (dds::securedParticipantQos); empty = none
  std::string serverId;         ///< empty = the one kept in the state directory (persistentServerId)
  unsigned queueCapacity = 64;  ///< requests waiting beyond this are answered OVERLOADED
  unsigned defaultInstances = 1;
  unsigned maxInstances = 64;   ///< more in one request is BAD_REQUEST
  /// The cores requests plan with, one a planner instance (CoreBudget); default: the machine's.
  unsigned cores = 0;
  double maxBudget = 3600.0;    ///< seconds; a longer time budget is BAD_REQUEST
  std::size_t maxTriangles = 2'000'000;  ///< per scene, environment and robot; more is rejected
  std::size_t maxSceneBytes = 256u << 20;  ///< per Scene message, serialised; more is rejected
  std::size_t maxScenes = 256;           ///< distinct scene names held; a new one beyond is rejected
  unsigned maxClientRequests = 1024;     ///< one client's requests in flight here; more are OVERLOADED
  bool republishScenes = true;  ///< offer the scenes held to late joiners on the Scene topic
  std::string logLevel = "info";
  bool help = false;
};

/** What a request may ask of this server. */
RequestLimits requestLimits(const ServerOptions& options);

/** Parses argv. Throws std::invalid_argument naming the bad or missing option; `--help` sets help. */
ServerOptions parseServerOptions(int argc, const char* const* argv);

/** The help CLI11 writes from the options (--help, and after a bad command line). */
std::string serverUsage();

}  // namespace rmpd
