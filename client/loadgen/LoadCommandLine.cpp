#include "client/loadgen/LoadCommandLine.h"

#include <CLI/CLI.hpp>
#include <limits>
#include <memory>

#include "common/cmdline/CommandLine.h"
#include "common/cmdline/DecimalInteger.h"
#include "common/cmdline/RealInterval.h"

namespace rmpd {

namespace {

using cmdline::DecimalInteger;
using cmdline::RealInterval;

constexpr unsigned kMaxUnsigned = std::numeric_limits<unsigned>::max();

/** A count of at least one: requests, clients, runs. The range has no description, so that --help
 * shows the placeholder alone. */
CLI::Option* addCount(CLI::App& app, const std::string& name, const std::string& placeholder, unsigned& value,
                      const std::string& help) {
  return app.add_option(name, value, help)
      ->type_name(placeholder)
      ->transform(DecimalInteger())
      ->check(CLI::Range(1u, kMaxUnsigned).description(""));
}

/** A process id on this host; 0 (the default) is none. An int: kill(-1) would signal every process. */
CLI::Option* addPid(CLI::App& app, const std::string& name, int& value, const std::string& help) {
  return app.add_option(name, value, help)
      ->type_name("PID")
      ->transform(DecimalInteger())
      ->check(CLI::Range(0, std::numeric_limits<int>::max()).description(""));
}

/** Seconds, > 0. */
CLI::Option* addSeconds(CLI::App& app, const std::string& name, double& value, const std::string& help) {
  return app.add_option(name, value, help)->type_name("S")->check(RealInterval::positive());
}

/** rmpd-loadgen's options, bound to `line`; the help texts are its --help. */
std::unique_ptr<CLI::App> makeApp(LoadCommandLine& line) {
  LoadOptions& o = line.options;
  auto app = std::make_unique<CLI::App>(
      "rmpd-loadgen: service overhead, throughput, lost and duplicated results and upload time, measured on\n"
      "running rmpd servers (every server on the domain is part of the measured fleet)",
      "rmpd-loadgen");
  cmdline::useProjectDefaults(*app);
  // The RTPS port mapping leaves room for domain ids 0..232 only.
  app->add_option("--domain", o.client.domain, "DDS domain, 0..232 (default 0)")
      ->type_name("N")
      ->transform(DecimalInteger())
      ->check(CLI::Range(0, 232).description(""));
  app->add_option("--config", o.client.configFile, "Cyclone XML (default: CYCLONEDDS_URI)")
      ->type_name("FILE.xml");
  app->add_option("--security", o.client.securityDir, "DDS Security with the identity in DIR")
      ->type_name("DIR");
  app->add_option("--planner", o.planner, "the trivial requests' planner (default rrtconnect)")
      ->type_name("NAME");
  addSeconds(*app, "--budget", o.requestBudget,
             "the trivial requests' time budget in seconds, > 0 (default 2)");
  addCount(*app, "--overhead-requests", "N", o.overheadRequests,
           "sequential trivial requests (default 2000)");
  app->add_option("--throughput-clients", o.throughputClients,
                  "closed-loop clients of each throughput run, each at least 1 (default 1,4,16)")
      ->type_name("LIST")
      ->delimiter(',')
      ->transform(DecimalInteger())
      ->check(CLI::Range(1u, kMaxUnsigned).description(""));
  addSeconds(*app, "--throughput-seconds", o.throughputSeconds,
             "seconds of each throughput run, > 0 (default 5)");
  addCount(*app, "--integrity-requests", "N", o.integrityRequests,
           "pipelined requests checked for loss and duplicates (default 10000)");
  addCount(*app, "--integrity-clients", "C", o.integrityClients, "clients sending them (default 4)");
  addCount(*app, "--window", "W", o.integrityWindow, "requests in flight per integrity client (default 8)");
  app->add_option("--apartment", o.apartment,
                  "an OMPL.app .cfg to time upload-until-ready with (default: skipped)")
      ->type_name("FILE.cfg");
  app->add_option("--skip", line.skip, "phases not run: overhead, throughput, integrity")
      ->type_name("LIST")
      ->delimiter(',')
      ->check(CLI::IsMember({"overhead", "throughput", "integrity"}).description(""));
  addPid(*app, "--kill-pid", o.killPid, "a server on this host killed (SIGKILL) during the integrity phase");
  app->add_option("--kill-at", o.killAt,
                  "the fraction of the integrity requests sent before the kill, in [0, 1] (default 1/3)")
      ->type_name("FRACTION")
      ->check(RealInterval::closed(0.0, 1.0));
  app->add_option("--cpu-scene", o.cpuScene, "CPU-bound throughput on this built-in scene (default: skipped)")
      ->type_name("BUILTIN");
  addCount(*app, "--cpu-clients", "K", o.cpuClients, "closed-loop clients of the CPU-bound run (default 4)");
  addSeconds(*app, "--cpu-seconds", o.cpuSeconds, "seconds of the CPU-bound run, > 0 (default 20)");
  app->add_option(
         "--soak-seconds", o.soakSeconds,
         "seconds of a soak of good, bad, unknown-scene and cancelled requests, >= 0\n(default 0: none)")
      ->type_name("S")
      ->check(RealInterval::closed(0.0));
  addPid(*app, "--soak-server-pid", o.soakServerPid, "the server whose memory the soak samples");
  addSeconds(*app, "--soak-sample-seconds", o.soakSampleSeconds,
             "seconds between the soak's samples, > 0 (default 10)");
  app->add_flag("--stream", o.streamOverhead, "the overhead's trivial requests ask for streamed feedback");
  app->add_option("--stream-scene", o.streamScene,
                  "builtin:NAME or FILE.cfg: time to the first streamed path against time to the\n"
                  "result, one request at a time (default: skipped)")
      ->type_name("SCENE");
  addCount(*app, "--stream-runs", "N", o.streamRuns, "requests of the streaming measurement (default 10)");
  addCount(*app, "--stream-instances", "K", o.streamInstances, "instances of each (default 2)");
  return app;
}

}  // namespace

LoadCommandLine parseLoadCommandLine(int argc, const char* const* argv) {
  LoadCommandLine line;
  const auto app = makeApp(line);
  line.help = cmdline::parseCommandLine(*app, argc, argv) == cmdline::ParseOutcome::HELP;
  return line;
}

std::string loadgenUsage() {
  LoadCommandLine unused;
  return makeApp(unused)->help();
}

}  // namespace rmpd
