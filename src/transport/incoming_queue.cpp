#include <utility>

#include "row/transport/backend.hpp"

namespace row::transport {

void IncomingQueue::push(Incoming item) { push(std::move(item), std::nullopt); }

void IncomingQueue::push(Incoming item, std::optional<std::string> partition) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    items_.push_back(Received{std::move(item), std::move(partition)});
  }
  ready_.notify_all();
}

void IncomingQueue::take(std::vector<Incoming>& out) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto& received : items_) out.push_back(std::move(received.item));
  items_.clear();
}

void IncomingQueue::take(std::vector<Received>& out) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto& received : items_) out.push_back(std::move(received));
  items_.clear();
}

bool IncomingQueue::wait_for(std::chrono::nanoseconds timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  ready_.wait_for(lock, timeout, [this] { return !items_.empty() || interrupted_; });
  return !items_.empty();
}

void IncomingQueue::interrupt() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    interrupted_ = true;
  }
  ready_.notify_all();
}

}  // namespace row::transport
