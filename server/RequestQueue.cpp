#include "server/RequestQueue.h"

#include <algorithm>

namespace rmpd {

RequestQueue::RequestQueue(std::size_t capacity) : capacity_(capacity) {}

std::optional<PendingRequest> RequestQueue::push(PendingRequest request) {
  {
    const std::lock_guard lock(mutex_);
    if (closed_ || size_ >= capacity_) return request;
    auto& fifo = perClient_[request.request().clientId];
    if (fifo.empty()) turn_.push_back(request.request().clientId);
    fifo.push_back(std::move(request));
    ++size_;
  }
  available_.notify_one();
  return std::nullopt;
}

std::optional<PendingRequest> RequestQueue::pop() {
  std::unique_lock lock(mutex_);
  available_.wait(lock, [this] { return closed_ || size_ > 0; });
  if (closed_) return std::nullopt;
  const std::string client = turn_.front();
  turn_.pop_front();
  auto it = perClient_.find(client);
  PendingRequest request = std::move(it->second.front());
  it->second.pop_front();
  --size_;
  // The client goes to the back of the line if it has more waiting.
  if (it->second.empty())
    perClient_.erase(it);
  else
    turn_.push_back(client);
  return request;
}

std::optional<PendingRequest> RequestQueue::remove(const RequestKey& key) {
  return remove(key, [](const PendingRequest&) { return true; });
}

std::optional<PendingRequest> RequestQueue::remove(const RequestKey& key,
                                                   const std::function<bool(const PendingRequest&)>& only) {
  const std::lock_guard lock(mutex_);
  const auto it = perClient_.find(key.clientId);
  if (it == perClient_.end()) return std::nullopt;
  auto& fifo = it->second;
  const auto found = std::find_if(fifo.begin(), fifo.end(),
                                  [&key](const PendingRequest& r) { return r.request().requestId == key.requestId; });
  if (found == fifo.end() || !only(*found)) return std::nullopt;
  PendingRequest request = std::move(*found);
  fifo.erase(found);
  --size_;
  if (fifo.empty()) {
    perClient_.erase(it);
    turn_.erase(std::remove(turn_.begin(), turn_.end(), key.clientId), turn_.end());
  }
  return request;
}

std::vector<PendingRequest> RequestQueue::close() {
  std::vector<PendingRequest> left;
  {
    const std::lock_guard lock(mutex_);
    closed_ = true;
    for (const auto& client : turn_) {
      auto& fifo = perClient_[client];
      for (auto& request : fifo) left.push_back(std::move(request));
    }
    perClient_.clear();
    turn_.clear();
    size_ = 0;
  }
  available_.notify_all();
  return left;
}

std::size_t RequestQueue::size() const {
  const std::lock_guard lock(mutex_);
  return size_;
}

}  // namespace rmpd
