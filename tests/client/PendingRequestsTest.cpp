#include <gtest/gtest.h>

#include "client/Client.h"
#include "client/PendingRequests.h"

namespace rmpd {
namespace {

using Clock = PendingRequests::Clock;

msg::PlanRequest request(std::uint64_t id) {
  msg::PlanRequest r;
  r.clientId = "robot";
  r.requestId = id;
  return r;
}

msg::PlanResult result(const std::string& client, std::uint64_t id) {
  msg::PlanResult r;
  r.clientId = client;
  r.requestId = id;
  r.status = msg::PlanStatus::SOLVED;
  return r;
}

TEST(PendingRequests, AnAnswerCompletesItsFutureOnceAndLaterCopiesAreCounted) {
  PendingRequests pending("robot", 100);
  auto future = pending.add(request(100), Clock::now() + std::chrono::hours(1), {});
  EXPECT_TRUE(pending.answer(result("robot", 100), 101));
  EXPECT_EQ(future.get().status, msg::PlanStatus::SOLVED);
  EXPECT_FALSE(pending.answer(result("robot", 100), 101));  // a duplicate
  EXPECT_FALSE(pending.answer(result("robot", 555), 101));  // never sent
  EXPECT_FALSE(pending.answer(result("other", 100), 101));  // another client's
  const RequestCounts& counts = pending.counts();
  EXPECT_EQ(counts.submitted, 1u);
  EXPECT_EQ(counts.answered, 1u);
  EXPECT_EQ(counts.duplicates, 1u);
  EXPECT_EQ(counts.strays, 2u);
}

TEST(PendingRequests, ExpiresOnlyWhatIsPastItsDeadlineUnlessEveryServerIsLost) {
  PendingRequests pending("robot", 1);
  const auto now = Clock::now();
  auto soon = pending.add(request(1), now + std::chrono::seconds(1), {});
  auto later = pending.add(request(2), now + std::chrono::hours(1), {});
  const auto expired = pending.expire(now + std::chrono::seconds(2), false, 10.0);
  ASSERT_EQ(expired.size(), 1u);
  EXPECT_EQ(expired[0], 1u);
  try {
    soon.get();
    ADD_FAILURE() << "expected ServiceUnavailable";
  } catch (const ServiceUnavailable& e) {
    EXPECT_NE(std::string(e.what()).find("within its time budget plus 10 s"), std::string::npos) << e.what();
  }
  // A result for the expired request is late, not a duplicate.
  EXPECT_FALSE(pending.answer(result("robot", 1), 3));
  EXPECT_EQ(pending.counts().late, 1u);

  EXPECT_EQ(pending.expire(now + std::chrono::seconds(2), true, 10.0).size(), 1u);
  EXPECT_THROW(later.get(), ServiceUnavailable);
  EXPECT_EQ(pending.counts().failed, 2u);
}

TEST(PendingRequests, KnowsEachRequestsFeedbackCallbackUntilItIsAnswered) {
  PendingRequests pending("robot", 1);
  int heard = 0;
  auto future = pending.add(request(1), Clock::now() + std::chrono::hours(1),
                            [&](const msg::PlanFeedback&) { ++heard; });
  auto callback = pending.feedbackFor(1);
  ASSERT_TRUE(callback);
  callback(msg::PlanFeedback{});
  EXPECT_EQ(heard, 1);
  EXPECT_FALSE(pending.feedbackFor(2));
  pending.answer(result("robot", 1), 2);
  EXPECT_FALSE(pending.feedbackFor(1));
}

TEST(PendingRequests, AbandonsEveryRequestAtShutdown) {
  PendingRequests pending("robot", 1);
  auto a = pending.add(request(1), Clock::now() + std::chrono::hours(1), {});
  auto b = pending.add(request(2), Clock::now() + std::chrono::hours(1), {});
  pending.abandonAll();
  EXPECT_THROW(a.get(), ServiceUnavailable);
  EXPECT_THROW(b.get(), ServiceUnavailable);
}

}  // namespace
}  // namespace rmpd
