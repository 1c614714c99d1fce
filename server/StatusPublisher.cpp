#include "server/StatusPublisher.h"

#include <spdlog/spdlog.h>

#include <chrono>

namespace rmpd {

// Not auto-disposing: a server that dies (its liveliness lost) then shows as NOT_ALIVE_NO_WRITERS,
// distinct from the DISPOSED of a clean stop(). Cyclone treats a lost autodispose writer as a dispose.
StatusPublisher::StatusPublisher(const dds::Participant& participant, std::function<msg::ServerStatus()> snapshot)
    : snapshot_(std::move(snapshot)),
      topic_(participant),
      writer_(participant, topic_, {.partition = "", .autoDispose = false}) {}

void StatusPublisher::start() {
  if (thread_.joinable()) return;
  publish();  // the first status before start() returns: clients may look right away
  thread_ = std::thread([this] { run(); });
}

StatusPublisher::~StatusPublisher() { stop(); }

void StatusPublisher::poke() {
  {
    const std::lock_guard lock(mutex_);
    poked_ = true;
  }
  wake_.notify_one();
}

void StatusPublisher::stop() {
  {
    const std::lock_guard lock(mutex_);
    if (stopping_) return;
    stopping_ = true;
  }
  wake_.notify_one();
  if (!thread_.joinable()) return;  // never started: nothing was published
  thread_.join();
  try {
    writer_.dispose(snapshot_());
  } catch (const std::exception& e) {
    spdlog::warn("could not dispose the server status: {}", e.what());
  }
}

void StatusPublisher::run() {
  const auto period = dds::kStatusPeriod;
  std::unique_lock lock(mutex_);
  while (!stopping_) {
    wake_.wait_for(lock, period, [this] { return stopping_ || poked_; });
    if (stopping_) break;
    poked_ = false;
    lock.unlock();
    publish();
    lock.lock();
  }
}

void StatusPublisher::publish() {
  try {
    writer_.write(snapshot_());
  } catch (const std::exception& e) {
    spdlog::warn("could not publish the server status: {}", e.what());
  }
}

}  // namespace rmpd
