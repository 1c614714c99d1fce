#pragma once

#include <mutex>
#include <vector>

#include "server/ResultSink.h"

namespace rmpd::test {

/** A ResultSink that keeps what it is given, so that tests can count the answers. */
class CollectingSink : public ResultSink {
 public:
  void publish(const msg::PlanResult& result) override {
    const std::lock_guard lock(mutex_);
    results_.push_back(result);
  }
  std::vector<msg::PlanResult> results() const {
    const std::lock_guard lock(mutex_);
    return results_;
  }

 private:
  mutable std::mutex mutex_;
  std::vector<msg::PlanResult> results_;
};

}  // namespace rmpd::test
