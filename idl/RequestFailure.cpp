#include "idl/RequestFailure.h"

namespace rmpd {

StatusReport statusOf(const std::exception_ptr& failure) {
  try {
    if (failure) std::rethrow_exception(failure);
    return {msg::PlanStatus::SERVER_ERROR, "internal error: no failure to report"};
  } catch (const RequestFailure& e) {
    return statusOf(e);
  } catch (const std::invalid_argument& e) {
    return {msg::PlanStatus::BAD_REQUEST, e.what()};
  } catch (const std::exception& e) {
    return {msg::PlanStatus::SERVER_ERROR, std::string("server error: ") + e.what()};
  } catch (...) {
    return {msg::PlanStatus::SERVER_ERROR, "server error: unknown exception"};
  }
}

StatusReport statusOf(const RequestFailure& failure) { return {failure.status(), failure.what()}; }

}  // namespace rmpd
