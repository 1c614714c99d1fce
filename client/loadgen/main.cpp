// rmpd-loadgen: measures the service on a running rmpd-server (a benchmark, not a test).
//
//   export CYCLONEDDS_URI=file://$PWD/deploy/cyclonedds-loopback.xml
//   build/bin/rmpd-server --domain 97 --threads 2 --state-dir /tmp/rmpd-load --log-level warn &
//   build/bin/rmpd-loadgen --domain 97 [--apartment ../shared/omplapp/3D/Apartment.cfg]
// Use a domain no one else uses: every server on it is part of the measured fleet.
//
// Reports: service overhead (client round trip minus the server's own planning time) for trivial
// straight-line requests, p50/p99; throughput with 1, 4 and 16 concurrent closed-loop clients;
// lost and duplicated results over 10,000 pipelined requests, the answers per server and what each
// server's requests_served rose by; Apartment upload-until-ready time. Scale-out: --kill-pid kills a
// server (SIGKILL) a third of the way into the integrity phase and reports the requests planned
// again and the time from the kill to the first of them; --cpu-scene measures CPU-bound
// throughput (deploy/fleet-bench.sh runs the whole scale-out measurement). `--help` lists the options
// (LoadCommandLine.cpp). Exit status: 0 measured, 1 results lost or duplicated, 2 a bad command line,
// 3 any failure while measuring (no server, a DDS error).
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "client/loadgen/LoadCommandLine.h"
#include "client/loadgen/LoadGenerator.h"
#include "common/problems/SceneLoader.h"

namespace {

void printCounts(const char* label, const std::map<std::string, std::uint64_t>& counts) {
  std::printf("  %s:", label);
  for (const auto& [name, n] : counts)
    std::printf(" %s %llu", name.c_str(), static_cast<unsigned long long>(n));
  std::printf("\n");
}

void print(const char* label, const rmpd::Percentiles& p) {
  std::printf("  %-44s p50 %8.3f ms   p99 %8.3f ms   max %8.3f ms\n", label, p.p50, p.p99, p.max);
}

}  // namespace

int main(int argc, char** argv) {
  rmpd::LoadCommandLine line;
  try {
    line = rmpd::parseLoadCommandLine(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "rmpd-loadgen: " << e.what() << "\n" << rmpd::loadgenUsage();
    return 2;
  }
  if (line.help) {
    std::cout << rmpd::loadgenUsage();
    return 0;
  }
  const rmpd::LoadOptions& options = line.options;
  const std::vector<std::string>& skip = line.skip;
  const auto skipped = [&](const std::string& phase) {
    return std::find(skip.begin(), skip.end(), phase) != skip.end();
  };

  try {
    rmpd::LoadGenerator generator(options);
    rmpd::Client probe(options.client);
    probe.waitForServers(std::chrono::duration<double>(options.client.discoveryTimeout));
    // The first server seen is not the fleet: every other live one has written its status within a
    // status period.
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    const auto servers = probe.servers();
    std::printf("rmpd-loadgen on domain %d: %zu server(s); planner %s\n", options.client.domain, servers.size(),
                options.planner.c_str());
    for (const auto& server : servers)
      std::printf("  %s: %u threads, %u cores, queue capacity %u\n", server.serverId.c_str(), server.threads,
                  server.cores, server.queueCapacity);
    generator.uploadTrivialScene();

    if (!skipped("overhead")) {
      const auto f = generator.measureOverhead();
      std::printf("service overhead, %u sequential trivial requests (%u not SOLVED):\n", f.requests,
                  f.notSolved);
      print("round trip minus planning time (overhead)", f.overhead);
      print("round trip minus server time (transport)", f.transport);
      print("round trip", f.roundTrip);
      if (f.notSolved > 0) printCounts("statuses", f.statuses);
      if (options.streamOverhead)
        std::printf("  with streamed feedback: %llu events\n", static_cast<unsigned long long>(f.feedbackEvents));
    }
    if (!skipped("throughput")) {
      std::printf("throughput, closed loop, one request in flight per client, %.1f s each:\n",
                  options.throughputSeconds);
      for (const unsigned c : options.throughputClients) {
        const auto f = generator.measureThroughput(c);
        std::printf("  %2u client(s): %8.1f requests/s  (%llu answered, %u not SOLVED)\n", f.clients,
                    f.requestsPerSecond, static_cast<unsigned long long>(f.answered), f.notSolved);
      }
    }
    int exitStatus = 0;
    if (!skipped("integrity")) {
      const auto f = generator.checkIntegrity();
      std::printf("integrity, %llu requests from %u clients, %u in flight each, %.1f s:\n",
                  static_cast<unsigned long long>(f.sent), options.integrityClients, options.integrityWindow,
                  f.seconds);
      std::printf("  answered once %llu, lost %llu, duplicated %llu, strays %llu, mismatched keys %llu\n",
                  static_cast<unsigned long long>(f.answeredOnce), static_cast<unsigned long long>(f.lost),
                  static_cast<unsigned long long>(f.duplicates), static_cast<unsigned long long>(f.strays),
                  static_cast<unsigned long long>(f.mismatched));
      printCounts("statuses", f.statuses);
      printCounts("answered by", f.servers);
      std::uint64_t planned = 0;
      std::map<std::string, std::uint64_t> rose;
      for (const auto& [id, after] : f.servedAfter) {
        const auto before = f.servedBefore.count(id) ? f.servedBefore.at(id) : 0;
        rose[id] = after - before;
        planned += after - before;
      }
      printCounts("requests_served rose by", rose);
      std::printf("  the live servers' requests_served rose by %llu in all\n", static_cast<unsigned long long>(planned));
      if (f.killed) {
        std::printf("  server pid %d killed at %.2f s; %llu answers planned again by a survivor; first of them %.2f s after the kill\n",
                    options.killPid, f.killSecond, static_cast<unsigned long long>(f.replanned), f.firstReplannedAfter);
      }
      if (f.lost + f.duplicates + f.strays + f.mismatched > 0) exitStatus = 1;
    }
    if (!options.cpuScene.empty()) {
      const auto f = generator.measureCpuBound();
      std::printf("CPU-bound throughput, %u closed-loop clients on %s, %.1f s: %.2f requests/s (%llu answered, %u not SOLVED)\n",
                  f.clients, options.cpuScene.c_str(), f.seconds, f.requestsPerSecond,
                  static_cast<unsigned long long>(f.answered), f.notSolved);
    }
    if (!options.streamScene.empty()) {
      const auto f = generator.measureStreaming();
      const auto median = [](std::vector<double> v) {
        if (v.empty()) return -1.0;
        std::sort(v.begin(), v.end());
        return v[v.size() / 2];
      };
      const auto slowest = [](const std::vector<double>& v) { return v.empty() ? -1.0 : *std::max_element(v.begin(), v.end()); };
      std::printf("streaming, %u requests on %s with %u instances (%u solved, %u with a streamed path):\n", f.requests,
                  options.streamScene.c_str(), options.streamInstances, f.solved, f.withPath);
      std::printf("  first streamed path: median %.3f s, slowest %.3f s\n", median(f.firstPath), slowest(f.firstPath));
      std::printf("  result:              median %.3f s, slowest %.3f s\n", median(f.result), slowest(f.result));
      std::printf("  feedback events per request: median %.0f\n", median(f.eventsPerRequest));
    }
    if (options.soakSeconds > 0.0) {
      const auto f = generator.soak();
      std::printf("soak, 4 closed-loop clients, %.0f s, a tenth of the requests bad, a tenth on an unknown scene, a tenth cancelled:\n",
                  options.soakSeconds);
      std::printf("  %llu requests, %llu without a result\n", static_cast<unsigned long long>(f.requests),
                  static_cast<unsigned long long>(f.lost));
      printCounts("statuses", f.statuses);
      std::printf("  %8s %12s %12s\n", "second", "server MB", "loadgen MB");
      for (const auto& s : f.samples) std::printf("  %8.0f %12.1f %12.1f\n", s.second, s.serverMb, s.clientMb);
      if (f.lost > 0) exitStatus = 1;
    }
    if (!options.apartment.empty()) {
      const rmpd::SceneDescription scene = rmpd::loadScene(options.apartment);
      std::size_t triangles = scene.environment.triangles.size();
      for (const auto& part : scene.robot) triangles += part.triangles.size();
      const double seconds = generator.measureUpload(scene);
      std::printf("upload of %s (%zu triangles) until a server reports it ready: %.3f s\n",
                  scene.name.c_str(), triangles, seconds);
    } else {
      std::printf("upload: skipped (give --apartment PATH/Apartment.cfg)\n");
    }
    return exitStatus;
  } catch (const std::exception& e) {
    std::cerr << "rmpd-loadgen: " << e.what() << '\n';
    return 3;
  }
}
