#pragma once

#include "idl/Messages.h"

namespace rmpd {

/** Where answered requests go: the DDS result publisher in the server (ResultPublisher), a collector
 * in tests. publish() must be thread safe and must not throw (a failure to deliver is logged). */
class ResultSink {
 public:
  virtual ~ResultSink() = default;
  virtual void publish(const msg::PlanResult& result) = 0;
};

}  // namespace rmpd
