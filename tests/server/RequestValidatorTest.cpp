#include "server/RequestValidator.h"

#include <gtest/gtest.h>

#include <limits>

#include "common/planners/PlannerRegistry.h"
#include "common/problems/ProblemBuilder.h"
#include "common/problems/SceneLoader.h"
#include "idl/RequestFailure.h"

namespace rmpd {
namespace {

msg::PlanRequest validRequest() {
  msg::PlanRequest request;
  // Assigned from std::string, not from a literal: GCC 12 raises a false -Wrestrict on the latter.
  request.clientId = std::string("client");
  request.requestId = 1;
  request.scene = std::string("scene");
  request.timeBudget = 1.0;
  return request;
}

template <class Failure>
void expectFailure(const std::function<void()>& call, const std::string& fragment) {
  try {
    call();
    FAIL() << "expected a failure mentioning '" << fragment << "'";
  } catch (const Failure& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(RequestValidatorTest, ChecksTheFieldsThatNeedNoScene) {
  const RequestLimits limits{1, 8, 60.0};
  EXPECT_EQ(checkRequestFields(validRequest(), limits), defaultPlannerName());

  auto r = validRequest();
  r.clientId.clear();
  expectFailure<BadRequest>([&] { checkRequestFields(r, limits); }, "client id");
  for (double budget : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    r = validRequest();
    r.timeBudget = budget;
    expectFailure<BadRequest>([&] { checkRequestFields(r, limits); }, "time budget");
  }
  r = validRequest();
  r.timeBudget = 61.0;
  expectFailure<BadRequest>([&] { checkRequestFields(r, limits); }, "limit");
  r = validRequest();
  r.instances = 9;
  expectFailure<BadRequest>([&] { checkRequestFields(r, limits); }, "too many instances");
  r = validRequest();
  r.planner = "teleport";
  expectFailure<BadRequest>([&] { checkRequestFields(r, limits); }, "unknown planner 'teleport'");
  r = validRequest();
  r.goal = {1.0, std::numeric_limits<double>::quiet_NaN()};
  expectFailure<BadRequest>([&] { checkRequestFields(r, limits); }, "not finite");

  r = validRequest();
  EXPECT_EQ(resolvedInstances(r, limits), 1u);
  r.instances = 4;
  EXPECT_EQ(resolvedInstances(r, limits), 4u);
}

class QueryValidatorTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    plane = buildProblem(builtinScene("narrow2d"));
    rigid = buildProblem(builtinScene("wallhole"));
  }
  static void TearDownTestSuite() {
    plane.reset();
    rigid.reset();
  }
  static ProblemPtr plane;
  static ProblemPtr rigid;
};
ProblemPtr QueryValidatorTest::plane;
ProblemPtr QueryValidatorTest::rigid;

TEST_F(QueryValidatorTest, UsesTheDefaultQueryWhenNoneIsGiven) {
  const Query query = checkedQuery(validRequest(), *plane);
  EXPECT_EQ(query.start, plane->defaultQuery()->start);
}

TEST_F(QueryValidatorTest, RejectsTheWrongDimensionNamingTheSpace) {
  auto r = validRequest();
  r.start = {1, 2, 3};
  r.goal = {1, 2};
  expectFailure<BadRequest>([&] { checkedQuery(r, *plane); }, "needs 2");
  r = validRequest();
  r.start = {1, 2, 3};
  r.goal = {1, 2, 3};
  expectFailure<BadRequest>([&] { checkedQuery(r, *rigid); }, "x y z qx qy qz qw");
}

TEST_F(QueryValidatorTest, LeavesBoundsToTheParallelRunner) {
  // Bounds and collisions are decided in one place, EndpointValidity, when the request is planned.
  const auto& lower = plane->lowerBounds();
  auto r = validRequest();
  r.start = {lower[0] - 1.0, lower[1]};
  r.goal = {lower[0], lower[1]};
  EXPECT_EQ(checkedQuery(r, *plane).start, r.start);
}

TEST_F(QueryValidatorTest, RefusesAPlannerThatCannotPlanInTheScenesSpaceAndAPoseGoalForARigidBody) {
  auto r = validRequest();
  r.planner = "stomp";
  expectFailure<BadRequest>([&] { checkedQuery(r, *rigid); }, "stomp needs a vector joint space");
  EXPECT_EQ(checkedQuery(r, *plane).start, plane->defaultQuery()->start) << "STOMP plans in R2";
  r = validRequest();
  r.start = rigid->defaultQuery()->start;
  r.goalPose = PoseTarget{};
  expectFailure<BadRequest>([&] { checkedQuery(r, *rigid); }, "only an arm's scene (joints) takes one");
}

TEST_F(QueryValidatorTest, RejectsAZeroQuaternion) {
  auto r = validRequest();
  r.start = rigid->defaultQuery()->start;
  r.goal = rigid->defaultQuery()->goal;
  r.goal[3] = r.goal[4] = r.goal[5] = r.goal[6] = 0.0;
  expectFailure<BadRequest>([&] { checkedQuery(r, *rigid); }, "zero quaternion");
}

}  // namespace
}  // namespace rmpd
