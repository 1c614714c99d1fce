#include "server/WorkerPool.h"

namespace rmpd {

WorkerPool::WorkerPool(unsigned threads, RequestQueue& queue, const PlanService& service)
    : queue_(queue), service_(service) {
  workers_.reserve(threads);
  for (unsigned i = 0; i < threads; ++i) workers_.emplace_back([this] { run(); });
}

WorkerPool::~WorkerPool() { join(); }

void WorkerPool::join() {
  for (auto& worker : workers_)
    if (worker.joinable()) worker.join();
}

void WorkerPool::run() {
  while (auto pending = queue_.pop()) {
    ++active_;
    pending->answer(service_.execute(*pending));
    --active_;
  }
}

}  // namespace rmpd
