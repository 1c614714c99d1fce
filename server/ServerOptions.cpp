#include "server/ServerOptions.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string_view>
#include <thread>

namespace rmpd {

namespace {

unsigned machineCores() {
  return std::max(1u, std::thread::hardware_concurrency());
}

template <class T>
T parseNumber(std::string_view option, std::string_view text, T min, T max) {
  T value{};
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || value < min || value > max)
    throw std::invalid_argument(std::string(option) + " needs a number in " + std::to_string(min) + ".." +
                                std::to_string(max) + ", got '" + std::string(text) + "'");
  return value;
}

}  // namespace

std::string serverUsage() {
  return "usage: rmpd-server --domain N --threads T --state-dir DIR [--config FILE] [--security DIR] [--server-id ID]\n"
         "                   [--queue-capacity Q] [--default-instances K] [--max-instances K]\n"
         "                   [--max-budget SECONDS] [--max-triangles N] [--max-scene-bytes N] [--max-scenes N] [--max-client-requests N]\n"
         "                   [--no-republish] [--log-level trace|debug|info|warn|error]\n"
         "  --domain N          DDS domain id (0..232)\n"
         "  --threads T         worker threads: requests planned at once (default 2)\n"
         "  --state-dir DIR     scene store directory; scenes found there are served at start\n"
         "  --config FILE       Cyclone DDS XML (deploy/cyclonedds-loopback.xml, -lan.xml); default CYCLONEDDS_URI\n"
         "  --security DIR      DDS Security with the identity in DIR (deploy/security/make-pki.sh writes it,\n"
         "                      e.g. PKI/server-1): authenticated, access-controlled, encrypted\n"
         "  --server-id ID      name in ServerStatus and results (default: kept in DIR/server-id, made\n"
         "                      rmpd-server@HOST-XXXXXXXX on the first start, so a restart keeps it)\n"
         "  --queue-capacity Q  waiting requests beyond Q are answered OVERLOADED (default 64)\n"
         "  --cores C           cores to plan with, one a planner instance, shared by the requests planned\n"
         "                      at once: a request gets as many instances as it asks and cores are free,\n"
         "                      and at least one (default: the machine's, here " +
         std::to_string(machineCores()) + ")\n"
         "  --max-triangles N   a scene with more triangles (environment and robot) is rejected (default and\n"
         "                      most 2000000)\n"
         "  --max-scene-bytes N a Scene message of more bytes is rejected (default 268435456, 256 MiB)\n"
         "  --max-scenes N      scene names held at most; a new one beyond is rejected (default 256)\n"
         "  --max-client-requests N\n"
         "                      one client's requests in flight here at most; more are OVERLOADED (default 1024)\n"
         "  --no-republish      do not re-publish held scenes for late-joining servers\n";
}

ServerOptions parseServerOptions(int argc, const char* const* argv) {
  ServerOptions options;
  bool haveDomain = false;
  for (int i = 1; i < argc; ++i) {
    const std::string_view option = argv[i];
    const auto value = [&]() -> std::string_view {
      if (i + 1 >= argc) throw std::invalid_argument(std::string(option) + " needs a value");
      return argv[++i];
    };
    if (option == "--help" || option == "-h") {
      options.help = true;
    } else if (option == "--domain") {
      options.domain = parseNumber<int>(option, value(), 0, 232);
      haveDomain = true;
    } else if (option == "--threads") {
      options.threads = parseNumber<unsigned>(option, value(), 1, 256);
    } else if (option == "--state-dir") {
      options.stateDir = value();
    } else if (option == "--config") {
      options.configFile = value();
    } else if (option == "--security") {
      options.securityDir = value();
    } else if (option == "--server-id") {
      options.serverId = value();
    } else if (option == "--queue-capacity") {
      options.queueCapacity = parseNumber<unsigned>(option, value(), 1, 1'000'000);
    } else if (option == "--default-instances") {
      options.defaultInstances = parseNumber<unsigned>(option, value(), 1, 1024);
    } else if (option == "--cores") {
      options.cores = parseNumber<unsigned>(option, value(), 1, 1024);
    } else if (option == "--max-instances") {
      options.maxInstances = parseNumber<unsigned>(option, value(), 1, 1024);
    } else if (option == "--max-budget") {
      const std::string text(value());
      std::size_t used = 0;
      double budget = 0.0;
      try {
        budget = std::stod(text, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != text.size() || !std::isfinite(budget) || budget <= 0.0)
        throw std::invalid_argument("--max-budget needs a positive number of seconds, got '" + text + "'");
      options.maxBudget = budget;
    } else if (option == "--max-triangles") {
      options.maxTriangles = parseNumber<std::size_t>(option, value(), 1, 2'000'000);
    } else if (option == "--max-scene-bytes") {
      options.maxSceneBytes = parseNumber<std::size_t>(option, value(), 1, 2'147'483'647);
    } else if (option == "--max-scenes") {
      options.maxScenes = parseNumber<std::size_t>(option, value(), 1, 100'000);
    } else if (option == "--max-client-requests") {
      options.maxClientRequests = parseNumber<unsigned>(option, value(), 1, 1'000'000);
    } else if (option == "--no-republish") {
      options.republishScenes = false;
    } else if (option == "--log-level") {
      options.logLevel = value();
    } else {
      throw std::invalid_argument("unknown option '" + std::string(option) + "'");
    }
  }
  if (options.help) return options;
  if (!haveDomain) throw std::invalid_argument("--domain is required");
  if (options.stateDir.empty()) throw std::invalid_argument("--state-dir is required");
  if (options.defaultInstances > options.maxInstances)
    throw std::invalid_argument("--default-instances exceeds --max-instances");
  if (options.cores == 0) options.cores = machineCores();
  return options;
}

RequestLimits requestLimits(const ServerOptions& options) {
  return RequestLimits{options.defaultInstances, options.maxInstances, options.maxBudget, options.cores};
}

}  // namespace rmpd
