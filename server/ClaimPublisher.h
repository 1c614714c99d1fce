#pragma once

#include <string>

#include "idl/DdsWriter.h"
#include "server/RequestKey.h"
#include "server/ResultSink.h"

namespace rmpd {

/** Tells the other servers which requests this server plans (CLAIM_PLANNING, when it takes one) and
 * which it has answered (CLAIM_ANSWERED, right after the PlanResult), all as samples of this
 * server's one Claim instance (keyed by server id). As a ResultSink it publishes each result through
 * `results` and then announces it: every answer this server gives is announced. Thread safe; a
 * failure to write is logged, not thrown (the result itself went out). */
class ClaimPublisher : public ResultSink {
 public:
  ClaimPublisher(const dds::Participant& participant, std::string serverId, ResultSink& results);

  void planning(const RequestKey& key);
  void publish(const msg::PlanResult& result) override;

 private:
  void write(const RequestKey& key, msg::Claim::State state);

  std::string serverId_;
  ResultSink& results_;
  dds::Topic<msg::Claim> topic_;
  dds::Writer<msg::Claim> writer_;
};

}  // namespace rmpd
