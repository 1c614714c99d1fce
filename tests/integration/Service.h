#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "tests/integration/Subprocess.h"

namespace rmpd::test {

/** One test's private rmpd deployment on loopback: a domain id of its own, a temporary state dir,
 * the real rmpd-server as a child process and the real `rmpd` CLI.
 *
 * Isolation: CYCLONEDDS_URI points at deploy/cyclonedds-loopback.xml plus a discovery tag unique to
 * this test process, so that two test runs on one machine (two build trees, ctest -j) never see each
 * other's servers even on the same domain id. The same environment is set in this process, for the
 * in-process rmpd::Client the tests use. */
class Service {
 public:
  Service(int domain, const std::string& testName);
  ~Service();
  Service(const Service&) = delete;
  Service& operator=(const Service&) = delete;

  int domain() const { return domain_; }
  const std::string& stateDir() const { return stateDir_; }
  const std::string& workDir() const { return workDir_; }
  const std::map<std::string, std::string>& env() const { return env_; }

  /** Starts rmpd-server (unless one runs) with `extraArgs` (e.g. --queue-capacity 8) and waits
   * until `rmpd status` sees it. */
  void startServer(int threads = 2, const std::vector<std::string>& extraArgs = {});
  void stopServer();
  /** kill -9: the server gets no chance to clean up. */
  void killServer();
  bool serverRunning();

  /** A fleet member: rmpd-server with --server-id `id`, its own state dir and log, on this domain;
   * waits until `rmpd status` lists it. */
  void startFleetServer(const std::string& id, int threads = 1, const std::vector<std::string>& extraArgs = {});
  void stopFleetServer(const std::string& id);
  void killFleetServer(const std::string& id);
  std::string fleetServerLog(const std::string& id) const;
  /** Every fleet member's log, each under its id (for failure messages). */
  std::string fleetLogs() const;

  /** `rmpd --domain <domain> ARGS...`, killed after `timeoutSeconds`. */
  CommandResult cli(const std::vector<std::string>& args, double timeoutSeconds = 60.0) const;

  /** The server's log so far (printed by the tests on failure). */
  std::string serverLog() const;

  static std::string binary(const std::string& name);
  static std::string sourceDir();
  static std::string sharedDir();

 private:
  int domain_;
  std::string workDir_;
  std::string stateDir_;
  std::string logFile_;
  std::map<std::string, std::string> env_;
  std::unique_ptr<ChildProcess> server_;
  std::map<std::string, std::unique_ptr<ChildProcess>> fleet_;
};

}  // namespace rmpd::test
