// The partitions that say who a client is (idl/Topics.h): its results' and its requests', never a
// wildcard, and which writers a server lets act for a client.
#include <gtest/gtest.h>

#include "idl/Topics.h"

namespace rmpd::dds {
namespace {

TEST(Partitions, AClientsPartitionsAreLiteralEvenForAnIdWithWildcards) {
  EXPECT_EQ(resultPartition("robot-1"), "rmpd.client.robot-1");
  EXPECT_EQ(requestPartition("robot-1"), "rmpd.request.robot-1");
  EXPECT_EQ(requestPartition("a*b?c[d"), "rmpd.request.a_b_c_d");
  EXPECT_TRUE(hasPartitionWildcard("a*b"));
  EXPECT_FALSE(hasPartitionWildcard("robot-1"));
}

TEST(Partitions, OnlyAWriterInTheClientsOwnRequestPartitionOrTheDefaultOneActsForIt) {
  EXPECT_TRUE(mayActFor({"rmpd.request.robot-1"}, "robot-1"));
  EXPECT_TRUE(mayActFor({""}, "robot-1"));  // a client built before request partitions, unsecured
  EXPECT_FALSE(mayActFor({"rmpd.request.robot-2"}, "robot-1"));
  EXPECT_FALSE(mayActFor({"rmpd.request.robot-1", "rmpd.request.robot-2"}, "robot-1"));
  EXPECT_FALSE(mayActFor({"rmpd.request.*"}, "robot-1"));
  EXPECT_FALSE(mayActFor({}, "robot-1"));
  // An id with wildcards is refused BAD_REQUEST by the server; its writer is still its own.
  EXPECT_TRUE(mayActFor({"rmpd.request.a_b"}, "a*b"));
}

}  // namespace
}  // namespace rmpd::dds
