// Streamed feedback through the real server: the paths it streams are proved free (by the
// independent continuous re-check) and only ever improve, the PlanResult stays the one answer, a
// cancel mid-stream ends the stream with CANCELLED, and a client that does not stream gets none.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <mutex>
#include <thread>
#include <vector>

#include "client/Client.h"
#include "common/problems/ProblemBuilder.h"
#include "common/problems/SceneLoader.h"
#include "tests/benchmarks/ContinuousRecheck.h"
#include "tests/integration/Service.h"
#include "tests/integration/Subprocess.h"

namespace {

using rmpd::test::Service;
using Feedback = rmpd::msg::PlanFeedback;

/** What a streaming request's callback received, for checks after the result. */
class FeedbackLog {
 public:
  rmpd::Client::FeedbackCallback callback() {
    return [this](const Feedback& f) {
      const std::lock_guard lock(mutex_);
      events_.push_back(f);
    };
  }
  std::vector<Feedback> events() {
    const std::lock_guard lock(mutex_);
    return events_;
  }

 private:
  std::mutex mutex_;
  std::vector<Feedback> events_;
};

rmpd::Client::Options clientOptions(const Service& service) {
  rmpd::Client::Options options;
  options.domain = service.domain();
  options.discoveryTimeout = 20.0;
  options.replyGrace = 30.0;
  return options;
}

rmpd::msg::PlanRequest request(const std::string& scene, unsigned instances, std::uint64_t seed) {
  rmpd::msg::PlanRequest r;
  r.scene = scene;
  r.instances = instances;
  r.timeBudget = 30.0;
  r.seed = seed;
  return r;
}

/** The first streaming requests subscribe the client; their events may precede the discovery of its
 * feedback reader by the server's writer (rmpd.idl), longer so on a loaded machine. So requests are
 * sent until one is streamed: the events after it are the test's. */
void warmUpFeedback(rmpd::Client& client, const std::string& scene, const Service& service) {
  constexpr std::uint64_t kMaxWarmUps = 20;
  for (std::uint64_t seed = 1; seed <= kMaxWarmUps; ++seed) {
    FeedbackLog warmUp;
    ASSERT_EQ(client.plan(request(scene, 1, seed), warmUp.callback()).get().status,
              rmpd::msg::PlanStatus::SOLVED)
        << service.serverLog();
    if (!warmUp.events().empty()) return;
  }
  FAIL() << "no feedback in " << kMaxWarmUps << " streaming requests\n" << service.serverLog();
}

TEST(ServiceStreaming, StreamsProvedPathsThatOnlyImproveAndTheResultStaysTheAnswer) {
  Service service(64, "streaming");
  service.startServer(2);
  ASSERT_EQ(service.cli({"scene", "put", "builtin:wallhole"}).exitCode, 0) << service.serverLog();
  const rmpd::SceneDescription scene = rmpd::builtinScene("wallhole");
  const rmpd::bench::ContinuousRecheck recheck(scene, rmpd::buildProblem(scene));

  rmpd::Client client(clientOptions(service));
  warmUpFeedback(client, "wallhole", service);
  ASSERT_FALSE(HasFatalFailure());

  for (const std::uint64_t seed : {2u, 3u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    FeedbackLog log;
    const rmpd::msg::PlanResult result = client.plan(request("wallhole", 2, seed), log.callback()).get();
    ASSERT_EQ(result.status, rmpd::msg::PlanStatus::SOLVED) << result.message;
    const std::vector<Feedback> events = log.events();
    ASSERT_FALSE(events.empty()) << "no feedback for a streaming request\n" << service.serverLog();
    std::uint64_t lastSequence = 0;
    double lastLength = 1e300;
    unsigned paths = 0;
    unsigned finished = 0;
    for (const Feedback& f : events) {
      EXPECT_EQ(f.requestId, result.requestId);
      EXPECT_GT(f.sequence, lastSequence) << "events out of order";
      lastSequence = f.sequence;
      EXPECT_EQ(f.instances, 2u);
      EXPECT_LT(f.instance, 2u);
      EXPECT_EQ(f.serverId, result.serverId);
      if (f.event == Feedback::Event::INSTANCE_FINISHED) ++finished;
      if (f.path.empty()) continue;
      ++paths;
      EXPECT_LT(f.length, lastLength) << "a streamed path is longer than the one before it";
      lastLength = f.length;
      const auto outcome = recheck.check(f.path);
      EXPECT_TRUE(outcome.checked);
      EXPECT_FALSE(outcome.failure.has_value())
          << "streamed path " << f.sequence << ": motion " << outcome.failure->motion << " at "
          << outcome.failure->fraction << ": " << outcome.failure->what;
    }
    EXPECT_GE(paths, 1u) << "no streamed path";
    EXPECT_GE(finished, 1u) << "no instance reported finishing";
    EXPECT_EQ(result.instancesSolved, events.back().instancesSolved);
  }

  // A client that does not stream: its request asks for nothing, and it is answered as always.
  rmpd::Client plain(clientOptions(service));
  const rmpd::msg::PlanResult result = plain.plan(request("wallhole", 1, 4)).get();
  EXPECT_EQ(result.status, rmpd::msg::PlanStatus::SOLVED) << result.message;
}

// A client built from the IDL before PlanFeedback (its PlanRequest has no stream_feedback): the
// types are @appendable, so today's server reads its request and answers it, and streams nothing.
TEST(ServiceStreaming, AClientBuiltBeforeFeedbackIsStillAnswered) {
  Service service(66, "streaming-old-client");
  service.startServer(2);
  ASSERT_EQ(service.cli({"scene", "put", "builtin:wallhole"}).exitCode, 0) << service.serverLog();
  const auto old = rmpd::test::runCommand(
      {Service::binary("rmpd-test-old-client"), std::to_string(service.domain()), "old-client-1", "wallhole"}, service.env(),
      90.0);
  EXPECT_EQ(old.exitCode, 0) << old.err << service.serverLog();
  EXPECT_EQ(old.out, "status 0\n") << "status 0 is STATUS_SOLVED\n" << service.serverLog();
}

TEST(ServiceStreaming, ACancelMidStreamEndsTheStreamWithCancelled) {
  const std::string cfg = Service::sharedDir() + "/omplapp/3D/Apartment.cfg";
  if (!std::filesystem::exists(cfg))
    GTEST_SKIP() << "shared OMPL.app problems not found at " << cfg << " (set RMPD_SHARED_DIR)";
  // Apartment: post-processing takes a good part of a second, so a cancel sent on the first
  // event arrives while the instances are still at work.
  Service service(65, "streaming-cancel");
  service.startServer(2);
  ASSERT_EQ(service.cli({"scene", "put", cfg}, 120.0).exitCode, 0) << service.serverLog();
  rmpd::Client client(clientOptions(service));
  warmUpFeedback(client, "Apartment", service);
  ASSERT_FALSE(HasFatalFailure());

  std::mutex mutex;
  std::thread canceller;  // cancel() is not for the receive thread the callback runs on
  FeedbackLog log;
  const auto record = log.callback();
  auto pending = client.submit(request("Apartment", 2, 7), [&](const Feedback& f) {
    record(f);
    const std::lock_guard lock(mutex);
    if (!canceller.joinable()) canceller = std::thread([&client, id = f.requestId] { client.cancel(id); });
  });
  ASSERT_EQ(pending.result.wait_for(std::chrono::seconds(60)), std::future_status::ready) << service.serverLog();
  const rmpd::msg::PlanResult result = pending.result.get();
  const std::size_t eventsAtResult = log.events().size();
  {
    const std::lock_guard lock(mutex);
    if (canceller.joinable()) canceller.join();
  }
  EXPECT_EQ(result.status, rmpd::msg::PlanStatus::CANCELLED) << result.message;
  EXPECT_EQ(result.requestId, pending.requestId);
  EXPECT_GE(eventsAtResult, 1u);
  // Nothing more after the answer.
  std::this_thread::sleep_for(std::chrono::seconds(1));
  EXPECT_EQ(log.events().size(), eventsAtResult) << "feedback after the result";
}

}  // namespace
