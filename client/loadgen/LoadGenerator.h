#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "client/Client.h"

namespace rmpd {

/** What rmpd-loadgen measures, on a running server (LoadCommandLine.cpp reads it from the command line). */
struct LoadOptions {
  Client::Options client;
  std::string planner = "rrtconnect";  ///< for the trivial requests: a straight line solves them at once
  double requestBudget = 2.0;          ///< seconds, for the trivial requests
  unsigned overheadRequests = 2000;
  std::vector<unsigned> throughputClients = {1, 4, 16};
  double throughputSeconds = 5.0;
  unsigned integrityRequests = 10000;
  unsigned integrityClients = 4;
  unsigned integrityWindow = 8;  ///< requests in flight per client
  std::string apartment;         ///< an OMPL.app .cfg to time upload-until-ready with; empty = skip
  /// Failover: a server process (on this host) killed with SIGKILL once this fraction of the
  /// integrity requests is sent; 0 = none.
  int killPid = 0;
  double killAt = 1.0 / 3.0;
  /// CPU-bound throughput: closed-loop clients planning on this built-in scene (default planner,
  /// one instance, post-processed); empty = skip.
  std::string cpuScene;
  unsigned cpuClients = 4;
  double cpuSeconds = 20.0;
  /// Soak: closed-loop clients sending a mix of good, bad, unknown-scene and cancelled requests for
  /// this long, the RSS of this process and of server `soakServerPid` (on this host) sampled every
  /// soakSampleSeconds; 0 = skip.
  double soakSeconds = 0.0;
  int soakServerPid = 0;
  double soakSampleSeconds = 10.0;
  /// The overhead's trivial requests ask for streamed feedback (each gets at least one event).
  bool streamOverhead = false;
  /// Streaming: requests on this scene (a built-in name or a file loadScene() reads, uploaded first)
  /// with feedback, timing the first streamed path against the final result; empty = skip.
  std::string streamScene;
  unsigned streamRuns = 10;
  unsigned streamInstances = 2;
  double streamBudget = 60.0;
};

/** The streaming measurement: per request, seconds from sending it to the first feedback event that
 * carries a path, and to its result (client side). */
struct StreamingFigures {
  unsigned requests = 0;
  unsigned solved = 0;
  unsigned withPath = 0;   ///< requests whose feedback brought at least one path
  std::vector<double> firstPath;
  std::vector<double> result;
  std::vector<double> eventsPerRequest;
};

/** One RSS sample of the soak, in MB. */
struct RssSample {
  double second = 0.0;
  double serverMb = 0.0;  ///< 0 when no server pid was given or it could not be read
  double clientMb = 0.0;
};

struct SoakFigures {
  std::uint64_t requests = 0;
  std::map<std::string, std::uint64_t> statuses;
  std::uint64_t lost = 0;  ///< futures without a result
  std::vector<RssSample> samples;
};

/** Latency percentiles in milliseconds (nearest rank). */
struct Percentiles {
  double p50 = 0.0;
  double p99 = 0.0;
  double max = 0.0;
  static Percentiles of(std::vector<double> samplesMs);
};

struct OverheadFigures {
  unsigned requests = 0;
  std::uint64_t feedbackEvents = 0;  ///< with LoadOptions::streamOverhead
  Percentiles overhead;   ///< client round trip minus the planners' own time (PlanResult.planning_time_s)
  Percentiles transport;  ///< client round trip minus the server's receipt-to-publication time
  Percentiles roundTrip;
  unsigned notSolved = 0;
  std::map<std::string, std::uint64_t> statuses;
};

struct ThroughputFigures {
  unsigned clients = 0;
  std::uint64_t answered = 0;
  double seconds = 0.0;
  double requestsPerSecond = 0.0;
  unsigned notSolved = 0;
};

struct IntegrityFigures {
  std::uint64_t sent = 0;
  std::uint64_t answeredOnce = 0;
  std::uint64_t lost = 0;        ///< futures that ended without a result (ServiceUnavailable)
  std::uint64_t duplicates = 0;  ///< second results for one request, as counted by the clients
  std::uint64_t strays = 0;      ///< results for requests a client never sent
  std::uint64_t mismatched = 0;  ///< results whose key differs from their request's
  std::map<std::string, std::uint64_t> statuses;
  std::map<std::string, std::uint64_t> servers;  ///< answers per server id
  /// Each server's requests_served before and after (from ServerStatus; a killed server's "after"
  /// is missing): what the servers planned, against what the clients received.
  std::map<std::string, std::uint64_t> servedBefore;
  std::map<std::string, std::uint64_t> servedAfter;
  double seconds = 0.0;
  // With LoadOptions::killPid:
  bool killed = false;
  double killSecond = 0.0;           ///< since the start of the phase
  std::uint64_t replanned = 0;       ///< answers planned again by a survivor (their message says so)
  double firstReplannedAfter = -1.0; ///< seconds from the kill to the first such answer
};

/** Runs each measurement against the servers of options.client.domain. Uploads its own scene
 * "loadgen-open" (an obstacle-free 2D map) first, so that it needs nothing but a running server. */
class LoadGenerator {
 public:
  explicit LoadGenerator(LoadOptions options);

  void uploadTrivialScene();
  OverheadFigures measureOverhead();
  ThroughputFigures measureThroughput(unsigned clients);
  IntegrityFigures checkIntegrity();
  /** Closed-loop requests on options.cpuScene (uploaded first) for options.cpuSeconds. */
  ThroughputFigures measureCpuBound();
  /** LoadOptions::streamRuns streaming requests on LoadOptions::streamScene, one at a time. */
  StreamingFigures measureStreaming();
  /** The soak of LoadOptions::soakSeconds. */
  SoakFigures soak();
  /** Seconds from publishing the scene to a server reporting it ready. */
  double measureUpload(const SceneDescription& scene);

 private:
  msg::PlanRequest trivialRequest(std::uint64_t seed) const;
  /** Runs closed-loop `clients` for `seconds`, each sending `make(i)` and waiting for its answer. */
  ThroughputFigures closedLoop(unsigned clients, double seconds,
                               const std::function<msg::PlanRequest(std::uint64_t)>& make);
  Client::Options clientOptions() const;

  LoadOptions options_;
};

}  // namespace rmpd
