#include "tests/integration/Service.h"

#include "tests/integration/Json.h"

#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace rmpd::test {

namespace fs = std::filesystem;

namespace {

/** Whether `rmpd status --json` output lists the server `id`. */
bool listsServer(const std::string& statusJson, const std::string& id) {
  try {
    const Json status = parseJson(statusJson);
    for (const auto& server : status.at("servers"))
      if (server.at("server_id").get<std::string>() == id) return true;
  } catch (const std::exception&) {
    // not (yet) a status document
  }
  return false;
}

}  // namespace

Service::Service(int domain, const std::string& testName) : domain_(domain) {
  std::string pattern = (fs::temp_directory_path() / ("rmpd-it-" + testName + "-XXXXXX")).string();
  if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed for " + pattern);
  workDir_ = pattern;
  stateDir_ = workDir_ + "/state";
  fs::create_directories(stateDir_);
  logFile_ = workDir_ + "/server.log";

  const std::string config = sourceDir() + "/deploy/cyclonedds-loopback.xml";
  if (!fs::exists(config)) throw std::runtime_error("missing Cyclone config " + config);
  const std::string tag = "rmpd-it-" + std::to_string(getpid());
  env_["CYCLONEDDS_URI"] = "file://" + config + ",<Discovery><Tag>" + tag + "</Tag></Discovery>";
  setenv("CYCLONEDDS_URI", env_["CYCLONEDDS_URI"].c_str(), 1);
}

Service::~Service() {
  server_.reset();
  fleet_.clear();
  std::error_code ignored;
  if (std::getenv("RMPD_KEEP_TEST_DIRS") == nullptr) fs::remove_all(workDir_, ignored);
}

std::string Service::binary(const std::string& name) {
  return std::string(RMPD_BIN_DIR) + "/" + name;
}
std::string Service::sourceDir() {
  return RMPD_SOURCE_DIR;
}
std::string Service::sharedDir() {
  return RMPD_SHARED_DIR;
}

void Service::startServer(int threads, const std::vector<std::string>& extraArgs) {
  if (serverRunning()) return;
  std::vector<std::string> argv{
      binary("rmpd-server"), "--domain", std::to_string(domain_), "--threads", std::to_string(threads),
      "--state-dir",         stateDir_};
  argv.insert(argv.end(), extraArgs.begin(), extraArgs.end());
  server_ = std::make_unique<ChildProcess>(argv, env_, logFile_);
  // `status` waits for a server itself; loop only in case the server is slow to come up.
  for (int attempt = 0; attempt < 3; ++attempt) {
    if (cli({"status", "--wait", "10"}, 20.0).exitCode == 0) return;
    if (!serverRunning()) break;
  }
  throw std::runtime_error("rmpd-server did not come up on domain " + std::to_string(domain_) +
                           "; its log:\n" + serverLog());
}

void Service::stopServer() {
  if (server_) server_->stop();
  server_.reset();
}

void Service::killServer() {
  if (server_) server_->kill9();
  server_.reset();
}

bool Service::serverRunning() {
  return server_ && server_->running();
}

void Service::startFleetServer(const std::string& id, int threads, const std::vector<std::string>& extraArgs) {
  const std::string stateDir = workDir_ + "/state-" + id;
  fs::create_directories(stateDir);
  std::vector<std::string> argv{binary("rmpd-server"), "--domain",  std::to_string(domain_), "--threads",
                                std::to_string(threads), "--state-dir", stateDir, "--server-id", id};
  argv.insert(argv.end(), extraArgs.begin(), extraArgs.end());
  fleet_[id] = std::make_unique<ChildProcess>(argv, env_, workDir_ + "/" + id + ".log");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  CommandResult status;
  while (std::chrono::steady_clock::now() < deadline && fleet_[id]->running()) {
    status = cli({"status", "--json", "--wait", "10"}, 20.0);
    if (status.exitCode == 0 && listsServer(status.out, id)) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  throw std::runtime_error("rmpd-server " + id + " did not come up on domain " + std::to_string(domain_) +
                           "; the last `rmpd status --json` said:\n" + status.out + status.err + "its log:\n" +
                           fleetServerLog(id));
}

void Service::stopFleetServer(const std::string& id) {
  if (const auto it = fleet_.find(id); it != fleet_.end()) it->second->stop();
}

void Service::killFleetServer(const std::string& id) {
  if (const auto it = fleet_.find(id); it != fleet_.end()) it->second->kill9();
}

std::string Service::fleetServerLog(const std::string& id) const { return readText(workDir_ + "/" + id + ".log"); }

std::string Service::fleetLogs() const {
  std::string out;
  for (const auto& [id, process] : fleet_) out += "---- " + id + " ----\n" + fleetServerLog(id);
  return out;
}

CommandResult Service::cli(const std::vector<std::string>& args, double timeoutSeconds) const {
  std::vector<std::string> argv{binary("rmpd"), "--domain", std::to_string(domain_)};
  argv.insert(argv.end(), args.begin(), args.end());
  return runCommand(argv, env_, timeoutSeconds);
}

std::string Service::serverLog() const { return readText(logFile_); }

}  // namespace rmpd::test
