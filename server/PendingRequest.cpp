#include "server/PendingRequest.h"

#include <spdlog/spdlog.h>

#include <cmath>
#include <utility>

namespace rmpd {

PendingRequest::PendingRequest(msg::PlanRequest request, Clock::time_point received,
                               std::shared_ptr<RequestControl> control, ReplyContext& context)
    : request_(std::move(request)),
      received_(received),
      control_(std::move(control)),
      context_(&context),
      planner_(request_.planner),
      instances_(request_.instances) {}

PendingRequest::~PendingRequest() { answerIfDropped(); }

void PendingRequest::answerIfDropped() noexcept {
  if (context_ == nullptr) return;
  try {
    msg::PlanResult dropped;
    dropped.status = msg::PlanStatus::SERVER_ERROR;
    dropped.message = "internal error: the request was dropped without an answer";
    answer(std::move(dropped));
  } catch (...) {
    // Nothing more can be done here; publish() itself does not throw.
  }
}

PendingRequest::PendingRequest(PendingRequest&& other) noexcept
    : request_(std::move(other.request_)),
      received_(other.received_),
      control_(std::move(other.control_)),
      context_(std::exchange(other.context_, nullptr)),
      planner_(std::move(other.planner_)),
      instances_(other.instances_),
      note_(std::move(other.note_)) {}

PendingRequest& PendingRequest::operator=(PendingRequest&& other) noexcept {
  if (this != &other) {
    answerIfDropped();  // the request this one held must not vanish silently
    request_ = std::move(other.request_);
    received_ = other.received_;
    control_ = std::move(other.control_);
    context_ = std::exchange(other.context_, nullptr);
    planner_ = std::move(other.planner_);
    instances_ = other.instances_;
    note_ = std::move(other.note_);
  }
  return *this;
}

PendingRequest::Clock::time_point PendingRequest::deadline() const {
  const double budget = request_.timeBudget;
  if (!std::isfinite(budget) || budget <= 0.0) return received_;
  return received_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(budget));
}

void PendingRequest::noteResolved(std::string planner, unsigned instances) {
  planner_ = std::move(planner);
  instances_ = instances;
}

void PendingRequest::answer(msg::PlanResult result) {
  if (context_ != nullptr && control_ && control_->handedOver) {
    withdraw();
    return;
  }
  ReplyContext* context = std::exchange(context_, nullptr);
  if (context == nullptr) return;
  result.clientId = request_.clientId;
  result.requestId = request_.requestId;
  if (result.scene.empty()) result.scene = request_.scene;
  result.serverId = context->serverId;
  if (!note_.empty()) result.message = result.message.empty() ? note_ : note_ + "; " + result.message;
  result.serverTime = std::chrono::duration<double>(Clock::now() - received_).count();
  context->sink.publish(result);
  context->tracker.release(key());
  ++context->served;
  // The one log line per request.
  spdlog::info("request {} scene {}@{} planner {} instances {} -> {} in {:.3f} s{}{}", key().str(), result.scene,
               result.sceneVersion, planner_.empty() ? "(default)" : planner_, instances_, msg::toString(result.status),
               result.serverTime, result.status == msg::PlanStatus::SOLVED ? "" : ": ",
               result.status == msg::PlanStatus::SOLVED ? "" : result.message);
}

void PendingRequest::withdraw() {
  ReplyContext* context = std::exchange(context_, nullptr);
  if (context == nullptr) return;
  context->tracker.release(key());
  spdlog::info("request {} withdrawn: another server plans it", key().str());
}

}  // namespace rmpd
