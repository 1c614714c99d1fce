#pragma once

#include <exception>
#include <stdexcept>
#include <string>

#include "idl/Messages.h"

namespace rmpd {

/** Why a request ends without a plan, when it is not the planner's own verdict: one failure, one
 * type, each bound to its wire status. Thrown anywhere on the request path; statusOf(exception_ptr)
 * maps it (and every other exception) to the result's status and message, in one place. */
class RequestFailure : public std::runtime_error {
 public:
  RequestFailure(msg::PlanStatus status, const std::string& message) : std::runtime_error(message), status_(status) {}
  msg::PlanStatus status() const { return status_; }

 private:
  msg::PlanStatus status_;
};

/** Malformed request: wrong state dimension, non-finite values, unknown planner, bad budget, ... */
struct BadRequest : RequestFailure {
  explicit BadRequest(const std::string& m) : RequestFailure(msg::PlanStatus::BAD_REQUEST, m) {}
};
struct UnknownScene : RequestFailure {
  explicit UnknownScene(const std::string& m) : RequestFailure(msg::PlanStatus::UNKNOWN_SCENE, m) {}
};
struct SceneVersionMismatch : RequestFailure {
  explicit SceneVersionMismatch(const std::string& m) : RequestFailure(msg::PlanStatus::SCENE_VERSION_MISMATCH, m) {}
};
/** The request queue is full (or the client's share of it). */
struct Overloaded : RequestFailure {
  explicit Overloaded(const std::string& m) : RequestFailure(msg::PlanStatus::OVERLOADED, m) {}
};
/** A Cancel arrived for the request. */
struct Cancelled : RequestFailure {
  explicit Cancelled(const std::string& m) : RequestFailure(msg::PlanStatus::CANCELLED, m) {}
};
/** The server stopped before the request was done: not the client's doing. */
struct ShuttingDown : RequestFailure {
  explicit ShuttingDown(const std::string& m) : RequestFailure(msg::PlanStatus::SERVER_ERROR, m) {}
};
/** The budget ran out before planning could start (e.g. while queued). */
struct DeadlineExpired : RequestFailure {
  explicit DeadlineExpired(const std::string& m) : RequestFailure(msg::PlanStatus::TIMEOUT, m) {}
};

struct StatusReport {
  msg::PlanStatus status;
  std::string message;
};

/** The one mapping from a failure to the wire: RequestFailure -> its status; std::invalid_argument
 * (the core's "bad input") -> BAD_REQUEST; anything else -> SERVER_ERROR. The message names the
 * problem (the exception's what()). */
StatusReport statusOf(const std::exception_ptr& failure);
/** The same for a failure at hand: its status and its message. */
StatusReport statusOf(const RequestFailure& failure);

}  // namespace rmpd
