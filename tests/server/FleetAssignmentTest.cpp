// The fleet's assignment logic without DDS: rendezvous hashing, the live set, and the claim book
// that decides when and by whom a request of a lost server is planned again.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "server/ClaimBook.h"
#include "server/FleetView.h"
#include "server/Rendezvous.h"

namespace rmpd {
namespace {

using Clock = FleetView::Clock;
using std::chrono::milliseconds;
using std::chrono::seconds;

msg::ServerStatus statusOf(const std::string& id, std::uint64_t incarnation = 1, bool holdsScene = true) {
  msg::ServerStatus status;
  status.serverId = id;
  status.incarnation = incarnation;
  status.threads = 1;
  if (holdsScene) status.scenes.push_back(msg::SceneInfo{"cage", 1, true});
  return status;
}

msg::PlanRequest requestOf(std::uint64_t id, const std::string& server = "") {
  msg::PlanRequest request;
  request.clientId = "robot";
  request.requestId = id;
  request.scene = "cage";
  request.timeBudget = 10.0;
  request.server = server;
  return request;
}

TEST(Rendezvous, EveryRequestHasOneOwnerAndOnlyTheLostServersRequestsMove) {
  const std::vector<std::string> three{"a", "b", "c"};
  const std::vector<std::string> withoutB{"a", "c"};
  std::map<std::string, int> owned;
  for (std::uint64_t id = 1; id <= 3000; ++id) {
    const RequestKey key{"robot", id};
    const std::string owner = rendezvousOwner(key, three);
    ++owned[owner];
    // The order the candidates are listed in does not matter.
    EXPECT_EQ(owner, rendezvousOwner(key, {"c", "a", "b"}));
    if (owner != "b") {
      EXPECT_EQ(rendezvousOwner(key, withoutB), owner) << "request " << id << " moved";
    }
  }
  for (const auto& id : three) EXPECT_NEAR(owned[id], 1000, 120) << id << " gets a third of the requests";
  EXPECT_EQ(rendezvousOwner({"robot", 1}, {}), "");
}

TEST(FleetView, AServerJoinsAfterTheJoinDelayAndLeavesOnLossStalenessOrRestart) {
  FleetView fleet(FleetView::Timing{seconds(1), seconds(9)});
  const auto t0 = Clock::now();
  fleet.seen(statusOf("a"), t0);
  fleet.seen(statusOf("b"), t0 + milliseconds(500));
  EXPECT_EQ(fleet.candidates("cage", t0 + milliseconds(1200)), std::vector<std::string>{"a"}) << "b has not joined";
  EXPECT_EQ(fleet.candidates("cage", t0 + milliseconds(1600)), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(fleet.candidates("other", t0 + milliseconds(1600)), (std::vector<std::string>{"a", "b"}))
      << "nobody holds it: every joined server";

  fleet.lost("b", t0 + seconds(2));
  EXPECT_FALSE(fleet.isLive("b", t0 + seconds(2)));
  EXPECT_EQ(fleet.lostFor("b", t0 + seconds(3)), std::optional<Clock::duration>(seconds(1)));

  // Quiet for longer than staleAfter: gone without any event.
  EXPECT_TRUE(fleet.isLive("a", t0 + seconds(9)));
  EXPECT_FALSE(fleet.isLive("a", t0 + seconds(10)));
  EXPECT_TRUE(fleet.lostFor("a", t0 + seconds(10)).has_value());

  // The same id with another incarnation: the old one is lost, the new one joins anew.
  fleet.seen(statusOf("c", 1), t0);
  fleet.seen(statusOf("c", 2), t0 + seconds(3));
  EXPECT_TRUE(fleet.isLive("c", t0 + seconds(3)));
  const auto now = t0 + seconds(3) + milliseconds(500);
  fleet.seen(statusOf("a"), now);
  EXPECT_EQ(fleet.candidates("cage", now), std::vector<std::string>{"a"}) << "the restarted c has not joined yet";
}

/** Three servers' books fed the same events: exactly one takes each lost request over. */
class ClaimBookFleet : public ::testing::Test {
 protected:
  ClaimBookFleet() : t0_(Clock::now()) {
    for (const auto& id : {"a", "b", "c"}) fleet_.seen(statusOf(id), t0_ - seconds(5));
  }
  FleetView fleet_{FleetView::Timing{seconds(1), seconds(9)}};
  Clock::time_point t0_;
};

TEST_F(ClaimBookFleet, ALostPlannersRequestsAreTakenOverOnceByTheirSuccessor) {
  std::map<std::string, ClaimBook> books;
  for (const auto& id : {"a", "b", "c"}) books.emplace(id, ClaimBook(id, ClaimBook::Timing{}));
  // 300 requests pinned to b, which claims them all, answers the first 100 and dies.
  for (std::uint64_t id = 1; id <= 300; ++id) {
    for (auto& [self, book] : books)
      if (self != "b") book.watch(requestOf(id, "b"), t0_, "b");
    for (auto& [self, book] : books) {
      book.claimed(msg::Claim{"robot", id, "b", msg::Claim::State::PLANNING}, t0_);
      if (id <= 100) book.claimed(msg::Claim{"robot", id, "b", msg::Claim::State::ANSWERED}, t0_);
    }
  }
  EXPECT_EQ(books.at("a").size(), 200u);
  fleet_.lost("b", t0_ + seconds(1));
  for (const auto& id : {"a", "c"}) fleet_.seen(statusOf(id), t0_ + seconds(1));
  EXPECT_TRUE(books.at("a").takeOvers(fleet_, t0_ + milliseconds(1200)).empty()) << "within the loss settle time";

  std::multiset<std::uint64_t> taken;
  std::map<std::string, std::size_t> takenBy;
  for (const auto& self : {"a", "c"})
    for (const auto& takeOver : books.at(self).takeOvers(fleet_, t0_ + seconds(2))) {
      taken.insert(takeOver.request.requestId);
      ++takenBy[self];
      EXPECT_EQ(takeOver.lost, std::vector<std::string>{"b"});
      EXPECT_EQ(rendezvousOwner({"robot", takeOver.request.requestId}, {"a", "c"}), self);
    }
  EXPECT_EQ(taken.size(), 200u);
  for (std::uint64_t id = 101; id <= 300; ++id) EXPECT_EQ(taken.count(id), 1u) << "request " << id;
  // Each survivor keeps what the other took, until that one announces the answer.
  EXPECT_EQ(books.at("a").size(), takenBy["c"]);
  EXPECT_EQ(books.at("c").size(), takenBy["a"]);
}

TEST_F(ClaimBookFleet, ARequestNobodyClaimsIsPassedOnAfterTheClaimTimeout) {
  ClaimBook a("a", ClaimBook::Timing{});
  // Pinned to a server that is not on the domain: nobody claims it.
  a.watch(requestOf(7, "ghost"), t0_, "ghost");
  EXPECT_TRUE(a.takeOvers(fleet_, t0_ + seconds(1)).empty());
  // Find a request whose successor among a, b, c is a, and one whose successor is b.
  std::uint64_t toA = 0, toB = 0;
  for (std::uint64_t id = 1; (toA == 0 || toB == 0) && id < 1000; ++id) {
    const std::string owner = rendezvousOwner({"robot", id}, {"a", "b", "c"});
    if (owner == "a" && toA == 0) toA = id;
    if (owner == "b" && toB == 0) toB = id;
  }
  ClaimBook book("a", ClaimBook::Timing{});
  book.watch(requestOf(toA, "ghost"), t0_, "ghost");
  book.watch(requestOf(toB, "ghost"), t0_, "ghost");
  const auto first = book.takeOvers(fleet_, t0_ + seconds(3));
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first.front().request.requestId, toA);
  // b is expected to claim toB now; it does not (it never received it): a takes it after another timeout.
  EXPECT_TRUE(book.takeOvers(fleet_, t0_ + seconds(4)).empty());
  const auto second = book.takeOvers(fleet_, t0_ + seconds(6));
  ASSERT_EQ(second.size(), 1u);
  EXPECT_EQ(second.front().request.requestId, toB);
  EXPECT_EQ(second.front().lost, (std::vector<std::string>{"ghost", "b"}));
}

TEST_F(ClaimBookFleet, AClaimOrAnswerThatArrivesBeforeItsRequestIsRemembered) {
  ClaimBook book("a", ClaimBook::Timing{});
  book.claimed(msg::Claim{"robot", 1, "b", msg::Claim::State::PLANNING}, t0_);
  book.claimed(msg::Claim{"robot", 2, "b", msg::Claim::State::ANSWERED}, t0_);
  book.watch(requestOf(1), t0_, "c");
  book.watch(requestOf(2), t0_, "b");
  EXPECT_TRUE(book.watching({"robot", 1}));
  EXPECT_FALSE(book.watching({"robot", 2})) << "answered before it arrived";
  // Claimed by b, which stays live: never passed on, even after the claim timeout.
  fleet_.seen(statusOf("b"), t0_ + seconds(5));
  EXPECT_TRUE(book.takeOvers(fleet_, t0_ + seconds(5)).empty());
  EXPECT_EQ(book.size(), 1u);
}

TEST_F(ClaimBookFleet, ARequestOfAServerRestartedUnderItsIdIsTakenOver) {
  ClaimBook a("a", ClaimBook::Timing{});
  std::uint64_t toA = 1;
  while (rendezvousOwner({"robot", toA}, {"a", "c"}) != "a") ++toA;
  a.watch(requestOf(toA, "b"), t0_, "b");
  a.claimed(msg::Claim{"robot", toA, "b", msg::Claim::State::PLANNING}, t0_);
  // b is killed and back within its lease: no loss event, only a new incarnation.
  fleet_.seen(statusOf("b", 2), t0_ + seconds(2));
  const auto taken = a.takeOvers(fleet_, t0_ + seconds(2));
  ASSERT_EQ(taken.size(), 1u);
  EXPECT_EQ(taken.front().lost, std::vector<std::string>{"b"});
}

TEST_F(ClaimBookFleet, TheBookIsBounded) {
  ClaimBook book("a", ClaimBook::Timing{}, 10);
  for (std::uint64_t id = 1; id <= 25; ++id) book.watch(requestOf(id, "b"), t0_, "b");
  EXPECT_EQ(book.size(), 10u);
  EXPECT_EQ(book.dropped(), 15u);
  EXPECT_TRUE(book.watching({"robot", 25}));
  EXPECT_FALSE(book.watching({"robot", 1}));
}

}  // namespace
}  // namespace rmpd
