// rmpd-loadgen's command line, without DDS: lists, ranges, defaults, --help.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "tests/cmdline/CommandLineForTest.h"
#include "client/loadgen/LoadCommandLine.h"

namespace {

rmpd::LoadCommandLine parse(std::vector<const char*> args) {
  return rmpd::test::parseCommandLine(rmpd::parseLoadCommandLine, "rmpd-loadgen", std::move(args));
}

std::string parseError(std::vector<const char*> args) {
  return rmpd::test::commandLineError(rmpd::parseLoadCommandLine, "rmpd-loadgen", std::move(args));
}

TEST(LoadCommandLine, ParsesTheOptions) {
  const auto line = parse({"--domain", "97", "--skip", "throughput,integrity", "--throughput-clients", "2,8",
                           "--budget", "10", "--kill-pid", "1234", "--kill-at", "0.5", "--window", "3",
                           "--stream", "--stream-scene", "builtin:wallhole", "--cpu-scene", "wallhole"});
  EXPECT_EQ(line.options.client.domain, 97);
  EXPECT_EQ(line.skip, (std::vector<std::string>{"throughput", "integrity"}));
  EXPECT_EQ(line.options.throughputClients, (std::vector<unsigned>{2, 8}));
  EXPECT_DOUBLE_EQ(line.options.requestBudget, 10.0);
  EXPECT_EQ(line.options.killPid, 1234);
  EXPECT_DOUBLE_EQ(line.options.killAt, 0.5);
  EXPECT_EQ(line.options.integrityWindow, 3u);
  EXPECT_TRUE(line.options.streamOverhead);
  EXPECT_EQ(line.options.streamScene, "builtin:wallhole");
  EXPECT_EQ(line.options.cpuScene, "wallhole");
  const auto defaults = parse({});
  EXPECT_EQ(defaults.options.throughputClients, (std::vector<unsigned>{1, 4, 16}));
  EXPECT_EQ(defaults.options.overheadRequests, 2000u);
  EXPECT_TRUE(defaults.skip.empty());
  EXPECT_FALSE(defaults.help);
}

TEST(LoadCommandLine, ChecksRanges) {
  EXPECT_NE(parseError({"--domain", "500"}).find("--domain"), std::string::npos);
  EXPECT_NE(parseError({"--window", "0"}).find("--window"), std::string::npos);
  EXPECT_NE(parseError({"--kill-pid", "4294967295"}).find("--kill-pid"), std::string::npos);  // was pid -1
  EXPECT_NE(parseError({"--kill-at", "1.5"}).find("--kill-at: expects a finite number in [0, 1], got '1.5'"),
            std::string::npos);
  EXPECT_NE(parseError({"--budget", "2x"}).find("--budget"), std::string::npos);
  EXPECT_NE(parseError({"--throughput-clients", "1,0"}).find("--throughput-clients"), std::string::npos);
  EXPECT_NE(parseError({"--skip", "overhed"}).find("overhed"), std::string::npos);
  EXPECT_TRUE(parse({"--help"}).help);
  EXPECT_NE(rmpd::loadgenUsage().find("--soak-server-pid"), std::string::npos);
}

}  // namespace
