// rmpd-server: the planning service. See server/ServerOptions.cpp for the command line.
#include <spdlog/spdlog.h>

#include <atomic>
#include <csignal>
#include <iostream>

#include "common/tools/SpdlogOutputHandler.h"
#include "server/Server.h"
#include "server/ServerOptions.h"

namespace {

// Written by the signal handler: a lock-free atomic is async-signal-safe, a plain bool is not.
std::atomic<bool> stopRequested{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void onSignal(int) { stopRequested = true; }

}  // namespace

int main(int argc, char** argv) {
  rmpd::ServerOptions options;
  try {
    options = rmpd::parseServerOptions(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "rmpd-server: " << e.what() << "\n" << rmpd::serverUsage();
    return 2;
  }
  if (options.help) {
    std::cout << rmpd::serverUsage();
    return 0;
  }
  const auto level = spdlog::level::from_str(options.logLevel);
  if (level == spdlog::level::off && options.logLevel != "off") {
    std::cerr << "rmpd-server: unknown log level '" << options.logLevel << "'\n";
    return 2;
  }
  spdlog::set_level(level);
  rmpd::useSpdlogForOmpl();

  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  try {
    rmpd::Server server(options);
    server.run(stopRequested);
  } catch (const std::exception& e) {
    spdlog::error("rmpd-server: {}", e.what());
    return 1;
  }
  return 0;
}
