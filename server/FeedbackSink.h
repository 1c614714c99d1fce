#pragma once

#include "idl/Messages.h"

namespace rmpd {

/** Where a streaming request's PlanFeedback goes: the DDS feedback publisher in the server
 * (FeedbackPublisher), a collector in tests. publish() must be thread safe and must not throw
 * (feedback is an extra: a failure to deliver it is logged, and planning goes on). */
class FeedbackSink {
 public:
  virtual ~FeedbackSink() = default;
  virtual void publish(msg::PlanFeedback feedback) = 0;
};

}  // namespace rmpd
