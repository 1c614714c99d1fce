#pragma once

#include <atomic>
#include <thread>
#include <vector>

#include "server/PlanService.h"
#include "server/RequestQueue.h"

namespace rmpd {

/** `threads` workers, each taking the next request from the queue (round-robin across clients),
 * planning it with the PlanService and answering it. They stop when the queue is closed; the
 * destructor joins them (after they finish the request in hand). */
class WorkerPool {
 public:
  WorkerPool(unsigned threads, RequestQueue& queue, const PlanService& service);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  unsigned threads() const { return static_cast<unsigned>(workers_.size()); }
  /** Requests being planned right now. */
  unsigned active() const { return active_.load(); }
  void join();

 private:
  void run();

  RequestQueue& queue_;
  const PlanService& service_;
  std::atomic<unsigned> active_{0};
  std::vector<std::thread> workers_;
};

}  // namespace rmpd
