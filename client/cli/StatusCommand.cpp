#include <chrono>
#include <ostream>
#include <thread>

#include "client/Client.h"
#include "client/cli/CliCommands.h"
#include "client/cli/ResultJson.h"

namespace rmpd {

namespace {

// After the first server shows up, others on the domain are usually a few discovery rounds behind.
constexpr std::chrono::milliseconds kSettle{300};

}  // namespace

int runStatus(const CliArguments& args, std::ostream& out, std::ostream& err) {
  Client client(clientOptions(args));
  std::vector<msg::ServerStatus> servers;
  try {
    client.waitForServers(std::chrono::duration<double>(args.waitSeconds));
    std::this_thread::sleep_for(kSettle);
    servers = client.servers();
  } catch (const ServiceUnavailable& e) {
    err << "rmpd: " << e.what() << '\n';
  }
  if (args.json) {
    out << serversJson(servers) << '\n';
  } else if (servers.empty()) {
    out << "no server alive on domain " << args.domain << '\n';
  } else {
    for (const auto& s : servers) {
      out << "server " << s.serverId << ": " << s.threads << " threads planning on " << s.cores << " cores, queue "
          << s.queueDepth << '/'
          << s.queueCapacity << ", active " << s.activeRequests << ", served " << s.requestsServed << '\n';
      if (s.scenes.empty()) out << "  no scenes\n";
      for (const auto& scene : s.scenes)
        out << "  scene " << scene.name << '@' << scene.version << (scene.ready ? " ready" : " building")
            << '\n';
      for (const auto& rejection : s.rejectedScenes)
        out << "  rejected " << rejection.name << '@' << rejection.version << ": " << rejection.reason
            << '\n';
    }
  }
  return servers.empty() ? CLI_UNAVAILABLE : CLI_OK;
}

}  // namespace rmpd
