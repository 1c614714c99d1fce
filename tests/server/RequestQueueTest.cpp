#include "server/RequestQueue.h"

#include <gtest/gtest.h>

#include <thread>

#include "tests/server/CollectingSink.h"

namespace rmpd {
namespace {

class RequestQueueTest : public ::testing::Test {
 protected:
  PendingRequest make(const std::string& client, std::uint64_t id) {
    msg::PlanRequest request;
    request.clientId = client;
    request.requestId = id;
    request.scene = "s";
    request.timeBudget = 1.0;
    auto control = std::make_shared<RequestControl>();
    EXPECT_TRUE(tracker.admit({client, id}, control));
    return PendingRequest(request, PendingRequest::Clock::now(), control, context);
  }

  test::CollectingSink sink;
  RequestTracker tracker;
  ReplyContext context{"test-server", sink, tracker};
};

TEST_F(RequestQueueTest, GivesTheRequestBackWhenFull) {
  RequestQueue queue(2);
  EXPECT_FALSE(queue.push(make("a", 1)));
  EXPECT_FALSE(queue.push(make("a", 2)));
  auto refused = queue.push(make("b", 1));
  ASSERT_TRUE(refused);
  EXPECT_EQ(refused->request().clientId, "b");
  EXPECT_EQ(queue.size(), 2u);
  refused->answer(msg::PlanResult{});
  EXPECT_EQ(sink.results().size(), 1u);
}

TEST_F(RequestQueueTest, ServesClientsRoundRobin) {
  RequestQueue queue(16);
  for (std::uint64_t i = 1; i <= 4; ++i) ASSERT_FALSE(queue.push(make("greedy", i)));
  ASSERT_FALSE(queue.push(make("polite", 1)));
  ASSERT_FALSE(queue.push(make("other", 1)));
  ASSERT_FALSE(queue.push(make("polite", 2)));
  std::vector<std::string> order;
  while (queue.size() > 0) {
    auto next = queue.pop();
    ASSERT_TRUE(next);
    order.push_back(next->key().str());
    next->answer(msg::PlanResult{});
  }
  // Each client in turn, in arrival order within a client.
  const std::vector<std::string> expected{"greedy#1", "polite#1", "other#1", "greedy#2",
                                          "polite#2", "greedy#3", "greedy#4"};
  EXPECT_EQ(order, expected);
}

TEST_F(RequestQueueTest, RemovesAQueuedRequestByKey) {
  RequestQueue queue(8);
  ASSERT_FALSE(queue.push(make("a", 1)));
  ASSERT_FALSE(queue.push(make("a", 2)));
  ASSERT_FALSE(queue.push(make("b", 1)));
  auto removed = queue.remove({"a", 2});
  ASSERT_TRUE(removed);
  EXPECT_EQ(removed->request().requestId, 2u);
  EXPECT_FALSE(queue.remove({"a", 2}));
  EXPECT_FALSE(queue.remove({"zzz", 1}));
  EXPECT_EQ(queue.size(), 2u);
  removed->answer(msg::PlanResult{});
  EXPECT_EQ(queue.pop()->key().str(), "a#1");
  EXPECT_EQ(queue.pop()->key().str(), "b#1");
}

TEST_F(RequestQueueTest, CloseWakesWorkersAndReturnsWhatWaited) {
  RequestQueue queue(8);
  std::atomic<bool> workerSawEnd{false};
  std::thread worker([&] {
    while (auto r = queue.pop()) r->answer(msg::PlanResult{});
    workerSawEnd = true;
  });
  // The worker may take some of these before close(); every one is answered exactly once either way.
  for (std::uint64_t i = 1; i <= 5; ++i) ASSERT_FALSE(queue.push(make("a", i)));
  auto left = queue.close();
  for (auto& r : left) r.answer(msg::PlanResult{});
  worker.join();
  EXPECT_TRUE(workerSawEnd);
  EXPECT_EQ(sink.results().size(), 5u);
  EXPECT_TRUE(queue.push(make("late", 1)));  // a closed queue refuses
}

TEST_F(RequestQueueTest, EveryPendingRequestIsAnsweredExactlyOnce) {
  {
    PendingRequest dropped = make("c", 7);
    PendingRequest answered = make("c", 8);
    answered.answer(msg::PlanResult{});
    answered.answer(msg::PlanResult{});  // ignored: already answered
  }  // `dropped` answers SERVER_ERROR itself
  const auto results = sink.results();
  ASSERT_EQ(results.size(), 2u);
  EXPECT_EQ(results[0].requestId, 8u);
  EXPECT_EQ(results[1].requestId, 7u);
  EXPECT_EQ(results[1].status, msg::PlanStatus::SERVER_ERROR);
  EXPECT_NE(results[1].message.find("dropped"), std::string::npos);
  EXPECT_EQ(results[0].serverId, "test-server");
  EXPECT_EQ(tracker.inFlight(), 0u);
}

TEST(RequestTrackerTest, FindsDuplicatesAndCancels) {
  RequestTracker tracker;
  auto control = std::make_shared<RequestControl>();
  EXPECT_TRUE(tracker.admit({"a", 1}, control));
  EXPECT_FALSE(tracker.admit({"a", 1}, std::make_shared<RequestControl>()));
  EXPECT_TRUE(tracker.cancel({"a", 1}));
  EXPECT_TRUE(control->cancelled);
  tracker.release({"a", 1});
  EXPECT_EQ(tracker.inFlight(), 0u);
}

TEST(RequestTrackerTest, RemembersCancelsThatArriveFirst) {
  RequestTracker tracker(std::chrono::seconds(30), 2);
  EXPECT_FALSE(tracker.cancel({"a", 5}));
  EXPECT_TRUE(tracker.takeEarlyCancel({"a", 5}));
  EXPECT_FALSE(tracker.takeEarlyCancel({"a", 5}));  // once
  // Bounded: the oldest early cancel is forgotten first.
  tracker.cancel({"a", 1});
  tracker.cancel({"a", 2});
  tracker.cancel({"a", 3});
  EXPECT_FALSE(tracker.takeEarlyCancel({"a", 1}));
  EXPECT_TRUE(tracker.takeEarlyCancel({"a", 3}));
}

TEST(RequestTrackerTest, ShutdownFlagsEveryRequestInFlight) {
  RequestTracker tracker;
  auto a = std::make_shared<RequestControl>();
  auto b = std::make_shared<RequestControl>();
  tracker.admit({"a", 1}, a);
  tracker.admit({"b", 1}, b);
  tracker.shutdownAll();
  EXPECT_TRUE(a->stopRequested());
  EXPECT_TRUE(b->shuttingDown);
}

}  // namespace
}  // namespace rmpd
