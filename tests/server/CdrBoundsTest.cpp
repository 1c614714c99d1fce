// The bounds check every reader makes before Cyclone decodes a sample (idl/CdrBounds.h): what any
// writer sends passes, what overruns its bytes or leaves out a struct is refused by name.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <iterator>

#include "common/problems/SceneLoader.h"
#include "idl/CdrBounds.h"
#include "tests/fuzz/WireCdr.h"

namespace rmpd {
namespace {

template <class M>
std::string violationOf(const std::string& body) {
  return wire::cdrBoundsViolation(reinterpret_cast<const unsigned char*>(body.data()), body.size(), false,
                                  wire::Traits<M>::descriptor()->m_ops);
}

std::string fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in) << path;
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void setU32(std::string& bytes, std::size_t offset, std::uint32_t value) { std::memcpy(&bytes[offset], &value, 4); }

msg::PlanResult solvedResult() {
  msg::PlanResult result;
  result.clientId = "robot-1";
  result.requestId = 3;
  result.status = msg::PlanStatus::SOLVED;
  result.path = {{0.0, 1.0}, {2.0, 3.0}, {4.0, 5.0}};
  result.scene = "narrow2d";
  return result;
}

TEST(CdrBoundsTest, WhatAWriterSendsPasses) {
  for (const auto& name : builtinSceneNames()) {
    SCOPED_TRACE(name);
    EXPECT_EQ(violationOf<msg::Scene>(fuzz::cdrOf(msg::Scene{builtinScene(name), 1})), "");
  }
  msg::PlanRequest request;
  request.clientId = "robot-1";
  request.scene = "wallhole";
  request.start = {1, 2, 3, 0, 0, 0, 1};
  request.goal = {4, 5, 6, 0, 0, 0, 1};
  EXPECT_EQ(violationOf<msg::PlanRequest>(fuzz::cdrOf(request)), "");
  EXPECT_EQ(violationOf<msg::PlanResult>(fuzz::cdrOf(solvedResult())), "");
  msg::ServerStatus status;
  status.serverId = "server-1";
  status.scenes = {msg::SceneInfo{"wallhole", 2, true}};
  status.rejectedScenes = {msg::SceneRejection{"big", 1, "too many triangles"}};
  status.peers = {"server-2", "server-3"};
  EXPECT_EQ(violationOf<msg::ServerStatus>(fuzz::cdrOf(status)), "");
}

TEST(CdrBoundsTest, ASequenceOfStringsThatOverrunsTheSampleIsRefused) {
  msg::ServerStatus status;
  status.serverId = "server-1";
  status.peers = {"server-2"};
  std::string body = fuzz::cdrOf(status);
  const std::size_t count = body.rfind("server-2") - 8;  // the count, after the sequence's DHEADER
  setU32(body, count, 1'000'000);
  EXPECT_NE(violationOf<msg::ServerStatus>(body).find("1000000 strings cannot fit"), std::string::npos);
  setU32(body, count, 1);
  setU32(body, count + 4, 200);  // the string's length
  EXPECT_NE(violationOf<msg::ServerStatus>(body).find("a string runs past the end"), std::string::npos);
}

// A server built before `peers` sends its status without it: decoded, with no peers.
TEST(CdrBoundsTest, AStatusWithoutPeersFromAnOlderServerIsDecodedWithNone) {
  msg::ServerStatus status;
  status.serverId = "server-1";
  status.incarnation = 7;
  std::string body = fuzz::cdrOf(status);
  body.resize(body.size() - 8);  // the empty sequence: its DHEADER and its count
  setU32(body, 0, static_cast<std::uint32_t>(body.size() - 4));
  EXPECT_EQ(violationOf<msg::ServerStatus>(body), "");
  const auto sample = fuzz::wireSampleFromCdr<msg::ServerStatus>(reinterpret_cast<const std::uint8_t*>(body.data()),
                                                                 body.size());
  ASSERT_NE(sample, nullptr);
  const msg::ServerStatus decoded = wire::Traits<msg::ServerStatus>::fromWire(*sample);
  EXPECT_EQ(decoded.incarnation, 7u);
  EXPECT_TRUE(decoded.peers.empty());
}

TEST(CdrBoundsTest, EveryTruncationOfASampleIsRefused) {
  const std::string body = fuzz::cdrOf(solvedResult());
  for (std::size_t size = 0; size < body.size(); ++size) {
    SCOPED_TRACE(size);
    EXPECT_NE(violationOf<msg::PlanResult>(body.substr(0, size)), "");
  }
}

TEST(CdrBoundsTest, AMalformedSamplesRequestIdIsReadFromItsFirstBytes) {
  // The key of a result is its client id only; the request id follows it on the wire.
  const std::string body = fuzz::cdrOf(solvedResult());
  const auto idOf = [&](std::size_t size) {
    return wire::leadingRequestId(reinterpret_cast<const unsigned char*>(body.data()), size, false);
  };
  const std::size_t prefix = 4 /* DHEADER */ + 4 + 8 /* "robot-1" with its NUL, no padding */ + 8;
  EXPECT_EQ(idOf(body.size()), 3u);
  EXPECT_EQ(idOf(prefix), 3u);
  EXPECT_FALSE(idOf(prefix - 1));
  EXPECT_FALSE(idOf(0));
}

TEST(CdrBoundsTest, ASequenceOfDoublesLongerThanTheSampleIsRefused) {
  // Cyclone 0.10.2 checks such a sequence for 4 bytes an element and reads 8: the fuzzers' inputs.
  for (const char* target : {"wire_scene", "plan_request"}) {
    SCOPED_TRACE(target);
    const std::string input = fileBytes(std::string(RMPD_FUZZ_REGRESSIONS) + "/" + target +
                                        "/cyclone-0.10.2-double-sequence-overread.cdr");
    const std::string why = std::string(target) == "wire_scene" ? violationOf<msg::Scene>(input)
                                                                 : violationOf<msg::PlanRequest>(input);
    EXPECT_NE(why.find("values of 8 bytes run past the end of the sample"), std::string::npos) << why;
  }
}

TEST(CdrBoundsTest, AStructThatLeavesOutANestedStructIsRefusedButOneWithoutTrailingValuesPasses) {
  std::string scene = fuzz::cdrOf(msg::Scene{builtinScene("wallhole"), 1});
  setU32(scene, 0, 0);  // a DHEADER of 0: no member at all, the bitmap and meshes included
  EXPECT_NE(violationOf<msg::Scene>(scene).find("before a nested struct"), std::string::npos);

  // An older writer's request: without the members appended since (they are plain values).
  msg::PlanRequest request;
  request.clientId = "robot-1";
  request.scene = "wallhole";
  request.server = "server-9";  // the last member before clearance_margin and stream_feedback
  std::string body = fuzz::cdrOf(request);
  body.resize(body.rfind("server-9") + std::strlen("server-9") + 1);
  setU32(body, 0, static_cast<std::uint32_t>(body.size() - 4));
  EXPECT_EQ(violationOf<msg::PlanRequest>(body), "");
}

}  // namespace
}  // namespace rmpd
