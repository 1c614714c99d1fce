// Two hosts for real: the servers in one Linux network namespace, the client in another, joined by a
// veth pair the test creates (its only addresses), Cyclone on the LAN configuration
// (deploy/cyclonedds-lan.xml, pinned to each namespace's interface). Cross-namespace discovery,
// requests, results and a failover under kill -9. Skipped where namespaces cannot be made (not root,
// no CAP_NET_ADMIN, no iproute2).
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>
#include <sstream>
#include <thread>

#include "tests/integration/Json.h"
#include "tests/integration/Service.h"
#include "tests/integration/Subprocess.h"

namespace {

namespace fs = std::filesystem;
using rmpd::test::CommandResult;
using rmpd::test::readText;
using rmpd::test::runCommand;
using rmpd::test::Service;
using namespace std::chrono_literals;

constexpr int kDomain = 58;

std::string ipTool() {
  for (const char* path : {"/usr/sbin/ip", "/sbin/ip", "/usr/bin/ip", "/bin/ip"})
    if (fs::exists(path)) return path;
  return "";
}

/** Two namespaces joined by a veth pair, 10.231.N.1 (servers) and 10.231.N.2 (client); removed,
 * with the pair, by the destructor. */
class NamespacePair {
 public:
  NamespacePair() : ip_(ipTool()), tag_(std::to_string(getpid())) {
    if (ip_.empty()) {
      why_ = "iproute2's ip is not installed";
      return;
    }
    const std::string subnet = "10.231." + std::to_string(getpid() % 250 + 1) + ".";
    serverAddress_ = subnet + "1";
    clientAddress_ = subnet + "2";
    const std::vector<std::vector<std::string>> steps{
        {"netns", "add", servers()},
        {"netns", "add", clients()},
        {"link", "add", "rmpd" + tag_ + "s", "type", "veth", "peer", "name", "rmpd" + tag_ + "c"},
        {"link", "set", "rmpd" + tag_ + "s", "netns", servers()},
        {"link", "set", "rmpd" + tag_ + "c", "netns", clients()},
        {"-n", servers(), "addr", "add", serverAddress_ + "/24", "dev", "rmpd" + tag_ + "s"},
        {"-n", clients(), "addr", "add", clientAddress_ + "/24", "dev", "rmpd" + tag_ + "c"},
        {"-n", servers(), "link", "set", "rmpd" + tag_ + "s", "up"},
        {"-n", clients(), "link", "set", "rmpd" + tag_ + "c", "up"},
        {"-n", servers(), "link", "set", "lo", "up"},
        {"-n", clients(), "link", "set", "lo", "up"},
    };
    for (const auto& step : steps) {
      std::vector<std::string> argv{ip_};
      argv.insert(argv.end(), step.begin(), step.end());
      const CommandResult r = runCommand(argv, {}, 20.0);
      if (r.exitCode != 0) {
        why_ = "'ip";
        for (const auto& a : step) why_ += " " + a;
        why_ += "' failed: " + r.err;
        return;
      }
    }
    ok_ = true;
  }
  ~NamespacePair() {
    for (const auto& ns : {servers(), clients()}) runCommand({ip_, "netns", "del", ns}, {}, 20.0);
  }
  bool ok() const { return ok_; }
  const std::string& why() const { return why_; }
  std::string servers() const { return "rmpd-" + tag_ + "-srv"; }
  std::string clients() const { return "rmpd-" + tag_ + "-cli"; }
  std::string serverInterface() const { return "rmpd" + tag_ + "s"; }
  std::string clientInterface() const { return "rmpd" + tag_ + "c"; }
  /** argv run inside namespace `ns`. */
  std::vector<std::string> in(const std::string& ns, const std::vector<std::string>& argv) const {
    std::vector<std::string> out{ip_, "netns", "exec", ns};
    out.insert(out.end(), argv.begin(), argv.end());
    return out;
  }

 private:
  std::string ip_;
  std::string tag_;
  std::string serverAddress_, clientAddress_;
  std::string why_;
  bool ok_ = false;
};

/** deploy/cyclonedds-lan.xml with its interface pinned to `interface` and a discovery tag of this
 * test's own: the shipped LAN configuration, as an operator would adapt it on a host. */
std::string lanConfigFor(const std::string& interface, const std::string& dir) {
  std::ifstream in(Service::sourceDir() + "/deploy/cyclonedds-lan.xml");
  std::stringstream text;
  text << in.rdbuf();
  std::string xml = std::regex_replace(text.str(), std::regex(R"(<NetworkInterface autodetermine="true"/>)"),
                                       "<NetworkInterface name=\"" + interface + "\"/>");
  xml = std::regex_replace(xml, std::regex("<Discovery>"),
                           "<Discovery>\n      <Tag>rmpd-netns-" + std::to_string(getpid()) + "</Tag>");
  const std::string path = dir + "/cyclonedds-" + interface + ".xml";
  std::ofstream(path) << xml;
  return path;
}

TEST(ServiceNetns, ServersAndAClientInTwoNamespacesPlanAndFailOverAcrossTheVethPair) {
  if (geteuid() != 0) GTEST_SKIP() << "network namespaces need root (CAP_NET_ADMIN and CAP_SYS_ADMIN)";
  NamespacePair hosts;
  if (!hosts.ok()) GTEST_SKIP() << "network namespaces cannot be made here: " << hosts.why();
  Service service(kDomain, "netns");  // only for its work directory and binaries
  const std::string serverConfig = lanConfigFor(hosts.serverInterface(), service.workDir());
  const std::string clientConfig = lanConfigFor(hosts.clientInterface(), service.workDir());

  std::map<std::string, std::unique_ptr<rmpd::test::ChildProcess>> servers;
  for (const std::string id : {"net-a", "net-b"}) {
    fs::create_directories(service.workDir() + "/" + id);
    servers[id] = std::make_unique<rmpd::test::ChildProcess>(
        hosts.in(hosts.servers(), {Service::binary("rmpd-server"), "--domain", std::to_string(kDomain), "--threads",
                                   "2", "--state-dir", service.workDir() + "/" + id, "--server-id", id, "--config",
                                   serverConfig}),
        std::map<std::string, std::string>{}, service.workDir() + "/" + id + ".log");
  }
  const auto logs = [&] {
    std::string out;
    for (const auto& id : {"net-a", "net-b"})
      out += "---- " + std::string(id) + " ----\n" + readText(service.workDir() + "/" + id + ".log");
    return out;
  };
  const auto cli = [&](const std::vector<std::string>& args, double timeout = 60.0) {
    std::vector<std::string> argv{Service::binary("rmpd"), "--domain", std::to_string(kDomain), "--config", clientConfig};
    argv.insert(argv.end(), args.begin(), args.end());
    return runCommand(hosts.in(hosts.clients(), argv), {}, timeout);
  };

  // Discovery across the pair: the client's namespace sees both servers.
  bool both = false;
  for (int attempt = 0; attempt < 30 && !both; ++attempt) {
    const CommandResult status = cli({"status", "--json", "--wait", "10"}, 20.0);
    both = status.out.find("\"net-a\"") != std::string::npos && status.out.find("\"net-b\"") != std::string::npos;
    if (!both) std::this_thread::sleep_for(500ms);
  }
  ASSERT_TRUE(both) << logs();
  const CommandResult put = cli({"scene", "put", "builtin:wallhole", "--wait", "30"});
  ASSERT_EQ(put.exitCode, 0) << put.out << put.err << logs();
  std::this_thread::sleep_for(1500ms);  // both servers list it ready

  std::map<std::string, int> answeredBy;
  for (int i = 0; i < 6; ++i) {
    const CommandResult plan =
        cli({"plan", "--scene", "wallhole", "--time", "20", "--seed", std::to_string(i), "--json", "--wait", "30"});
    ASSERT_EQ(plan.exitCode, 0) << plan.out << plan.err << logs();
    const auto json = rmpd::test::parseJson(plan.out);
    EXPECT_EQ(json.at("status").get<std::string>(), "SOLVED");
    ++answeredBy[json.at("server").get<std::string>()];
  }
  EXPECT_EQ(answeredBy["net-a"] + answeredBy["net-b"], 6);

  // A request pinned to net-a that runs its whole budget (RRT* improves until the end); net-a dies.
  const std::string outFile = service.workDir() + "/pinned.json";
  rmpd::test::ChildProcess pinned(
      hosts.in(hosts.clients(), {Service::binary("rmpd"), "--domain", std::to_string(kDomain), "--config", clientConfig,
                                 "plan", "--scene", "wallhole", "--planner", "rrtstar", "--time", "10", "--server",
                                 "net-a", "--json", "--wait", "30"}),
      {}, outFile);
  std::this_thread::sleep_for(2s);
  servers.at("net-a")->kill9();
  const auto deadline = std::chrono::steady_clock::now() + 40s;
  while (pinned.running() && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(100ms);
  ASSERT_FALSE(pinned.running()) << readText(outFile) << logs();
  // The file holds the CLI's stderr too (Cyclone may warn of the dead peer): the result is the line
  // that is a JSON object.
  std::ifstream in(outFile);
  std::stringstream text;
  std::string resultLine;
  for (std::string line; std::getline(in, line);) {
    text << line << '\n';
    if (!line.empty() && line.front() == '{') resultLine = line;
  }
  ASSERT_FALSE(resultLine.empty()) << text.str() << logs();
  const auto json = rmpd::test::parseJson(resultLine);
  EXPECT_EQ(json.at("server").get<std::string>(), "net-b") << text.str() << logs();
  EXPECT_NE(json.at("message").get<std::string>().find("server net-a was lost before answering"), std::string::npos)
      << text.str();
}

}  // namespace
