// rmpd-server's command line (no DDS): required options, ranges, defaults, --help.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "tests/cmdline/CommandLineForTest.h"
#include "server/ServerOptions.h"

namespace {

rmpd::ServerOptions parse(std::vector<const char*> args) {
  return rmpd::test::parseCommandLine(rmpd::parseServerOptions, "rmpd-server", std::move(args));
}

std::string parseError(std::vector<const char*> args) {
  return rmpd::test::commandLineError(rmpd::parseServerOptions, "rmpd-server", std::move(args));
}

TEST(ServerOptions, ParsesEveryOption) {
  const auto o = parse({"--domain",
                        "7",
                        "--threads",
                        "3",
                        "--state-dir",
                        "/tmp/s",
                        "--config",
                        "c.xml",
                        "--security",
                        "pki",
                        "--server-id",
                        "a",
                        "--queue-capacity",
                        "9",
                        "--default-instances",
                        "2",
                        "--max-instances",
                        "8",
                        "--cores",
                        "4",
                        "--max-budget",
                        "12.5",
                        "--max-triangles",
                        "100",
                        "--max-scene-bytes",
                        "4500",
                        "--max-scenes",
                        "3",
                        "--max-client-requests",
                        "5",
                        "--no-republish",
                        "--log-level",
                        "warn"});
  EXPECT_EQ(o.domain, 7);
  EXPECT_EQ(o.threads, 3u);
  EXPECT_EQ(o.stateDir, "/tmp/s");
  EXPECT_EQ(o.configFile, "c.xml");
  EXPECT_EQ(o.securityDir, "pki");
  EXPECT_EQ(o.serverId, "a");
  EXPECT_EQ(o.queueCapacity, 9u);
  EXPECT_EQ(o.defaultInstances, 2u);
  EXPECT_EQ(o.maxInstances, 8u);
  EXPECT_EQ(o.cores, 4u);
  EXPECT_DOUBLE_EQ(o.maxBudget, 12.5);
  EXPECT_EQ(o.maxTriangles, 100u);
  EXPECT_EQ(o.maxSceneBytes, 4500u);
  EXPECT_EQ(o.maxScenes, 3u);
  EXPECT_EQ(o.maxClientRequests, 5u);
  EXPECT_FALSE(o.republishScenes);
  EXPECT_EQ(o.logLevel, "warn");
  EXPECT_FALSE(o.help);
}

TEST(ServerOptions, KeepsTheDefaults) {
  const auto o = parse({"--domain", "0", "--state-dir", "d"});
  EXPECT_EQ(o.threads, 2u);
  EXPECT_EQ(o.queueCapacity, 64u);
  EXPECT_EQ(o.maxInstances, 64u);
  EXPECT_DOUBLE_EQ(o.maxBudget, 3600.0);
  EXPECT_EQ(o.maxTriangles, 2'000'000u);
  EXPECT_EQ(o.maxSceneBytes, 256u << 20);
  EXPECT_GE(o.cores, 1u);  // the machine's
  EXPECT_TRUE(o.republishScenes);
  EXPECT_EQ(o.logLevel, "info");
}

TEST(ServerOptions, NamesTheBadOrMissingOption) {
  EXPECT_NE(parseError({"--state-dir", "d"}).find("--domain is required"), std::string::npos);
  EXPECT_NE(parseError({"--domain", "1"}).find("--state-dir is required"), std::string::npos);
  EXPECT_NE(
      parseError({"--domain", "233", "--state-dir", "d"}).find("--domain: Value 233 not in range 0 to 232"),
      std::string::npos);
  EXPECT_NE(parseError({"--domain", "1", "--state-dir", "d", "--threads", "0"}).find("--threads"),
            std::string::npos);
  EXPECT_NE(parseError({"--domain", "1", "--state-dir", "d", "--threads", "two"}).find("got 'two'"),
            std::string::npos);
  EXPECT_NE(
      parseError({"--domain", "1", "--state-dir", "d", "--max-triangles", "2000001"}).find("--max-triangles"),
      std::string::npos);
  EXPECT_NE(parseError({"--domain", "1", "--state-dir", "d", "--max-budget", "inf"}).find("--max-budget"),
            std::string::npos);
  EXPECT_NE(parseError({"--domain", "1", "--state-dir", "d", "--max-budget", "0"}).find("--max-budget"),
            std::string::npos);
  EXPECT_NE(
      parseError({"--domain", "1", "--state-dir", "d", "--default-instances", "9", "--max-instances", "8"})
          .find("--default-instances exceeds --max-instances"),
      std::string::npos);
  EXPECT_NE(parseError({"--domain", "1", "--state-dir", "d", "--frob"}).find("--frob"), std::string::npos);
}

TEST(ServerOptions, HelpNeedsNoRequiredOption) {
  EXPECT_TRUE(parse({"--help"}).help);
  EXPECT_TRUE(parse({"-h"}).help);
  const std::string usage = rmpd::serverUsage();
  for (const char* option : {"--domain", "--state-dir", "--max-scene-bytes", "--no-republish", "--log-level"})
    EXPECT_NE(usage.find(option), std::string::npos) << option;
}

}  // namespace
