// DDS Security with real processes: deploy/security/make-pki.sh's identities, a secured server, a
// secured client that plans, a participant without an identity that sees nothing, a client that may
// neither read another's results, nor publish a scene, nor request or cancel for another, and a
// server that refuses a tampered or incomplete identity at start. Skipped where openssl is not installed.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <thread>

#include "client/Client.h"
#include "tests/integration/Json.h"
#include "tests/integration/Service.h"
#include "tests/integration/Subprocess.h"

namespace {

namespace fs = std::filesystem;
using rmpd::test::ChildProcess;
using rmpd::test::CommandResult;
using rmpd::test::readText;
using rmpd::test::runCommand;
using rmpd::test::Service;
using namespace std::chrono_literals;

/** The exit status of a server that is to refuse to start (it must exit by itself within 20 s). */
int exitStatusOf(ChildProcess& process) {
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  while (process.running() && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(100ms);
  return process.running() ? -1000 : process.stop(1.0);
}

/** A service whose server runs as PKI/server-1; the PKI made by the project's script. */
class SecureService {
 public:
  SecureService(int domain, const std::string& name) : service_(domain, name), pki_(service_.workDir() + "/pki") {}

  /** Writes the PKI; false (with the script's output in why()) when it cannot be made here. */
  bool makePki() {
    if (runCommand({"/bin/sh", "-c", "command -v openssl"}, {}, 10.0).exitCode != 0) {
      why_ = "openssl is not installed";
      return false;
    }
    const CommandResult r =
        runCommand({Service::sourceDir() + "/deploy/security/make-pki.sh", pki_, "--clients", "2"}, {}, 120.0);
    why_ = r.out + r.err;
    return r.exitCode == 0;
  }

  std::unique_ptr<ChildProcess> startServer(const std::string& identity, const std::string& log) const {
    return std::make_unique<ChildProcess>(
        std::vector<std::string>{Service::binary("rmpd-server"), "--domain", std::to_string(service_.domain()),
                                 "--threads", "1", "--state-dir", service_.workDir() + "/state", "--security",
                                 identity},
        service_.env(), service_.workDir() + "/" + log);
  }

  /** `rmpd` as `identity` (empty: without DDS Security). */
  CommandResult cli(const std::string& identity, std::vector<std::string> args, double timeout = 60.0) const {
    if (!identity.empty()) args.insert(args.begin(), {"--security", pki_ + "/" + identity});
    return service_.cli(args, timeout);
  }

  const Service& service() const { return service_; }
  const std::string& pki() const { return pki_; }
  const std::string& why() const { return why_; }

 private:
  Service service_;
  std::string pki_;
  std::string why_;
};

TEST(ServiceSecurity, OnlyAuthenticatedParticipantsReachTheServerAndEachOnlyWhatItsRoleAllows) {
  SecureService secure(60, "security");
  if (!secure.makePki()) GTEST_SKIP() << "no PKI here: " << secure.why();
  const auto server = secure.startServer(secure.pki() + "/server-1", "server.log");
  const auto log = [&] { return readText(secure.service().workDir() + "/server.log"); };

  // The operator uploads; a robot plans.
  const CommandResult put = secure.cli("operator", {"scene", "put", "builtin:wallhole", "--wait", "30"});
  ASSERT_EQ(put.exitCode, 0) << put.out << put.err << log();
  const CommandResult plan = secure.cli("client-1", {"plan", "--scene", "wallhole", "--time", "20", "--json"});
  ASSERT_EQ(plan.exitCode, 0) << plan.out << plan.err << log();
  EXPECT_EQ(rmpd::test::parseJson(plan.out).at("status").get<std::string>(), "SOLVED");

  // Without an identity: no server to be seen, and what it sends reaches none.
  EXPECT_EQ(secure.cli("", {"status", "--wait", "3"}, 20.0).exitCode, 3);
  EXPECT_EQ(secure.cli("", {"plan", "--scene", "wallhole", "--time", "5", "--wait", "3"}, 20.0).exitCode, 3);
  EXPECT_EQ(secure.cli("", {"scene", "put", "builtin:cage", "--wait", "3"}, 20.0).exitCode, 3);

  // A robot may not publish a scene.
  const CommandResult robotPut = secure.cli("client-1", {"scene", "put", "builtin:cage", "--wait", "10"});
  EXPECT_NE(robotPut.exitCode, 0);
  EXPECT_NE(robotPut.err.find("may not publish scenes"), std::string::npos) << robotPut.err;

  // client-1 may not read client-2's results: its reader in that partition is refused.
  rmpd::Client::Options spy;
  spy.domain = secure.service().domain();
  spy.securityDir = secure.pki() + "/client-1";
  spy.clientId = "client-2";
  EXPECT_THROW(rmpd::Client{spy}, std::exception);

  // client-1 may not act for client-2: no writer of its own in client-2's request partition, and
  // what it writes in its own under client-2's id — a request, a cancel of client-2's request — the
  // server ignores. RRT* plans for its whole budget, so a cancel that were obeyed would show.
  rmpd::Client::Options robot;
  robot.domain = secure.service().domain();
  robot.securityDir = secure.pki() + "/client-2";
  rmpd::Client client2(robot);
  rmpd::msg::PlanRequest longRequest;
  longRequest.scene = "wallhole";
  longRequest.planner = "rrtstar";
  longRequest.timeBudget = 4.0;
  auto planned = client2.submit(longRequest);
  const CommandResult impostor = runCommand(
      {Service::binary("rmpd-test-impostor"), std::to_string(secure.service().domain()), secure.pki() + "/client-1",
       "client-1", "client-2", std::to_string(planned.requestId)},
      secure.service().env(), 30.0);
  EXPECT_EQ(impostor.exitCode, 0) << impostor.out << impostor.err;
  EXPECT_NE(impostor.out.find("writer in the victim's partition: refused"), std::string::npos) << impostor.out;
  EXPECT_EQ(planned.result.get().status, rmpd::msg::PlanStatus::SOLVED) << log();
  const std::string ignored = "for client 'client-2' ignored: it was written in partition 'rmpd.request.client-1'";
  EXPECT_NE(log().find("cancel of request " + std::to_string(planned.requestId) + " " + ignored), std::string::npos)
      << log();
  EXPECT_NE(log().find("request 999 " + ignored), std::string::npos) << log();

  // The server planned client-1's and client-2's own requests and nothing else; it never saw the cage.
  std::this_thread::sleep_for(1500ms);
  const CommandResult status = secure.cli("operator", {"status", "--json"});
  ASSERT_EQ(status.exitCode, 0) << status.err;
  const auto servers = rmpd::test::parseJson(status.out).at("servers");
  ASSERT_TRUE(servers.is_array() && servers.size() == 1u) << status.out;
  EXPECT_EQ(servers.front().at("requests_served").get<double>(), 2.0) << status.out;
  EXPECT_EQ(log().find("'cage'"), std::string::npos) << log();
}

TEST(ServiceSecurity, AServerRefusesATamperedOrIncompleteIdentityAtStart) {
  SecureService secure(61, "security-refuse");
  if (!secure.makePki()) GTEST_SKIP() << "no PKI here: " << secure.why();

  // Permissions edited after signing: client-1's grant widened to every result partition.
  const std::string tampered = secure.pki() + "/tampered";
  fs::copy(secure.pki() + "/server-1", tampered, fs::copy_options::recursive);
  std::string permissions = readText(tampered + "/permissions.p7s");
  const auto at = permissions.find("rmpd.client.client-1");
  ASSERT_NE(at, std::string::npos);
  permissions.replace(at, std::string("rmpd.client.client-1").size(), "rmpd.client.*");
  std::ofstream(tampered + "/permissions.p7s") << permissions;
  auto refused = secure.startServer(tampered, "tampered.log");
  EXPECT_EQ(exitStatusOf(*refused), 1);
  EXPECT_NE(readText(secure.service().workDir() + "/tampered.log").find("was refused"), std::string::npos)
      << readText(secure.service().workDir() + "/tampered.log");

  // A key missing: named.
  const std::string incomplete = secure.pki() + "/incomplete";
  fs::copy(secure.pki() + "/server-1", incomplete, fs::copy_options::recursive);
  fs::remove(incomplete + "/identity_key.pem");
  auto missing = secure.startServer(incomplete, "incomplete.log");
  EXPECT_EQ(exitStatusOf(*missing), 1);
  EXPECT_NE(readText(secure.service().workDir() + "/incomplete.log").find("identity_key.pem is missing"),
            std::string::npos)
      << readText(secure.service().workDir() + "/incomplete.log");
}

}  // namespace
