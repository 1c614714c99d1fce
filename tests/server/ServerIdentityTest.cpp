// The server id kept in the state directory: made once, the same after a restart, distinct per directory.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "server/ServerIdentity.h"

namespace fs = std::filesystem;

TEST(ServerIdentity, IsKeptInTheStateDirectoryAcrossRestarts) {
  const fs::path base = fs::temp_directory_path() / ("rmpd-identity-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  fs::remove_all(base);
  const std::string first = rmpd::persistentServerId((base / "a").string());
  EXPECT_EQ(first.rfind("rmpd-server@", 0), 0u) << first;
  EXPECT_TRUE(fs::exists(base / "a" / "server-id"));
  EXPECT_EQ(rmpd::persistentServerId((base / "a").string()), first) << "a restart must keep the id";
  EXPECT_NE(rmpd::persistentServerId((base / "b").string()), first) << "two state directories, two servers";
  fs::create_directories(base / "c");
  std::ofstream(base / "c" / "server-id") << "robot-lab-1\n";
  EXPECT_EQ(rmpd::persistentServerId((base / "c").string()), "robot-lab-1") << "an id an operator wrote is used";
  fs::remove_all(base);
}
