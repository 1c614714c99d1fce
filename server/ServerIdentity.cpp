#include "server/ServerIdentity.h"

#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>

namespace rmpd {

namespace {

constexpr const char* kIdFile = "server-id";

std::string hostName() {
  std::array<char, 256> host{};
  if (gethostname(host.data(), host.size() - 1) != 0 || host[0] == '\0') return "localhost";
  return host.data();
}

std::string freshId() {
  std::random_device entropy;
  char suffix[9];
  std::snprintf(suffix, sizeof suffix, "%08x", static_cast<unsigned>(entropy()));
  return "rmpd-server@" + hostName() + "-" + suffix;
}

}  // namespace

std::string persistentServerId(const std::string& stateDir) {
  const std::filesystem::path file = std::filesystem::path(stateDir) / kIdFile;
  std::string id;
  if (std::ifstream in(file); in && std::getline(in, id) && !id.empty()) return id;
  std::error_code ec;
  std::filesystem::create_directories(stateDir, ec);
  id = freshId();
  std::ofstream out(file, std::ios::trunc);
  out << id << '\n';
  out.close();
  if (!out) throw std::runtime_error("cannot keep the server id in '" + file.string() + "'");
  return id;
}

}  // namespace rmpd
