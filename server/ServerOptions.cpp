#include "server/ServerOptions.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <memory>
#include <stdexcept>
#include <thread>

#include "common/cmdline/CommandLine.h"
#include "common/cmdline/DecimalInteger.h"
#include "common/cmdline/RealInterval.h"

namespace rmpd {

namespace {

using cmdline::DecimalInteger;
using cmdline::RealInterval;

unsigned machineCores() {
  return std::max(1u, std::thread::hardware_concurrency());
}

/** An integer option within [min, max]: decimal, then CLI11's range check (without its description, so
 * that --help shows `placeholder` alone; the help text states the range). */
template <class T>
CLI::Option* addCount(CLI::App& app, const std::string& name, const std::string& placeholder, T& value, T min,
                      T max, const std::string& help) {
  return app.add_option(name, value, help)
      ->type_name(placeholder)
      ->transform(DecimalInteger())
      ->check(CLI::Range(min, max).description(""));
}

/** rmpd-server's options, bound to `options`; the help texts are its --help. */
std::unique_ptr<CLI::App> makeApp(ServerOptions& options) {
  auto app = std::make_unique<CLI::App>("rmpd-server: the planning service", "rmpd-server");
  cmdline::useProjectDefaults(*app);
  // The RTPS port mapping leaves room for domain ids 0..232 only.
  addCount(*app, "--domain", "N", options.domain, 0, 232, "DDS domain id (0..232)")->required();
  addCount(*app, "--threads", "T", options.threads, 1u, 256u,
           "worker threads: requests planned at once, 1..256 (default 2)");
  app->add_option("--state-dir", options.stateDir,
                  "scene store directory; scenes found there are served at start")
      ->type_name("DIR")
      ->required();
  app->add_option("--config", options.configFile,
                  "Cyclone DDS XML (deploy/cyclonedds-loopback.xml, -lan.xml); default CYCLONEDDS_URI")
      ->type_name("FILE");
  app->add_option("--security", options.securityDir,
                  "DDS Security with the identity in DIR (deploy/security/make-pki.sh writes it,\n"
                  "e.g. PKI/server-1): authenticated, access-controlled, encrypted")
      ->type_name("DIR");
  app->add_option("--server-id", options.serverId,
                  "name in ServerStatus and results (default: kept in DIR/server-id, made\n"
                  "rmpd-server@HOST-XXXXXXXX on the first start, so a restart keeps it)")
      ->type_name("ID");
  addCount(*app, "--queue-capacity", "Q", options.queueCapacity, 1u, 1'000'000u,
           "waiting requests beyond Q are answered OVERLOADED, 1..1000000 (default 64)");
  addCount(*app, "--default-instances", "K", options.defaultInstances, 1u, 1024u,
           "instances of a request that asks for none, 1..1024, at most --max-instances (default 1)");
  addCount(*app, "--max-instances", "K", options.maxInstances, 1u, 1024u,
           "a request asking for more instances is a BAD_REQUEST, 1..1024 (default 64)");
  addCount(*app, "--cores", "C", options.cores, 1u, 1024u,
           "cores to plan with, one a planner instance, shared by the requests planned\n"
           "at once: a request gets as many instances as it asks and cores are free,\n"
           "and at least one, 1..1024 (default: the machine's, here " +
               std::to_string(machineCores()) + ")");
  app->add_option("--max-budget", options.maxBudget,
                  "a request with a longer time budget is a BAD_REQUEST, > 0 (default 3600)")
      ->type_name("SECONDS")
      ->check(RealInterval::positive());
  addCount(*app, "--max-triangles", "N", options.maxTriangles, std::size_t{1}, std::size_t{2'000'000},
           "a scene with more triangles (environment and robot) is rejected (default and\nmost 2000000)");
  addCount(*app, "--max-scene-bytes", "N", options.maxSceneBytes, std::size_t{1}, std::size_t{2'147'483'647},
           "a Scene message of more bytes is rejected, at most 2^31 - 1 (default 268435456, 256 MiB)");
  addCount(*app, "--max-scenes", "N", options.maxScenes, std::size_t{1}, std::size_t{100'000},
           "scene names held at most; a new one beyond is rejected, 1..100000 (default 256)");
  addCount(*app, "--max-client-requests", "N", options.maxClientRequests, 1u, 1'000'000u,
           "one client's requests in flight here at most; more are OVERLOADED, 1..1000000\n(default 1024)");
  app->add_flag_callback(
      "--no-republish", [&options] { options.republishScenes = false; },
      "do not re-publish held scenes for late-joining servers");
  // Checked by main() against spdlog's names, which it hands the level to.
  app->add_option("--log-level", options.logLevel, "(default info)")
      ->type_name("trace|debug|info|warn|error");
  return app;
}

}  // namespace

std::string serverUsage() {
  ServerOptions unused;
  return makeApp(unused)->help();
}

ServerOptions parseServerOptions(int argc, const char* const* argv) {
  ServerOptions options;
  const auto app = makeApp(options);
  if (cmdline::parseCommandLine(*app, argc, argv) == cmdline::ParseOutcome::HELP) {
    options.help = true;
    return options;
  }
  if (options.defaultInstances > options.maxInstances)
    throw std::invalid_argument("--default-instances exceeds --max-instances");
  if (options.cores == 0) options.cores = machineCores();
  return options;
}

RequestLimits requestLimits(const ServerOptions& options) {
  return RequestLimits{options.defaultInstances, options.maxInstances, options.maxBudget, options.cores};
}

}  // namespace rmpd
